#include "app/cli/Commands.hpp"

namespace payload::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {};
  return all;
}

}  // namespace payload::cli
