#include "app/cli/Commands.hpp"

#include "app/cli/ModelCommand.hpp"

namespace payload::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"model", "print an arm's chain, masses, limits and motor data", runModelCommand},
  };
  return all;
}

}  // namespace payload::cli
