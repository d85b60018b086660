#include "core/io/TrajectoryCsv.hpp"

#include "core/ocp/OcpResult.hpp"

#include <cstdio>

namespace payload {

namespace {

void appendNumber(std::string& out, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  out += buffer;
}

}  // namespace

std::string trajectoryCsv(const OcpResult& result, int samples) {
  return trajectoryCsv(sampleTrajectory(result, samples), result.problem.model.get());
}

std::string trajectoryCsv(const Trajectory& tr, const RobotModel* model) {
  const int n = static_cast<int>(tr.q.rows());
  std::string out;
  // Units: revolute joints in rad, rad/s, N·m; prismatic in m, m/s, N.
  std::vector<bool> prismatic(static_cast<size_t>(n), false);
  for (int i = 0; i < n && model && i < static_cast<int>(model->joints.size()); ++i) {
    prismatic[static_cast<size_t>(i)] = model->joints[static_cast<size_t>(i)].type == JointType::Prismatic;
  }
  auto unit = [&](int i, const char* revolute, const char* linear) {
    return prismatic[static_cast<size_t>(i)] ? linear : revolute;
  };
  out += "t [s]";
  for (int i = 0; i < n; ++i) out += ",q" + std::to_string(i + 1) + " [" + unit(i, "rad", "m") + "]";
  for (int i = 0; i < n; ++i) out += ",qd" + std::to_string(i + 1) + " [" + unit(i, "rad/s", "m/s") + "]";
  for (int i = 0; i < n; ++i) out += ",u" + std::to_string(i + 1) + " [" + unit(i, "N*m", "N") + "]";
  for (int i = 0; i < n; ++i) out += ",Uplus" + std::to_string(i + 1) + " [" + unit(i, "N*m", "N") + "]";
  for (int i = 0; i < n; ++i) out += ",Uminus" + std::to_string(i + 1) + " [" + unit(i, "N*m", "N") + "]";
  // Costates: [λ1; λ2], in the cost's units per state unit (no fixed physical unit).
  for (int j = 0; j < 2 * n; ++j) out += ",lambda" + std::to_string(j + 1);
  out += ",x [m],y [m],z [m]\n";
  for (int k = 0; k < tr.t.size(); ++k) {
    appendNumber(out, tr.t(k));
    for (const Eigen::MatrixXd* m : {&tr.q, &tr.qd, &tr.U, &tr.Uplus, &tr.Uminus, &tr.lambda}) {
      for (int r = 0; r < m->rows(); ++r) {
        out += ',';
        appendNumber(out, (*m)(r, k));
      }
    }
    for (int r = 0; r < 3; ++r) {
      out += ',';
      appendNumber(out, tr.payload(r, k));
    }
    out += '\n';
  }
  return out;
}

}  // namespace payload
