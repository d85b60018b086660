#pragma once

// Template bodies of Kinematics.hpp; included by the .cpp files that instantiate them.

#include "core/dynamics/Kinematics.hpp"
#include "core/dynamics/SpatialOps.hpp"

#include <stdexcept>

namespace payload {

template <class Scalar>
void forwardKinematics(const DynamicsModel& model, DynamicsData<Scalar>& data, const VectorX<Scalar>& q) {
  const int n = data.dof();
  if (q.size() != n) throw std::invalid_argument("forwardKinematics: q has the wrong size");
  spatial::jointTransforms(model.chain, data, q);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (i == 0) {
      data.Rworld[k] = data.Rrel[k];
      data.pworld[k] = data.prel[k];
    } else {
      data.Rworld[k] = spatial::mul(data.Rworld[k - 1], data.Rrel[k]);
      data.pworld[k] = data.pworld[k - 1] + spatial::mul(data.Rworld[k - 1], data.prel[k]);
    }
  }
  const auto tip = static_cast<std::size_t>(n - 1);
  data.payloadPosition = data.pworld[tip] + spatial::mulVC(data.Rworld[tip], model.chain.payloadOffset);
}

}  // namespace payload
