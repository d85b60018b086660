#include "app/cli/VerbRunner.hpp"

#include "app/cli/FlagTable.hpp"

#include <cstdio>
#include <exception>

namespace payload::cli {

int runVerb(FlagTable& table, const Arguments& args, const std::function<int()>& body) {
  try {
    if (!table.parse(args)) {
      std::fputs(table.help().c_str(), stdout);
      return 0;
    }
    return body();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "payload-cli %s: %s\n", table.verb().c_str(), error.what());
    return 2;
  }
}

}  // namespace payload::cli
