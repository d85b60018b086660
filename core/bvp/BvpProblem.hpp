#pragma once

// A two-point boundary value problem y'(t) = f(t, y), g(y(a), y(b)) = 0, for any
// first-order system of dimension d with d boundary conditions. The solvers call these
// at every node and midpoint in every Newton iteration, so implementations keep their
// scratch space in members: one solve per problem object at a time.

#include <Eigen/Core>

#include <memory>

namespace payload::bvp {

class BvpProblem {
 public:
  virtual ~BvpProblem() = default;

  // d, the number of components of y (and of boundary conditions).
  virtual int dimension() const = 0;

  // f = f(t, y); when J is not null also J = ∂f/∂y (d×d). At a kink of f (a saturation)
  // J may be either one-sided derivative (a generalized derivative).
  virtual void evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) = 0;

  // g = g(ya, yb) (d components); when the pointers are given, also ∂g/∂ya and ∂g/∂yb (d×d).
  virtual void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g,
                        Eigen::MatrixXd* dg_dya, Eigen::MatrixXd* dg_dyb) = 0;

  // A second problem object with the same f and g and its own scratch space, so that
  // another thread can evaluate f at the same time; null (the default) when the problem
  // cannot be copied, and the solver then evaluates on one thread.
  virtual std::unique_ptr<BvpProblem> clone() const { return nullptr; }
};

}  // namespace payload::bvp
