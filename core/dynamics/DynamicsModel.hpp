#pragma once

// The arm as the dynamics algorithms read it, Pinocchio's Model: built once from a
// RobotModel and never changed after, so one instance is shared read-only by every thread and
// every workspace (std::shared_ptr<const DynamicsModel>). What an evaluation writes lives in
// DynamicsData (Pinocchio's Data): pure scratch, one per thread.

#include "core/dynamics/ChainConstants.hpp"
#include "core/dynamics/PlanarChain.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace payload {

struct DynamicsModel {
  // Throws ModelError for an empty or inconsistent model, a zero joint axis, a negative mass
  // or armature, or more than kMaxChainJoints joints (core/base/InputLimits.hpp, where the
  // loader refuses longer chains).
  explicit DynamicsModel(const RobotModel& model);
  static std::shared_ptr<const DynamicsModel> build(const RobotModel& model);

  int dof() const { return chain.dof(); }

  std::string name;                   // the RobotModel's, for messages
  ChainConstants chain;               // per joint its transform's pieces, per body its inertia
  std::optional<PlanarChain> planar;  // set when the planar kernel runs (PlanarChain::forModel)
  std::vector<Eigen::Vector3d> com;   // m, each body's centre of mass, body frame
  Eigen::Vector3d gravity;            // m/s², world (= root link frame)
};

}  // namespace payload
