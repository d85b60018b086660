#include "core/dynamics/DynamicsWorkspace.hpp"

#include "core/dynamics/WorkspaceImpl.hpp"

#include <utility>

namespace payload {

DynamicsWorkspace::DynamicsWorkspace(std::shared_ptr<const DynamicsModel> model)
    : impl_(std::make_unique<Impl>(std::move(model))) {}
DynamicsWorkspace::DynamicsWorkspace(const RobotModel& model) : DynamicsWorkspace(DynamicsModel::build(model)) {}
DynamicsWorkspace::~DynamicsWorkspace() = default;
DynamicsWorkspace::DynamicsWorkspace(DynamicsWorkspace&&) noexcept = default;
DynamicsWorkspace& DynamicsWorkspace::operator=(DynamicsWorkspace&&) noexcept = default;

int DynamicsWorkspace::dof() const { return impl_->n; }
const DynamicsModel& DynamicsWorkspace::model() const { return *impl_->model; }
const std::shared_ptr<const DynamicsModel>& DynamicsWorkspace::sharedModel() const { return impl_->model; }
DynamicsData<double>& DynamicsWorkspace::data() { return impl_->data; }
const DynamicsData<double>& DynamicsWorkspace::data() const { return impl_->data; }

const char* dynamicsKernelName(const RobotModel& model) {
  return PlanarChain::forModel(model, ChainConstants::fromModel(model)) ? "planar" : "spatial";
}

}  // namespace payload
