#pragma once

// Everything one thread needs to evaluate the dynamics of one model repeatedly without
// allocating: the double DynamicsData, the Cholesky factor of D(q), scratch matrices and the
// AD derivative engine. Build one per model and per thread; not shareable across threads.
// The model's numbers are taken at construction (ChainConstants) and must not change while
// the workspace lives: a workspace reuses D(q)'s factorisation and C + G when called again
// with the same model object, gravity, q, q̇ and mp (bit for bit); for an edited model, build
// a new workspace.

#include "core/dynamics/DynamicsData.hpp"

#include <memory>

namespace payload {

// "planar" or "spatial": the kernel the dynamics of `model` run on (DynamicsData::planar,
// RobotModel::dynamicsKernel). Throws ModelError for an inconsistent model.
const char* dynamicsKernelName(const RobotModel& model);

class DynamicsWorkspace {
 public:
  // Throws ModelError for an empty or inconsistent model, or more than kMaxChainJoints joints
  // (core/base/InputLimits.hpp, where the loader refuses longer chains).
  explicit DynamicsWorkspace(const RobotModel& model);
  ~DynamicsWorkspace();
  DynamicsWorkspace(DynamicsWorkspace&&) noexcept;
  DynamicsWorkspace& operator=(DynamicsWorkspace&&) noexcept;
  DynamicsWorkspace(const DynamicsWorkspace&) = delete;
  DynamicsWorkspace& operator=(const DynamicsWorkspace&) = delete;

  int dof() const;
  // The double data of the last call (frames from the last kinematics, D from the last CRBA).
  DynamicsData<double>& data();
  const DynamicsData<double>& data() const;

  struct Impl;  // core/dynamics/WorkspaceImpl.hpp
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace payload
