#include "core/dynamics/DynamicsWorkspace.hpp"

#include "core/dynamics/WorkspaceImpl.hpp"

#include <stdexcept>
#include <utility>

namespace payload {

namespace {

std::shared_ptr<const DynamicsModel> present(std::shared_ptr<const DynamicsModel> model) {
  if (!model) throw std::invalid_argument("DynamicsWorkspace: no DynamicsModel");
  return model;
}

}  // namespace

DynamicsWorkspace::DynamicsWorkspace(std::shared_ptr<const DynamicsModel> model)
    : impl_(std::make_unique<Impl>(present(std::move(model)))) {}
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
  return DynamicsModel(model).planar ? "planar" : "spatial";
}

}  // namespace payload
