#include "core/direct/MeshRefinement.hpp"

#include "core/dynamics/ForwardDynamics.hpp"

#include <algorithm>
#include <cmath>

namespace payload::direct {

namespace {

// Simpson weight of point j on the mesh `nodes` (s): h_0/6 at 0, (h_{k−1} + h_k)/6 at inner
// node k, 4h_k/6 at the midpoint of interval k, h_{N−1}/6 at tf.
double weight(const Eigen::VectorXd& nodes, int j) {
  const int N = static_cast<int>(nodes.size()) - 1;
  const int k = j / 2;
  if (j % 2 == 1) return 4.0 * (nodes(k + 1) - nodes(k)) / 6.0;
  return ((k > 0 ? nodes(k) - nodes(k - 1) : 0.0) + (k < N ? nodes(k + 1) - nodes(k) : 0.0)) / 6.0;
}

// The old interval holding t and σ within it.
int locate(const Eigen::VectorXd& nodes, double t, double& sigma) {
  const int N = static_cast<int>(nodes.size()) - 1;
  const int k = std::clamp(
      static_cast<int>(std::upper_bound(nodes.data(), nodes.data() + N, t) - nodes.data()) - 1, 0, N - 1);
  sigma = (t - nodes(k)) / (nodes(k + 1) - nodes(k));
  return k;
}

}  // namespace

Eigen::VectorXd payloadErrorPerInterval(const RobotModel& model, double mp, const HsInterpolant& motion,
                                        const Eigen::MatrixXd& lambda) {
  const int N = motion.intervals();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(N);
  DynamicsWorkspace ws(model);
  HsInterpolant::Sample s;
  Eigen::VectorXd qdd;
  for (int k = 0; k < N; ++k) {
    const double h = motion.width(k);
    Eigen::VectorXd integral;  // ∫|r_i| dt over interval k: rad, rad/s
    for (double sigma : {0.25, 0.75}) {
      motion.evaluate(k, sigma, s);
      forwardDynamics(ws, s.q, s.qd, s.U, mp, qdd);  // Eq. 5–6
      Eigen::VectorXd r(2 * s.q.size());
      r << s.dq - s.qd, s.dqd - qdd;
      if (integral.size() == 0) integral = Eigen::VectorXd::Zero(r.size());
      integral += h / 3.0 * r.cwiseAbs();
    }
    double e = 0.0;  // kg
    for (int i = 0; i < integral.size(); ++i) {
      const double l = lambda(i, k);
      if (std::isfinite(l)) e += std::abs(l) * integral(i);
    }
    out(k) = e;
  }
  return out;
}

Eigen::VectorXd splitIntervals(const Eigen::VectorXd& nodes, const std::vector<bool>& split) {
  const int N = static_cast<int>(nodes.size()) - 1;
  std::vector<double> out;
  out.reserve(2 * N + 1);
  for (int k = 0; k < N; ++k) {
    out.push_back(nodes(k));
    if (split[static_cast<size_t>(k)]) out.push_back(0.5 * (nodes(k) + nodes(k + 1)));
  }
  out.push_back(nodes(N));
  return Eigen::Map<const Eigen::VectorXd>(out.data(), static_cast<long>(out.size()));
}

Eigen::MatrixXd pointsOnMesh(const HsInterpolant& motion, const Eigen::VectorXd& newNodes) {
  const int N = static_cast<int>(newNodes.size()) - 1;
  HsInterpolant::Sample s;
  motion.evaluate(0, 0.0, s);
  const int n = static_cast<int>(s.q.size());
  Eigen::MatrixXd out(3 * n, 2 * N + 1);
  for (int j = 0; j <= 2 * N; ++j) {
    const int k = j / 2;
    const double t = j % 2 == 1 ? 0.5 * (newNodes(k) + newNodes(k + 1)) : newNodes(k);
    motion.evaluateAt(t, s);
    out.col(j) << s.q, s.qd, s.U;
  }
  return out;
}

NlpMultipliers transferMultipliers(const NlpMultipliers& old, const Eigen::VectorXd& oldNodes,
                                   const Eigen::VectorXd& newNodes, int n) {
  const int N0 = static_cast<int>(oldNodes.size()) - 1, N1 = static_cast<int>(newNodes.size()) - 1;
  const int P0 = 2 * N0 + 1, P1 = 2 * N1 + 1;
  const int w = 3 * n;
  NlpMultipliers out;
  out.zL.resize(P1 * w + 1);
  out.zU.resize(P1 * w + 1);
  out.lambda.resize(N1 * 4 * n + P1 * n);
  const double oldBounds = N0 * 4 * n, newBounds = N1 * 4 * n;
  for (int j = 0; j < P1; ++j) {
    const int k1 = j / 2;
    const double t = j % 2 == 1 ? 0.5 * (newNodes(k1) + newNodes(k1 + 1)) : newNodes(k1);
    double sigma = 0.0;
    const int k0 = locate(oldNodes, t, sigma);
    // The old point(s) whose densities this point takes.
    int p = -1, p2 = -1;
    constexpr double eps = 1e-9;
    if (std::abs(sigma) < eps)
      p = 2 * k0;
    else if (std::abs(sigma - 0.5) < eps)
      p = 2 * k0 + 1;
    else if (std::abs(sigma - 1.0) < eps)
      p = 2 * k0 + 2;
    else if (sigma < 0.5) {
      p = 2 * k0;
      p2 = 2 * k0 + 1;
    } else {
      p = 2 * k0 + 1;
      p2 = 2 * k0 + 2;
    }
    const double wNew = weight(newNodes, j);
    auto carry = [&](const Eigen::VectorXd& from, int offsetOld, int offsetNew, int count,
                     Eigen::VectorXd& to, int strideOld, int strideNew) {
      for (int r = 0; r < count; ++r) {
        double density = from(offsetOld + p * strideOld + r) / weight(oldNodes, p);
        if (p2 >= 0) density = 0.5 * (density + from(offsetOld + p2 * strideOld + r) / weight(oldNodes, p2));
        to(offsetNew + j * strideNew + r) = density * wNew;
      }
    };
    carry(old.zL, 0, 0, w, out.zL, w, w);
    carry(old.zU, 0, 0, w, out.zU, w, w);
    carry(old.lambda, static_cast<int>(oldBounds), static_cast<int>(newBounds), n, out.lambda, n, n);
  }
  out.zL(P1 * w) = old.zL(P0 * w);  // mp ≥ 0
  out.zU(P1 * w) = old.zU(P0 * w);
  for (int k1 = 0; k1 < N1; ++k1) {
    double sigma = 0.0;
    const int k0 = locate(oldNodes, 0.5 * (newNodes(k1) + newNodes(k1 + 1)), sigma);
    const double ratio = (newNodes(k1 + 1) - newNodes(k1)) / (oldNodes(k0 + 1) - oldNodes(k0));
    for (int r = 0; r < 2 * n; ++r) {  // Hermite rows: ∝ h
      out.lambda(k1 * 4 * n + r) = ratio * old.lambda(k0 * 4 * n + r);
    }
    for (int r = 2 * n; r < 4 * n; ++r)
      out.lambda(k1 * 4 * n + r) = old.lambda(k0 * 4 * n + r);  // Simpson rows
  }
  return out;
}

}  // namespace payload::direct
