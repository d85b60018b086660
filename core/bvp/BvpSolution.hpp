#pragma once

// What a BVP solve returns: status with the reason, statistics, and the solution on its
// final mesh with C¹ piecewise-cubic (Hermite) dense output. Immutable once made, so it
// can cross threads by value.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace payload::bvp {

enum class BvpStatus {
  Converged,
  SingularJacobian,
  NewtonStalled,
  NodeCap,
  IterationCap,
  TimeCap,
  Cancelled,
  NonFinite,
  BadInput,
};

// A short stable identifier ("converged", "singular_jacobian", ...) for JSON and logs.
const char* statusName(BvpStatus status);
// A sentence for people.
const char* statusDescription(BvpStatus status);

struct BvpStatistics {
  int newtonIterations = 0;     // Newton steps taken, over all meshes
  int jacobianEvaluations = 0;  // collocation Jacobians assembled and factored
  int meshRefinements = 0;      // meshes solved after the first
  int nodes = 0;                // final mesh size
  double maxResidual = 0.0;     // largest scaled interval residual on the final mesh
  double time_s = 0.0;          // wall time of the solve, s
};

struct BvpSolution {
  BvpStatus status = BvpStatus::BadInput;
  std::string message;  // the reason in words, with figures
  BvpStatistics stats;
  Eigen::VectorXd t;   // mesh, increasing (s for the optimal-control problems)
  Eigen::MatrixXd y;   // d × nodes, solution at the mesh points
  Eigen::MatrixXd yp;  // d × nodes, f(t, y) at the mesh points (slopes of the interpolant)

  bool converged() const { return status == BvpStatus::Converged; }
  int dimension() const { return static_cast<int>(y.rows()); }
  int nodes() const { return static_cast<int>(t.size()); }

  // Dense output: the C¹ cubic Hermite interpolant through (t_i, y_i, yp_i); t is clamped
  // to the mesh's span.
  Eigen::VectorXd sample(double time) const;
  // Its time derivative.
  Eigen::VectorXd sampleDerivative(double time) const;
};

// The cubic Hermite interpolant of the interval [t0, t0 + h] at t0 + s·h, s ∈ [0, 1]:
// value (and, when derivative is not null, d/dt).
void hermite(double h, double s, const Eigen::Ref<const Eigen::VectorXd>& y0,
             const Eigen::Ref<const Eigen::VectorXd>& y1, const Eigen::Ref<const Eigen::VectorXd>& f0,
             const Eigen::Ref<const Eigen::VectorXd>& f1, Eigen::Ref<Eigen::VectorXd> value,
             Eigen::VectorXd* derivative = nullptr);

// Index i of the mesh interval [t_i, t_{i+1}] holding time (clamped to the mesh).
int findInterval(const Eigen::VectorXd& mesh, double time);

}  // namespace payload::bvp
