#include "core/dynamics/DynamicsModel.hpp"

#include "core/base/InputLimits.hpp"

#include <string>

namespace payload {

DynamicsModel::DynamicsModel(const RobotModel& model)
    : name(model.name), chain(ChainConstants::fromModel(model)), gravity(model.gravity) {
  if (chain.dof() > kMaxChainJoints) {
    throw ModelError("dynamics: model '" + model.name + "' has " + std::to_string(chain.dof()) +
                     " joints; the dynamics support 1 to " + std::to_string(kMaxChainJoints));
  }
  planar = PlanarChain::forModel(model, chain);
  com.reserve(model.bodies.size());
  for (const BodyInertia& b : model.bodies) com.push_back(b.com);
}

std::shared_ptr<const DynamicsModel> DynamicsModel::build(const RobotModel& model) {
  return std::make_shared<const DynamicsModel>(model);
}

}  // namespace payload
