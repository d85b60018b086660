#include "app/cli/CliProject.hpp"

#include "core/io/ProjectProblem.hpp"

#include <cstdio>

namespace payload::cli {

LoadedProject loadProjectForCli(const std::string& path, const std::vector<std::string>& overrides,
                                bool notes) {
  LoadedProblem loaded = loadProblemFile(path, overrides);
  if (notes)
    for (const auto& line : loaded.log) std::fprintf(stderr, "note: %s\n", line.c_str());
  return {std::move(loaded.project), std::move(loaded.problem), std::move(loaded.urdfModel)};
}

int wholeNumber(const std::string& flag, const std::string& text, int lo, int hi) {
  try {
    size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used == text.size() && v >= lo && v <= hi) return v;
  } catch (const std::exception&) {
  }
  throw UsageError(flag + " needs a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                   ", got '" + text + "'");
}

}  // namespace payload::cli
