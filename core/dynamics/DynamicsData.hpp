#pragma once

// Scratch space for one evaluation of the rigid-body algorithms on scalar type Scalar
// (double, or an AD scalar from core/dynamics/Dual.hpp), Pinocchio's Data: sized once from a
// DynamicsModel, reused for every call, so the algorithms never allocate. It holds nothing of
// the arm but scratch and the caches keyed on the last call's arguments, so one DynamicsData
// serves the one DynamicsModel it was built for, on one thread at a time.

#include "core/dynamics/DynamicsModel.hpp"

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

namespace payload {

// An in-plane vector of the planar kernel (Planar.hxx): a plain pair, not an Eigen vector,
// whose packet stores may alias any memory and make the compiler reload every pointer of the
// recursion after each store (about a third more instructions in planar RNEA).
template <class Scalar>
struct Vector2 {
  Vector2() = default;
  Vector2(const Scalar& x, const Scalar& y) : x_(x), y_(y) {}
  Scalar& x() { return x_; }
  Scalar& y() { return y_; }
  const Scalar& x() const { return x_; }
  const Scalar& y() const { return y_; }

 private:
  Scalar x_{}, y_{};
};
template <class Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <class Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <class Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

// The planar kernel's quantities (Planar.hxx), body i's plane basis; scalars are components
// along the common normal.
template <class Scalar>
struct PlanarState {
  explicit PlanarState(std::size_t n)
      : c(n), s(n), omega(n), moment(n), compositeMass(n), compositeJ(n), accel(n), force(n),
        forceInParent(n), compositeH(n) {
    if constexpr (std::is_same_v<Scalar, double>)
      at.setConstant(static_cast<Eigen::Index>(n), std::numeric_limits<double>::quiet_NaN());
  }
  std::vector<Scalar> c, s;         // cos and sin of σ_i q_i
  std::vector<Scalar> omega;        // rad/s (α is not kept: the sweep does not need it, Planar.hxx)
  std::vector<Scalar> moment;       // N·m, transmitted to body i, about its origin
  std::vector<Scalar> compositeMass;  // kg
  std::vector<Scalar> compositeJ;     // kg·m², about origin i
  std::vector<Vector2<Scalar>> accel;          // m/s², origin, gravity folded in
  std::vector<Vector2<Scalar>> force;          // N, transmitted to body i
  std::vector<Vector2<Scalar>> forceInParent;  // N, force[i] in the parent's basis (i > 0)
  std::vector<Vector2<Scalar>> compositeH;     // kg·m
  VectorX<Scalar> at;  // rad, the q of c and s (double only, as DynamicsData::transformsAt)
};

template <class Scalar>
struct DynamicsData {
  explicit DynamicsData(const DynamicsModel& model) : plane(static_cast<std::size_t>(model.dof())), n_(model.dof()) {
    const auto n = static_cast<std::size_t>(n_);
    Rrel.resize(n);
    prel.resize(n);
    sinq.resize(n);
    cosq.resize(n);
    Rworld.resize(n);
    pworld.resize(n);
    omega.resize(n);
    alpha.resize(n);
    accel.resize(n);
    force.resize(n);
    moment.resize(n);
    compositeMass.resize(n);
    compositeH.resize(n);
    compositeJ.resize(n);
    tau.resize(n_);
    D.resize(n_, n_);
    // Sized once (the algorithms never allocate); NaN matches no q.
    if constexpr (std::is_same_v<Scalar, double>)
      transformsAt.setConstant(n_, std::numeric_limits<double>::quiet_NaN());
  }

  int dof() const { return n_; }

  // Body i's inertia, with the payload point mass mp (kg) added when i is the tip body. Every
  // RNEA and CRBA pass asks for each body, so the tip's sum is kept for the last mp.
  BodyConstants body(const ChainConstants& chain, int i, double mp) const {
    if (i != n_ - 1 || mp == 0.0) return chain.bodies[static_cast<std::size_t>(i)];
    if (!(mp == tipMp_)) {
      tip_ = chain.tipWithPayload(mp);
      tipMp_ = mp;
    }
    return tip_;
  }

  // The planar kernel's quantities, when DynamicsModel::planar is set: rnea, crba and the
  // adjoint sweeps then fill `plane` and tau / D, not the spatial quantities below.
  PlanarState<Scalar> plane;

  // Kinematics. Body i's frame in its parent's (body i−1, or the root link for i = 0).
  std::vector<Matrix3<Scalar>> Rrel;  // rotation parent ← body
  std::vector<Vector3<Scalar>> prel;  // m, body origin in the parent frame
  std::vector<Scalar> sinq, cosq;     // sin q_i, cos q_i (revolute; 0 and 1 for prismatic)
  // Body i's frame in the world (= root link) frame.
  std::vector<Matrix3<Scalar>> Rworld;
  std::vector<Vector3<Scalar>> pworld;  // m
  Vector3<Scalar> payloadPosition;      // m, world frame
  // The joint positions Rrel and prel were last computed at (rad or m; double data only, see
  // spatial::jointTransforms): the algorithms called one after another at one state (CRBA,
  // RNEA, the adjoint sweeps) share one evaluation of the sines and cosines. (The planar
  // kernel keeps its own: plane.c, plane.s at plane.at.)
  VectorX<Scalar> transformsAt;

  // RNEA, body frame i, about the body origin.
  std::vector<Vector3<Scalar>> omega;   // rad/s
  std::vector<Vector3<Scalar>> alpha;   // rad/s²
  std::vector<Vector3<Scalar>> accel;   // m/s², origin, gravity folded in (base accelerates by −g)
  std::vector<Vector3<Scalar>> force;   // N, exerted on body i by body i−1
  std::vector<Vector3<Scalar>> moment;  // N·m, about the origin of body i
  VectorX<Scalar> tau;                  // N·m or N, joint torques/forces

  // CRBA: composite body i..n−1 in frame i.
  std::vector<Scalar> compositeMass;        // kg
  std::vector<Vector3<Scalar>> compositeH;  // kg·m
  std::vector<Matrix3<Scalar>> compositeJ;  // kg·m², about origin i
  MatrixX<Scalar> D;                        // joint-space mass matrix D(q)

 private:
  int n_;
  mutable double tipMp_ = 0.0;  // kg, the payload tip_ holds (0: none yet)
  mutable BodyConstants tip_;
};

}  // namespace payload
