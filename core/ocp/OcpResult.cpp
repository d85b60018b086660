#include "core/ocp/OcpResult.hpp"

#include "core/ocp/HamiltonianSystem.hpp"

namespace payload {

double terminalError(const OptimalControlProblem& problem, const Eigen::VectorXd& yFinal) {
  const int n = problem.dof();
  const Eigen::VectorXd ep = yFinal.segment(0, n) - problem.qf;
  const Eigen::VectorXd ev = yFinal.segment(n, n) - problem.qdf;
  return 0.5 * ep.dot(problem.Wp * ep) + 0.5 * ev.dot(problem.Wv * ev);
}

Trajectory sampleTrajectory(const OcpResult& result, int samples) {
  const int n = result.dof();
  Trajectory out;
  if (samples < 2 || result.bvp.nodes() < 2) return out;
  HamiltonianSystem system(result.problem);
  const double tf = result.problem.tf;
  const double rho = result.costateScale;
  out.t = Eigen::VectorXd::LinSpaced(samples, 0.0, tf);
  for (Eigen::MatrixXd* m : {&out.q, &out.qd, &out.U, &out.Uplus, &out.Uminus, &out.switching})
    m->resize(n, samples);
  out.lambda.resize(2 * n, samples);
  out.saturated.resize(n, samples);
  out.payload.resize(3, samples);
  out.H.resize(samples);
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd y = result.bvp.sample(out.t(k));
    out.q.col(k) = y.segment(0, n);
    out.qd.col(k) = y.segment(n, n);
    out.lambda.col(k) = rho * y.segment(2 * n, 2 * n);
    const ControlValue control = system.control(y);
    out.U.col(k) = control.U;
    out.Uplus.col(k) = control.Uplus;
    out.Uminus.col(k) = control.Uminus;
    out.switching.col(k) = control.unclipped;
    out.saturated.col(k) = control.saturated;
    out.H(k) = system.hamiltonian(y);
    out.payload.col(k) = system.payloadPosition(out.q.col(k));
  }
  return out;
}

Eigen::VectorXd saturationFractions(const OcpResult& result, int samples) {
  const int n = result.dof();
  Eigen::VectorXd fraction = Eigen::VectorXd::Zero(n);
  if (result.bvp.nodes() < 2 || samples < 2) return fraction;
  HamiltonianSystem system(result.problem);
  for (int k = 0; k < samples; ++k) {
    const double t = result.problem.tf * k / (samples - 1);
    const ControlValue control = system.control(result.bvp.sample(t));
    for (int i = 0; i < n; ++i) fraction(i) += control.saturated(i) != 0 ? 1.0 : 0.0;
  }
  return fraction / samples;
}

}  // namespace payload
