#include "app/cli/CliProject.hpp"

#include <cstdio>

namespace payload::cli {

LoadedProject loadProjectForCli(const std::string& path, const std::vector<std::string>& overrides,
                                bool notes) {
  LoadedProblem loaded = loadProblemFile(path, overrides);
  if (notes)
    for (const auto& line : loaded.log) std::fprintf(stderr, "note: %s\n", line.c_str());
  return {std::move(loaded.project), std::move(loaded.problem)};
}

}  // namespace payload::cli
