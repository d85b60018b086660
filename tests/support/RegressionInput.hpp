#pragma once

// A saved fuzz finding of tests/fuzz/regressions, as bytes (needs PAYLOAD_SOURCE_DIR).

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace payload::testing {

inline std::string regressionInput(const std::string& name) {
  std::ifstream in(std::string(PAYLOAD_SOURCE_DIR) + "/tests/fuzz/regressions/" + name, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_FALSE(text.str().empty()) << name;
  return text.str();
}

}  // namespace payload::testing
