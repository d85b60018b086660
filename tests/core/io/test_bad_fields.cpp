// Bad project fields not covered by test_project.cpp (docs/reliability.md, "Bad input"): each
// is one ProjectError whose whole message names the file, the key and the rule broken.
#include "core/io/Project.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

const char* kTwoJoints = R"({
  "schema": 1,
  "model": {"urdf": "arm.urdf"},
  "task": {"q0": [60, -120], "qf": [120, -60]}
})";

std::string errorWith(const std::vector<std::string>& overrides) {
  try {
    const payload::Project p = payload::loadProjectString(kTwoJoints, "", overrides, "p.json");
    payload::validateForJoints(p, 2);
  } catch (const payload::ProjectError& error) {
    return error.what();
  }
  return "";
}

struct FieldCase {
  const char* set;
  const char* message;  // the whole message
};

class BadField : public ::testing::TestWithParam<FieldCase> {};

TEST_P(BadField, IsOneErrorNamingTheKey) { EXPECT_EQ(errorWith({GetParam().set}), GetParam().message); }

INSTANTIATE_TEST_SUITE_P(
    Project, BadField,
    ::testing::Values(
        FieldCase{"schema=2", "p.json: schema: only schema 1 is known"},
        FieldCase{"task.tf=NaN", "p.json: task.tf: must be a number"},
        FieldCase{"task.q0=[1,2,3]", "p.json: task.qf: must have as many values as task.q0 (3)"},
        FieldCase{"task.q0=\"abc\"", "p.json: task.q0: must be a list of numbers"},
        FieldCase{"task.qdf=[0]", "p.json: task.qdf: 1 values for an arm of 2 joints"},
        FieldCase{"weights.W2=[[1,2],[0,1]]", "p.json: weights.W2: must be symmetric"},
        FieldCase{"weights.W1=[1,2,3]", "p.json: weights.W1: 3 diagonal values for an arm of 2 joints"},
        FieldCase{"weights.R=[[1,0],[0,1],[0,0]]", "p.json: weights.R: a 3×2 matrix for an arm of 2 joints"},
        FieldCase{"weights.W2=[[1,0],[0]]", "p.json: weights.W2: rows of a matrix must have equal length"},
        FieldCase{"weights.W1=[]", "p.json: weights.W1: must be a number, a diagonal list or a matrix"},
        FieldCase{"solver.method=newton",
                  "p.json: solver.method: must be \"collocation\" or \"shooting\", got \"newton\""},
        FieldCase{"solver.initialNodes=5000", "p.json: solver.initialNodes: must not exceed solver.nodeCap"},
        FieldCase{"solver.nodeCap=3", "p.json: solver.nodeCap: must be a whole number ≥ 4"},
        FieldCase{"solver.maxNewtonIterations=1e12",
                  "p.json: solver.maxNewtonIterations: must be a whole number ≥ 1"},
        FieldCase{"solver.tol=0", "p.json: solver.tol: must be positive"},
        FieldCase{"solver.timeCap=-1", "p.json: solver.timeCap: must be positive"},
        FieldCase{"solver.continuation=1", "p.json: solver.continuation: must be true or false"},
        FieldCase{"solver.mp_min=-1", "p.json: solver.mp_min: must not be negative (kg)"},
        FieldCase{"model.gravity=[0,0]", "p.json: model.gravity: must have 3 values (x, y, z), got 2"},
        FieldCase{"model.payloadOffset=[0,0,null]", "p.json: model.payloadOffset[2]: must be a number"},
        FieldCase{"model.packagePath=\"x\"", "p.json: model.packagePath: must be a list of folders"},
        FieldCase{"model.urdf=\"\"", "p.json: model.urdf: is required (path of the arm's URDF)"},
        FieldCase{"motors.joint1={\"stallTorque\":5,\"noLoadSpeed\":2,\"rotorInertia\":-1}",
                  "p.json: motors.joint1.rotorInertia: must not be negative (kg·m²)"},
        FieldCase{"motors.joint1={\"stallTorque\":5}", "p.json: motors.joint1.noLoadSpeed: must be positive"},
        FieldCase{"motors=5", "p.json: motors: is a group of keys, not a value (--set)"},
        FieldCase{"solver.tol.x=1", "p.json: solver.tol.x: unknown key (--set)"},
        FieldCase{"=5", "p.json: --set needs KEY=VALUE, got '=5'"}),
    [](const ::testing::TestParamInfo<FieldCase>& info) { return "case" + std::to_string(info.index); });

TEST(BadField, NothingOverriddenIsValid) { EXPECT_EQ(errorWith({}), ""); }

}  // namespace
