// payload-cli's JSON against golden outputs (tests/app/expected/NAME.json): each case runs the
// CLI from the source folder with the arguments its file records, and the output must equal
// the recorded one key for key, with the wall times (time_s and every key ending in _time_s)
// left out (and, for bad input, exit 2, the message on stderr recorded too) and floating-point numbers equal to 1e-9 relative (the same build rounds the same
// way; the tolerance covers printing, not a changed figure). On a difference the test lists
// every differing key with both values. tests/app/regen_golden.sh BUILD writes the files anew
// from a build (PAYLOAD_GOLDEN_REGENERATE=1); review the diff before committing it.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

struct GoldenCase {
  const char* name;               // tests/app/expected/NAME.json
  std::vector<std::string> args;  // payload-cli's arguments, paths relative to the source folder
};

// Fast, deterministic runs of every verb that writes JSON, on the shipped models.
const std::vector<GoldenCase>& cases() {
  static const std::vector<GoldenCase> all = {
      {"model_twolink", {"model", "models/twolink/twolink.urdf", "--json"}},
      {"model_puma560", {"model", "models/puma560/puma560.urdf", "--json"}},
      {"model_ur5", {"model", "models/ur5/ur5.urdf", "--json"}},
      {"model_panda", {"model", "models/panda/panda.urdf", "--json"}},
      {"solve_twolink", {"solve", "models/twolink/twolink.json", "--json"}},
      {"solve_threelink", {"solve", "models/threelink/threelink.json", "--json"}},
      {"solve_twolink_shooting", {"solve", "models/twolink/twolink.json", "--set", "solver.method=\"shooting\"", "--json"}},
      {"maxpayload_twolink", {"maxpayload", "models/twolink/twolink.json", "--json"}},
      {"maxpayload_twolink_exact_certify",
       {"maxpayload", "models/twolink/twolink.json", "--set", "solver.costates=\"exact\"", "--certify", "--json"}},
      {"maxpayload_twolink_exact_paper_steps",
       {"maxpayload", "models/twolink/twolink.json", "--set", "solver.costates=\"exact\"", "--no-first-guess", "--json"}},
      {"maxpayload_threelink", {"maxpayload", "models/threelink/threelink.json", "--json"}},
      {"limit_twolink", {"limit", "models/twolink/twolink.json", "--json"}},
      {"sweep_twolink_w2",
       {"sweep", "models/twolink/twolink.json", "--param", "weights.W2", "--values", "0,0.05", "--costates",
        "paper,exact", "--threads", "1", "--json", "--no-times"}},
      {"map_twolink_3x3",
       {"map", "models/twolink/twolink.json", "--grid", "3x3", "--threads", "1", "--json", "--no-times"}},
      {"bad_project_key", {"solve", "models/twolink/twolink.json", "--set", "weights.W9=1", "--json"}},
  };
  return all;
}

// s in single quotes for sh (a quote inside as '\'').
std::string quoted(const std::string& s) {
  std::string out(1, '\'');
  for (char c : s) {
    if (c == '\'') {
      out.append("'\\''");
    } else {
      out.push_back(c);
    }
  }
  out.push_back('\'');
  return out;
}

// Runs payload-cli in the source folder; stdout into `out`, stderr into `err`, the exit code
// returned.
int runCli(const std::vector<std::string>& args, std::string& out, std::string& err) {
  // One file per process: ctest runs the cases side by side, each in its own process.
  const std::string errFile = ::testing::TempDir() + "golden_stderr_" + std::to_string(getpid()) + ".txt";
  std::string command = "cd " + quoted(PAYLOAD_SOURCE_DIR) + " && " + quoted(PAYLOAD_CLI);
  for (const auto& a : args) {
    command.push_back(' ');
    command.append(quoted(a));
  }
  command.append(" 2>").append(quoted(errFile));
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pclose(pipe);
  std::ifstream errStream(errFile);
  err.assign(std::istreambuf_iterator<char>(errStream), std::istreambuf_iterator<char>());
  std::remove(errFile.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The output without its wall times.
json timeless(const json& v) {
  if (v.is_object()) {
    json out = json::object();
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string& k = it.key();
      const bool isTime = k == "time_s" || (k.size() > 7 && k.compare(k.size() - 7, 7, "_time_s") == 0);
      if (!isTime) out[k] = timeless(it.value());
    }
    return out;
  }
  if (v.is_array()) {
    json out = json::array();
    for (const auto& x : v) out.push_back(timeless(x));
    return out;
  }
  return v;
}

// Every difference between `expected` and `actual`, as "path: expected → actual".
void differences(const json& expected, const json& actual, const std::string& path, std::vector<std::string>& out) {
  auto note = [&](const std::string& what) { out.push_back((path.empty() ? "(document)" : path) + ": " + what); };
  if (expected.is_number() && actual.is_number()) {
    if (expected.is_number_float() || actual.is_number_float()) {
      const double a = expected.get<double>(), b = actual.get<double>();
      if (!(std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)})))
        note(expected.dump() + " → " + actual.dump());
    } else if (expected != actual) {
      note(expected.dump() + " → " + actual.dump());
    }
    return;
  }
  if (expected.type() != actual.type()) {
    note(expected.dump() + " → " + actual.dump());
    return;
  }
  if (expected.is_object()) {
    for (auto it = expected.begin(); it != expected.end(); ++it) {
      const std::string child = path + "." + it.key();
      if (!actual.contains(it.key()))
        out.push_back(child + ": missing (expected " + it.value().dump() + ")");
      else
        differences(it.value(), actual.at(it.key()), child, out);
    }
    for (auto it = actual.begin(); it != actual.end(); ++it)
      if (!expected.contains(it.key())) out.push_back(path + "." + it.key() + ": new key " + it.value().dump());
    return;
  }
  if (expected.is_array()) {
    if (expected.size() != actual.size()) {
      note("length " + std::to_string(expected.size()) + " → " + std::to_string(actual.size()));
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i)
      differences(expected[i], actual[i], path + "[" + std::to_string(i) + "]", out);
    return;
  }
  if (expected != actual) note(expected.dump() + " → " + actual.dump());
}

std::string goldenPath(const char* name) {
  return std::string(PAYLOAD_SOURCE_DIR) + "/tests/app/expected/" + name + ".json";
}

// The case's name in test names and messages (not its bytes).
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

class GoldenJson : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenJson, OutputEqualsTheRecordedOne) {
  const GoldenCase& c = GetParam();
  std::string stdoutText, stderrText;
  const int exitCode = runCli(c.args, stdoutText, stderrText);
  json output;
  try {
    output = stdoutText.empty() ? json(nullptr) : json::parse(stdoutText);
  } catch (const json::parse_error& e) {
    FAIL() << c.name << ": payload-cli printed no JSON (" << e.what() << "):\n" << stdoutText;
  }
  json actual = {{"args", c.args}, {"exit", exitCode}, {"output", timeless(output)}};
  // Bad input (exit 2): the one message naming the problem is the contract.
  if (exitCode == 2) actual["stderr"] = stderrText;

  if (const char* regenerate = std::getenv("PAYLOAD_GOLDEN_REGENERATE"); regenerate && *regenerate == '1') {
    std::ofstream(goldenPath(c.name)) << actual.dump(1) << "\n";
    GTEST_SKIP() << "wrote " << goldenPath(c.name);
  }
  std::ifstream file(goldenPath(c.name));
  ASSERT_TRUE(file) << goldenPath(c.name) << " is missing: tests/app/regen_golden.sh BUILD writes it";
  const json expected = json::parse(file);
  EXPECT_EQ(expected.at("args"), actual.at("args")) << c.name << ": the case's arguments changed; regenerate";
  std::vector<std::string> diff;
  differences(expected, actual, "", diff);
  std::ostringstream list;
  for (std::size_t i = 0; i < diff.size() && i < 40; ++i) list << "  " << diff[i] << "\n";
  if (diff.size() > 40) list << "  … and " << diff.size() - 40 << " more\n";
  EXPECT_TRUE(diff.empty()) << c.name << ": " << diff.size() << " differences from " << goldenPath(c.name)
                            << " (expected → actual):\n"
                            << list.str();
}

INSTANTIATE_TEST_SUITE_P(Cli, GoldenJson, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& info) { return std::string(info.param.name); });

}  // namespace
