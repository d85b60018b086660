#pragma once

#include "app/cli/Commands.hpp"

namespace payload::cli {

// payload-cli sweep PROJECT --param KEY --values V1,V2,... [--costates paper,exact] [--set KEY=VALUE]...
//                   [--threads N] [--limit] [--intervals N] [--csv FILE] [--json]
int runSweepCommand(const Arguments& args);

}  // namespace payload::cli
