#pragma once

// payload-cli model URDF [--tip LINK] [--json]: print an arm's chain, masses, limits and
// motor data as the loader sees them.

#include "app/cli/Commands.hpp"

namespace payload::cli {

int runModelCommand(const Arguments& args);

}  // namespace payload::cli
