// libFuzzer target: see projectOne in tests/fuzz/FuzzEntries.hpp.
#include "tests/fuzz/FuzzEntries.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    payload::fuzz::projectOne(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const payload::fuzz::Finding& finding) {
    std::fprintf(stderr, "FINDING: %s\n", finding.what());
    std::abort();
  }
  return 0;
}
