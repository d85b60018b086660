#pragma once

#include "app/cli/Commands.hpp"

namespace payload::cli {

// payload-cli solve PROJECT [--set KEY=VALUE]... [--csv FILE] [--samples N] [--json]
int runSolveCommand(const Arguments& args);
// payload-cli maxpayload PROJECT [--set KEY=VALUE]... [--csv FILE] [--samples N] [--json]
int runMaxPayloadCommand(const Arguments& args);

}  // namespace payload::cli
