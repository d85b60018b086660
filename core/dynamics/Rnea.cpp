#include "core/dynamics/Rnea.hxx"

namespace payload {

template void rnea<double>(const DynamicsModel&, DynamicsData<double>&, const Eigen::VectorXd&,
                           const Eigen::VectorXd&, const Eigen::VectorXd&, double, const Eigen::Vector3d&);

}  // namespace payload
