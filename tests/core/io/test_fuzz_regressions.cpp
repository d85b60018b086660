// Inputs that broke a loader (found by fuzzing, tests/fuzz, or while writing the fuzz
// targets), each fed through the same entry the app uses: a clear error or a clean result.
// The raw inputs are also in tests/fuzz/regressions/<target>/ (run by fuzz_corpus_tests).
#include "core/io/Project.hpp"
#include "core/model/Mesh.hpp"
#include "core/model/UrdfLoader.hpp"

#include <gtest/gtest.h>

#include <string>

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
  EXPECT_EQ(s.solver.tol, 1e-4);
  EXPECT_EQ(s.solver.nodeCap, payload::SolverSettings{}.nodeCap);  // the documented default
  EXPECT_EQ(projectError({R"(solver={"bogus":1})"}), "p.json: solver.bogus: unknown key");
  EXPECT_EQ(projectError({R"(task={})"}), "");  // nothing given, nothing changed
  EXPECT_EQ(projectError({"task=3"}), "p.json: task: is a group of keys, not a value (--set)");
}

}  // namespace
