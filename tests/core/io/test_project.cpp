// Project files: defaults, overrides, and one clear error naming the key for bad input.
#include "core/io/Project.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using payload::loadProjectString;
using payload::Project;
using payload::ProjectError;

const char* kMinimal = R"({
  "schema": 1,
  "model": {"urdf": "arm.urdf"},
  "task": {"q0": [60, -120], "qf": [120, -60]}
})";

// The message of the ProjectError thrown by f, or "" when none is thrown.
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const ProjectError& error) {
    return error.what();
  }
  return "";
}

std::string loadError(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return errorOf([&] { (void)loadProjectString(text, "/models/x", overrides, "p.json"); });
}

TEST(Project, MinimalFileTakesTheDocumentedDefaults) {
  const Project p = loadProjectString(kMinimal, "/models/x", {}, "p.json");
  EXPECT_EQ(p.urdfPath, "/models/x/arm.urdf");
  EXPECT_DOUBLE_EQ(p.task.tf, 1.0);
  EXPECT_DOUBLE_EQ(p.mp, 0.0);
  EXPECT_DOUBLE_EQ(p.gravity.z(), -9.81);
  EXPECT_EQ(p.solver.costates, payload::CostateFormulation::Paper);
  EXPECT_EQ(p.solver.solve.method, payload::SolverMethod::Collocation);
  EXPECT_EQ(p.solver.dynamics, payload::DynamicsKernel::Auto);
  EXPECT_DOUBLE_EQ(p.solver.solve.tol, 1e-3);
  EXPECT_DOUBLE_EQ(p.solver.search.epsilon, 1e-3);
  EXPECT_DOUBLE_EQ(p.solver.search.accuracy, 0.01);
  const Eigen::MatrixXd R = p.weights.R.matrix(2, "weights.R");
  EXPECT_DOUBLE_EQ(R(0, 0), 1e-5);
  EXPECT_DOUBLE_EQ(R(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(p.weights.Wp.matrix(2, "weights.Wp")(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(p.weights.W2.matrix(2, "weights.W2").norm(), 0.0);
}

TEST(Project, OverridesByDottedPath) {
  const Project p = loadProjectString(
      kMinimal, "",
      {"weights.W2=0.05", "task.tf=1.2", "task.q0=[30,-90]", "solver.costates=exact",
       "solver.method=\"shooting\"", "motors.joint1.stallTorque=120", "motors.joint1.noLoadSpeed=6"},
      "p.json");
  EXPECT_DOUBLE_EQ(p.weights.W2.matrix(2, "weights.W2")(1, 1), 0.05);
  EXPECT_DOUBLE_EQ(p.task.tf, 1.2);
  EXPECT_DOUBLE_EQ(p.task.q0Degrees[0], 30.0);
  EXPECT_DOUBLE_EQ(p.task.q0Degrees[1], -90.0);
  EXPECT_EQ(p.solver.costates, payload::CostateFormulation::Exact);
  EXPECT_EQ(p.solver.solve.method, payload::SolverMethod::Shooting);
  ASSERT_EQ(p.motors.count("joint1"), 1u);
  EXPECT_DOUBLE_EQ(p.motors.at("joint1").stallTorque, 120.0);

  const Project d = loadProjectString(kMinimal, "", {"weights.W2=[0.05,0.5]"}, "p.json");
  EXPECT_DOUBLE_EQ(d.weights.W2.matrix(2, "weights.W2")(0, 0), 0.05);
  EXPECT_DOUBLE_EQ(d.weights.W2.matrix(2, "weights.W2")(1, 1), 0.5);
}

TEST(Project, UnknownKeysAreErrorsNamingThem) {
  EXPECT_NE(loadError(R"({"model": {"urdf": "a", "colour": 1}, "task": {"q0": [0], "qf": [1]}})")
                .find("model.colour"),
            std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"weights.W3=1"}).find("weights.W3"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"solver=1"}).find("solver"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"motors.j1.torque=1"}).find("motors.j1.torque"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"tf"}).find("KEY=VALUE"), std::string::npos);
}

TEST(Project, BadValuesAreErrorsNamingTheKey) {
  EXPECT_NE(loadError(kMinimal, {"task.tf=0"}).find("task.tf"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"task.tf=-1"}).find("task.tf"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"task.tf=1e999"}).find("task.tf"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"task.tf=\"soon\""}).find("task.tf"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"task.qf=[1]"}).find("task.qf"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"payload.mp=-2"}).find("payload.mp"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"solver.costates=approximate"}).find("solver.costates"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"solver.dynamics=planar"}).find("solver.dynamics"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"solver.nodeCap=10.5"}).find("solver.nodeCap"), std::string::npos);
  EXPECT_NE(loadError(kMinimal, {"motors.j1.stallTorque=-5"}).find("motors.j1.stallTorque"),
            std::string::npos);
  EXPECT_NE(loadError(R"({"schema": 1, "task": {"q0": [0], "qf": [1]}})").find("model.urdf"),
            std::string::npos);
  EXPECT_NE(loadError("{ not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(
      loadError(R"({"schema": 1, "model": {"urdf": "a"}, "task": {"q0": [NaN], "qf": [1]}})").find("p.json"),
      std::string::npos);
}

TEST(Project, WeightsAndVectorsAreCheckedAgainstTheJointCount) {
  auto check = [](const std::vector<std::string>& overrides) {
    return errorOf([&] {
      const Project p = loadProjectString(kMinimal, "", overrides, "p.json");
      payload::validateForJoints(p, 2);
    });
  };
  EXPECT_EQ(check({}), "");
  EXPECT_EQ(check({"weights.W1=[[1,0.5],[0.5,1]]"}), "");
  EXPECT_NE(check({"weights.W1=[[1,0.5],[0.4,1]]"}).find("weights.W1: must be symmetric"), std::string::npos);
  EXPECT_NE(check({"weights.W2=[[1,2],[2,1]]"}).find("weights.W2: must be positive semi-definite"),
            std::string::npos);
  EXPECT_NE(check({"weights.R=0"}).find("weights.R: must be positive definite"), std::string::npos);
  EXPECT_NE(check({"weights.Wp=[1,2,3]"}).find("weights.Wp"), std::string::npos);
  EXPECT_NE(check({"weights.Wv=[[1,0,0],[0,1,0],[0,0,1]]"}).find("weights.Wv"), std::string::npos);
  EXPECT_NE(check({"task.qd0=[0,0,0]"}).find("task.qd0"), std::string::npos);
  EXPECT_NE(errorOf([&] {
              payload::validateForJoints(loadProjectString(kMinimal, "", {}, "p.json"), 3);
            }).find("task.q0"),
            std::string::npos);
}

TEST(Project, SavedJsonLoadsBackTheSame) {
  const Project a = loadProjectString(
      kMinimal, "/m",
      {"weights.W2=[0.05,0.5]", "weights.W1=[[2,1],[1,2]]", "payload.mp=3.5", "solver.costates=exact",
       "task.tf=1.3", "motors.j2.stallTorque=50", "motors.j2.noLoadSpeed=3", "solver.dynamics=\"spatial\""},
      "a.json");
  const Project b = loadProjectString(payload::projectToJson(a), "/m", {}, "b.json");
  EXPECT_EQ(b.urdfPath, a.urdfPath);
  EXPECT_DOUBLE_EQ(b.mp, 3.5);
  EXPECT_DOUBLE_EQ(b.task.tf, 1.3);
  EXPECT_EQ(b.solver.costates, payload::CostateFormulation::Exact);
  EXPECT_EQ(b.solver.dynamics, payload::DynamicsKernel::Spatial);
  EXPECT_EQ(b.weights.W1.matrix(2, "W1"), a.weights.W1.matrix(2, "W1"));
  EXPECT_EQ(b.weights.W2.matrix(2, "W2"), a.weights.W2.matrix(2, "W2"));
  EXPECT_DOUBLE_EQ(b.motors.at("j2").noLoadSpeed, 3.0);
}

}  // namespace
