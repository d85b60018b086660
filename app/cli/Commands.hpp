#pragma once

// payload-cli's verbs. Each takes the arguments after the verb and returns the exit code:
// 0 success, 1 not converged / no feasible payload, 2 bad input. Results go to stdout,
// human-readable progress and errors to stderr.

#include <string>
#include <vector>

namespace payload::cli {

using Arguments = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Arguments& args);
};

// Every verb, in the order --help lists them.
const std::vector<Command>& commands();

}  // namespace payload::cli
