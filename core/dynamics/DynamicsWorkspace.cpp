#include "core/dynamics/DynamicsWorkspace.hpp"

#include "core/dynamics/WorkspaceImpl.hpp"

namespace payload {

DynamicsWorkspace::DynamicsWorkspace(const RobotModel& model) : impl_(std::make_unique<Impl>(model)) {}
DynamicsWorkspace::~DynamicsWorkspace() = default;
DynamicsWorkspace::DynamicsWorkspace(DynamicsWorkspace&&) noexcept = default;
DynamicsWorkspace& DynamicsWorkspace::operator=(DynamicsWorkspace&&) noexcept = default;

int DynamicsWorkspace::dof() const { return impl_->n; }
DynamicsData<double>& DynamicsWorkspace::data() { return impl_->data; }
const DynamicsData<double>& DynamicsWorkspace::data() const { return impl_->data; }

const char* dynamicsKernelName(const RobotModel& model) {
  return PlanarChain::forModel(model, ChainConstants::fromModel(model)) ? "planar" : "spatial";
}

}  // namespace payload
