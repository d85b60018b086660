#include "core/bvp/MeshRefinement.hpp"

#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/BvpSolution.hpp"
#include "core/bvp/PointPool.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace payload::bvp {

bool intervalResiduals(BvpProblem& problem, const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                       const Eigen::MatrixXd& f, double relTol, double absTol, Eigen::VectorXd& residuals,
                       const Eigen::MatrixXd* fMid, const Evaluators* evaluators) {
  static const double kOffset = 0.5 * std::sqrt(3.0 / 7.0);
  static const double kPoints[3] = {0.5 - kOffset, 0.5, 0.5 + kOffset};
  static const double kWeights[3] = {49.0 / 180.0, 16.0 / 45.0, 49.0 / 180.0};
  const int n = static_cast<int>(t.size());
  const int d = static_cast<int>(y.rows());
  const double threshold = absTol / relTol;
  residuals.resize(n - 1);
  // Intervals [begin, end) on one problem object (one thread).
  auto check = [&](BvpProblem& on, int begin, int end) {
    Eigen::VectorXd S(d), dS(d), fS(d);
    for (int i = begin; i < end; ++i) {
      const double h = t(i + 1) - t(i);
      double sum = 0.0;
      for (int k = 0; k < 3; ++k) {
        hermite(h, kPoints[k], y.col(i), y.col(i + 1), f.col(i), f.col(i + 1), S, &dS);
        if (k == 1 && fMid) {
          fS = fMid->col(i);
        } else {
          on.evaluate(t(i) + kPoints[k] * h, S, fS, nullptr);
        }
        const Eigen::ArrayXd scale = fS.array().abs().max(threshold);
        sum += kWeights[k] * ((dS - fS).array() / scale).square().sum();
      }
      residuals(i) = std::sqrt(h * sum);
    }
  };
  if (evaluators) {
    evaluators->run(n - 1, check);
  } else {
    check(problem, 0, n - 1);
  }
  return residuals.allFinite();
}

void refineMesh(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, const Eigen::MatrixXd& f,
                const Eigen::VectorXd& residuals, double relTol, Eigen::VectorXd& newT,
                Eigen::MatrixXd& newY, bool merge) {
  const int n = static_cast<int>(t.size());
  const int d = static_cast<int>(y.rows());
  const double removeBelow = relTol / 20.0;
  std::vector<double> times;
  times.reserve(static_cast<size_t>(3 * n));
  times.push_back(t(0));
  int i = 0;
  while (i + 1 < n) {
    const double h = t(i + 1) - t(i);
    const bool quiet3 = merge && i + 3 < n && residuals(i) < removeBelow && residuals(i + 1) < removeBelow &&
                        residuals(i + 2) < removeBelow;
    if (quiet3) {
      // Three quiet intervals become two.
      times.push_back(0.5 * (t(i) + t(i + 3)));
      times.push_back(t(i + 3));
      i += 3;
      continue;
    }
    if (residuals(i) > relTol) {
      // Split into 1 + ⌈√(res/relTol) − 1⌉ pieces, at most 5: one new point just above the
      // tolerance, more where the residual is far above it (a saturation switch, where
      // the residual falls only about linearly with h).
      const int pieces = std::min(5, 1 + static_cast<int>(std::ceil(std::sqrt(residuals(i) / relTol) - 1.0)));
      for (int k = 1; k < pieces; ++k) times.push_back(t(i) + h * k / pieces);
    }
    times.push_back(t(i + 1));
    ++i;
  }
  const int m = static_cast<int>(times.size());
  newT = Eigen::Map<const Eigen::VectorXd>(times.data(), m);
  newY.resize(d, m);
  Eigen::VectorXd value(d);
  int interval = 0;
  for (int k = 0; k < m; ++k) {
    while (interval + 2 < n && t(interval + 1) <= newT(k)) ++interval;
    const double h = t(interval + 1) - t(interval);
    const double s = std::clamp((newT(k) - t(interval)) / h, 0.0, 1.0);
    hermite(h, s, y.col(interval), y.col(interval + 1), f.col(interval), f.col(interval + 1), value);
    newY.col(k) = value;
  }
  // Mesh points that were kept keep their exact values.
  newY.col(0) = y.col(0);
  newY.col(m - 1) = y.col(n - 1);
}

}  // namespace payload::bvp
