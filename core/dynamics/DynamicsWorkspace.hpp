#pragma once

// Everything one thread needs to evaluate the dynamics of one arm repeatedly without
// allocating: the shared, immutable DynamicsModel and this thread's scratch (the double
// DynamicsData, the Cholesky factor of D(q), scratch matrices and the AD derivative engine).
// Build one per thread from the same DynamicsModel; a workspace is not shareable across
// threads. It reuses D(q)'s factorisation and C + G when called again with the same q, q̇
// and mp (bit for bit).

#include "core/dynamics/DynamicsData.hpp"

#include <memory>

namespace payload {

// "planar" or "spatial": the kernel the dynamics of `model` run on (DynamicsModel::planar,
// RobotModel::dynamicsKernel). Throws ModelError for an inconsistent model.
const char* dynamicsKernelName(const RobotModel& model);

class DynamicsWorkspace {
 public:
  // Scratch for `model`, which the workspace shares.
  explicit DynamicsWorkspace(std::shared_ptr<const DynamicsModel> model);
  // The same with a DynamicsModel of its own (DynamicsModel::build): for one thread's use.
  // Throws ModelError as DynamicsModel's constructor does.
  explicit DynamicsWorkspace(const RobotModel& model);
  ~DynamicsWorkspace();
  DynamicsWorkspace(DynamicsWorkspace&&) noexcept;
  DynamicsWorkspace& operator=(DynamicsWorkspace&&) noexcept;
  DynamicsWorkspace(const DynamicsWorkspace&) = delete;
  DynamicsWorkspace& operator=(const DynamicsWorkspace&) = delete;

  int dof() const;
  const DynamicsModel& model() const;
  const std::shared_ptr<const DynamicsModel>& sharedModel() const;
  // The double data of the last call (frames from the last kinematics, D from the last CRBA).
  DynamicsData<double>& data();
  const DynamicsData<double>& data() const;

  struct Impl;  // core/dynamics/WorkspaceImpl.hpp
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace payload
