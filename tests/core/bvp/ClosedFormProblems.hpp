#pragma once

// Boundary-value problems with closed-form solutions, shared by the collocation and the
// multiple-shooting tests.

#include "core/bvp/BvpProblem.hpp"

#include <Eigen/Core>

#include <atomic>
#include <cmath>

namespace payload::bvptest {

// y'' = −y, y(0) = 0, y(π/2) = 1: y = sin t.
class Harmonic : public bvp::BvpProblem {
 public:
  int dimension() const override { return 2; }
  void evaluate(double, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    ++calls;
    if (cancelAfter > 0 && calls >= cancelAfter && flag) *flag = true;
    f.resize(2);
    f << y(1), -y(0);
    if (J) {
      J->resize(2, 2);
      *J << 0, 1, -1, 0;
    }
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    g.resize(2);
    g << ya(0), yb(0) - 1.0;
    if (A) *A << 1, 0, 0, 0;
    if (B) *B << 0, 0, 1, 0;
  }
  long calls = 0;                      // evaluations so far
  long cancelAfter = 0;                // > 0: set *flag at this many evaluations
  std::atomic<bool>* flag = nullptr;
};

// Bratu: y'' + λ e^y = 0, y(0) = y(1) = 0. For λ below ≈ 3.5138 two solutions exist; the
// lower one is y = −2 ln(cosh((x − ½)θ/2) / cosh(θ/4)) with θ = √(2λ) cosh(θ/4).
class Bratu : public bvp::BvpProblem {
 public:
  explicit Bratu(double lambda) : lambda_(lambda) {}
  int dimension() const override { return 2; }
  void evaluate(double, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    f.resize(2);
    f << y(1), -lambda_ * std::exp(y(0));
    if (J) {
      J->resize(2, 2);
      *J << 0, 1, -lambda_ * std::exp(y(0)), 0;
    }
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    g.resize(2);
    g << ya(0), yb(0);
    if (A) *A << 1, 0, 0, 0;
    if (B) *B << 0, 0, 1, 0;
  }
  double exact(double x) const {
    double theta = 1.0;
    for (int k = 0; k < 200; ++k)
      theta = std::sqrt(2 * lambda_) * std::cosh(theta / 4);  // fixed point, lower branch
    return -2.0 * std::log(std::cosh((x - 0.5) * theta / 2) / std::cosh(theta / 4));
  }

 private:
  double lambda_;
};

}  // namespace payload::bvptest
