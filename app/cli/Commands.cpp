#include "app/cli/Commands.hpp"

#include "app/cli/ModelCommand.hpp"
#include "app/cli/SolveCommands.hpp"

namespace payload::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"solve", "solve the optimal-control problem of a project at its payload", runSolveCommand},
      {"maxpayload", "find the largest payload for a project's task (the paper's algorithm)",
       runMaxPayloadCommand},
      {"model", "print an arm's chain, masses, limits and motor data", runModelCommand},
  };
  return all;
}

}  // namespace payload::cli
