#pragma once

#include "app/cli/Commands.hpp"

namespace payload::cli {

// payload-cli limit PROJECT [--set KEY=VALUE]... [--intervals N] [--no-warm] [--csv FILE] [--json]
int runLimitCommand(const Arguments& args);

}  // namespace payload::cli
