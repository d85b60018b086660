// Project-file inputs that broke the loader (found by fuzz_project, tests/fuzz), each fed through
// the same entry the app uses: a clear error or a clean result. The raw inputs are also in
// tests/fuzz/regressions/project/ (run by fuzz_corpus_tests); the URDF and mesh findings are in
// tests/core/model/test_fuzz_regressions.cpp.
#include "core/io/Project.hpp"

#include "tests/support/RegressionInput.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const char* kProject = R"({
  "schema": 1,
  "model": {"urdf": "arm.urdf"},
  "task": {"q0": [60, -120], "qf": [120, -60], "tf": 1.5}
})";

std::string projectError(const std::vector<std::string>& overrides) {
  try {
    (void)payload::loadProjectString(kProject, "", overrides, "p.json");
  } catch (const payload::ProjectError& error) {
    return error.what();
  }
  return "";
}

// `--set task={"tf":2}` replaced the whole group, so task.q0 was read from an object that
// lacked it (undefined behaviour in nlohmann::json's const operator[]). A group now takes
// the given keys over its own.
TEST(FuzzRegression, SetOfAWholeGroupMergesIntoIt) {
  const payload::Project p = payload::loadProjectString(kProject, "", {R"(task={"tf":2})"}, "p.json");
  EXPECT_EQ(p.task.tf, 2.0);
  EXPECT_EQ(p.task.q0Degrees, (std::vector<double>{60, -120}));  // kept from the file
  EXPECT_EQ(p.task.qfDegrees, (std::vector<double>{120, -60}));
  const payload::Project s = payload::loadProjectString(kProject, "", {R"(solver={"tol":1e-4})"}, "p.json");
  EXPECT_EQ(s.solver.solve.tol, 1e-4);
  EXPECT_EQ(s.solver.solve.nodeCap, payload::OcpSolveSettings{}.nodeCap);  // the documented default
  EXPECT_EQ(projectError({R"(solver={"bogus":1})"}), "p.json: solver.bogus: unknown key");
  EXPECT_EQ(projectError({R"(task={})"}), "");  // nothing given, nothing changed
  EXPECT_EQ(projectError({"task=3"}), "p.json: task: is a group of keys, not a value (--set)");
}

// fuzz_project (crash): a number too large for a double ("schema": 1e33333333333) made
// nlohmann::json throw out_of_range, not parse_error, from the re-parse that locates the
// error: an uncaught exception (std::terminate). Now: "not valid JSON" naming the number.
TEST(FuzzRegression, NumberOverflowIsInvalidJsonNotACrash) {
  const auto error = [](const std::string& text) {
    try {
      (void)payload::loadProjectString(text, "", {}, "p.json");
    } catch (const payload::ProjectError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(R"({"schema": 1e400})"),
            "p.json: not valid JSON: [json.exception.out_of_range.406] number overflow parsing '1e400'");
  const std::string saved = payload::testing::regressionInput("project/crash-number-overflow.json");
  EXPECT_EQ(error(saved.substr(0, saved.find("\n%%\n"))).rfind("p.json: not valid JSON: ", 0), 0u);
  // Through --set the same text is taken as a string, and refused by type.
  EXPECT_EQ(projectError({"task.tf=1e400"}), "p.json: task.tf: must be a number");
}

// fuzz_project (crash): a --set key or bare-word value that is not UTF-8 (a motor named
// "joint\xff") was accepted, and saving the project (projectToJson, the GUI's Save) threw
// nlohmann::json's type_error 316: an uncaught exception. Now refused where it enters.
TEST(FuzzRegression, SetTextThatIsNotUtf8IsRefused) {
  EXPECT_EQ(projectError({"motors.joint\xff={\"stallTorque\":5,\"noLoadSpeed\":2}"}),
            "p.json: --set: not valid UTF-8 text");
  EXPECT_EQ(projectError({"name=caf\xc3"}), "p.json: --set: not valid UTF-8 text");       // cut short
  EXPECT_EQ(projectError({"name=\xc0\xaf"}), "p.json: --set: not valid UTF-8 text");      // overlong
  EXPECT_EQ(projectError({"name=\xed\xa0\x80"}), "p.json: --set: not valid UTF-8 text");  // surrogate
  const payload::Project p = payload::loadProjectString(kProject, "", {"name=Café ∆ 𝛌"}, "p.json");
  EXPECT_EQ(p.name, "Café ∆ 𝛌");
  EXPECT_EQ(payload::loadProjectString(payload::projectToJson(p), "", {}, "again.json").name, p.name);
  const std::string saved = payload::testing::regressionInput("project/crash-not-utf8-motor-name.json");
  const auto split = saved.find("\n%%\n");
  ASSERT_NE(split, std::string::npos);
  std::vector<std::string> overrides;
  std::string rest = saved.substr(split + 4), line;
  for (std::istringstream lines(rest); std::getline(lines, line);) overrides.push_back(line);
  try {
    (void)payload::loadProjectString(saved.substr(0, split), "", overrides, "p.json");
    ADD_FAILURE() << "accepted";
  } catch (const payload::ProjectError& error) {
    EXPECT_STREQ(error.what(), "p.json: --set: not valid UTF-8 text");
  }
}

}  // namespace
