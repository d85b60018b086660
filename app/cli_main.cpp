// payload-cli: the headless command-line interface.
#include "app/cli/Commands.hpp"
#include "core/base/Version.hpp"

#include <cstdio>
#include <exception>
#include <string>

namespace {

void printUsage(std::FILE* out) {
  std::fputs(
      "Usage: payload-cli [--help] [--version] <command> [options]\n"
      "\n"
      "Largest payload a robot arm can carry between two configurations, by the indirect\n"
      "optimal-control method of Korayem & Nikoobin (2009).\n"
      "\n"
      "Commands:\n",
      out);
  for (const auto& command : payload::cli::commands())
    std::fprintf(out, "  %-12s %s\n", command.name, command.summary);
  std::fputs(
      "\n"
      "Options:\n"
      "  -h, --help       print this help and exit\n"
      "  -V, --version    print the version and exit\n"
      "\n"
      "Exit codes: 0 success, 1 not converged or no feasible payload, 2 bad input.\n",
      out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return 2;
  }
  const std::string verb = argv[1];
  if (verb == "-h" || verb == "--help") {
    printUsage(stdout);
    return 0;
  }
  if (verb == "-V" || verb == "--version") {
    std::printf("payload-cli %s\n", payload::versionString());
    return 0;
  }
  for (const auto& command : payload::cli::commands()) {
    if (verb != command.name) continue;
    try {
      return command.run(payload::cli::Arguments(argv + 2, argv + argc));
    } catch (const std::exception& error) {
      std::fprintf(stderr, "payload-cli %s: %s\n", command.name, error.what());
      return 2;
    }
  }
  std::fprintf(stderr, "payload-cli: unknown command '%s' (see payload-cli --help)\n", verb.c_str());
  return 2;
}
