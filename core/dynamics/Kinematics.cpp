#include "core/dynamics/Kinematics.hxx"

namespace payload {

template void forwardKinematics<double>(const DynamicsModel&, DynamicsData<double>&, const Eigen::VectorXd&);

Eigen::Isometry3d bodyFrame(const DynamicsData<double>& data, int i) {
  if (i < 0 || i >= data.dof()) throw std::invalid_argument("bodyFrame: body index out of range");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = data.Rworld[static_cast<std::size_t>(i)];
  T.translation() = data.pworld[static_cast<std::size_t>(i)];
  return T;
}

void payloadJacobian(const DynamicsModel& model, DynamicsData<double>& data, const Eigen::VectorXd& q,
                     Eigen::Matrix3Xd& J) {
  const int n = data.dof();
  if (J.cols() != n) throw std::invalid_argument("payloadJacobian: J must be 3×n");
  forwardKinematics(model, data, q);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector3d axisWorld = data.Rworld[k] * model.chain.joints[k].axis;
    if (model.chain.joints[k].prismatic)
      J.col(i) = axisWorld;
    else
      J.col(i) = axisWorld.cross(data.payloadPosition - data.pworld[k]);
  }
}

}  // namespace payload
