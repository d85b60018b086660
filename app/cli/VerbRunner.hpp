#pragma once

// How every payload-cli verb runs: its flag table reads the arguments after the verb; -h or
// --help prints the table's help on stdout and exits 0; otherwise the verb's body runs and
// its return is the exit code (0 success, 1 not converged / no feasible payload). Bad input,
// from the table or the body (UsageError, ProjectError, ModelError, any exception), prints
// "payload-cli VERB: message" on stderr and exits 2.

#include "app/cli/Commands.hpp"

#include <functional>

namespace payload::cli {

class FlagTable;

int runVerb(FlagTable& table, const Arguments& args, const std::function<int()>& body);

}  // namespace payload::cli
