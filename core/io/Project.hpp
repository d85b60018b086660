#pragma once

// A project file (JSON, "schema": 1): which arm, its motors, the task, the penalty
// matrices, the payload and the solver settings. Every key has a documented default
// (docs/project-format.md); an unknown key, a NaN/Inf, a wrong vector length, tf ≤ 0, a
// non-symmetric or indefinite weight matrix is a ProjectError naming the key.

#include "core/model/DynamicsKernel.hpp"
#include "core/model/JointConstraints.hpp"
#include "core/ocp/Formulation.hpp"
#include "core/ocp/SolveSettings.hpp"

#include <Eigen/Core>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace payload {

class ProjectError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MotorEntry {
  double stallTorque = 0.0;   // τs, N·m (revolute) or N (prismatic)
  double noLoadSpeed = 0.0;   // ωm, rad/s or m/s
  double rotorInertia = 0.0;  // kg·m² (kg), reflected through the gear (G²·Jm); 0 = none
};

struct TaskSettings {
  std::vector<double> q0Degrees, qfDegrees;    // deg (m for prismatic joints)
  std::vector<double> qd0Degrees, qdfDegrees;  // deg/s (m/s); empty: zero
  double tf = 1.0;                             // s
};

// One penalty matrix as written: a number (times I), a diagonal list, or a full matrix.
// The joint count is known only with the model: matrix(n) resolves it.
struct WeightSpec {
  enum class Form { Scalar, Diagonal, Full } form = Form::Scalar;
  double scalar = 0.0;
  std::vector<double> diagonal;
  Eigen::MatrixXd full;
  // n × n; ProjectError naming key when the size does not fit n.
  Eigen::MatrixXd matrix(int n, const std::string& key) const;
};

struct WeightSettings {
  WeightSpec W1, W2, R, Wp, Wv;  // Eq. 7–9: L = ½‖X1‖²_W1 + ½‖X2‖²_W2 + ½‖U‖²_R; ½‖ep‖²_Wp + ½‖ev‖²_Wv
};

struct SolverSettings {
  CostateFormulation costates = CostateFormulation::Paper;  // solver.costates
  DynamicsKernel dynamics = DynamicsKernel::Auto;           // solver.dynamics: "auto" or "spatial"
  OcpSolveSettings solve;         // one solve: solver.method, tol, absTol, nodeCap, … threads
  PayloadSearchSettings search;   // the search: solver.mp_min, step, payloadAccuracy, epsilon, …
};

struct Project {
  std::string sourceFile;  // the project file ("" for an embedded one)
  std::string name;
  // Model.
  std::string urdf;      // as written (relative to the project file's folder)
  std::string urdfPath;  // resolved
  std::string tipLink;   // "" = the URDF's unique leaf
  Eigen::Vector3d payloadOffset = Eigen::Vector3d::Zero();     // m, tip link frame
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // m/s², world
  std::vector<std::string> packagePath;                        // for package:// meshes
  // Joints off the chain held at these positions (deg for revolute, m for prismatic);
  // unnamed ones at 0 (or their nearest limit).
  std::map<std::string, double> lockedJoints;
  std::map<std::string, MotorEntry> motors;                    // by joint name; missing: URDF limits
  JointConstraints constraints;                                // URDF limits enforced (constraints.*)
  TaskSettings task;
  WeightSettings weights;
  double mp = 0.0;  // kg, payload of a single solve
  SolverSettings solver;
};

// Reads and validates a project file; overrides ("KEY=VALUE", KEY a dotted path, VALUE in
// JSON) are applied before validation. Paths are resolved against the file's folder.
Project loadProjectFile(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from text (baseDirectory resolves the URDF path).
Project loadProjectString(const std::string& text, const std::string& baseDirectory,
                          const std::vector<std::string>& overrides = {},
                          const std::string& sourceName = "<string>");

// The project as a JSON document (schema 1), every key written, paths as given.
std::string projectToJson(const Project& project);

// Checks the parts that need the arm: vector lengths in task and motors, weights n × n,
// symmetric, positive semi-definite (R positive definite). ProjectError naming the key.
void validateForJoints(const Project& project, int n);

}  // namespace payload
