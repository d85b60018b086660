#include "core/dynamics/Crba.hxx"

namespace payload {

template void crba<double>(const DynamicsModel&, DynamicsData<double>&, const Eigen::VectorXd&, double);

}  // namespace payload
