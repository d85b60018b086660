// payload-cli: the headless command-line interface.
#include "core/Version.hpp"

#include <cstdio>
#include <cstring>
#include <string>

namespace {

constexpr const char* kUsage =
    "Usage: payload-cli [--help] [--version] <command> [options]\n"
    "\n"
    "Largest payload a robot arm can carry between two configurations, by the indirect\n"
    "optimal-control method of Korayem & Nikoobin (2009).\n"
    "\n"
    "Options:\n"
    "  -h, --help       print this help and exit\n"
    "  -V, --version    print the version and exit\n"
    "\n"
    "Exit codes: 0 success, 1 not converged or no feasible payload, 2 bad input.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string first = argv[1];
  if (first == "-h" || first == "--help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (first == "-V" || first == "--version") {
    std::printf("payload-cli %s\n", payload::versionString());
    return 0;
  }
  std::fprintf(stderr, "payload-cli: unknown command '%s' (see payload-cli --help)\n", first.c_str());
  return 2;
}
