#include "app/cli/Commands.hpp"

#include "app/cli/LimitCommand.hpp"
#include "app/cli/MapCommand.hpp"
#include "app/cli/MergeCommand.hpp"
#include "app/cli/ModelCommand.hpp"
#include "app/cli/SolveCommands.hpp"
#include "app/cli/SweepCommand.hpp"

namespace payload::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"solve", "solve the optimal-control problem of a project at its payload", runSolveCommand},
      {"maxpayload", "find the largest payload for a project's task (the paper's algorithm)",
       runMaxPayloadCommand},
      {"limit", "the arm's true maximum payload by direct transcription (IPOPT)", runLimitCommand},
      {"sweep", "mp_max over a list of values of any project key, in parallel", runSweepCommand},
      {"map", "mp_max over a grid of goal (or start) positions of the payload point", runMapCommand},
      {"merge", "join the outputs of map or sweep --shard K/N into the whole study's", runMergeCommand},
      {"model", "print an arm's chain, masses, limits and motor data", runModelCommand},
  };
  return all;
}

}  // namespace payload::cli
