#pragma once

// A serial chain whose joints are all revolute about parallel axes moves in a plane: every
// body turns about one normal direction n, so the joint torques need only in-plane vectors
// (2-D), the angular quantities' n-components (scalars), and of each body only m, the
// in-plane first moment and the moment of inertia about n. The same habit as Pinocchio's
// axis-aligned joint models: the algorithm is unchanged, its primitives shrink.
//
// Bases: the root's plane basis E_root = [e1 e2] (e1 × e2 = N, the common normal in the
// root frame) and for body i E_i = P_iᵀ E_{i−1} with P_i = placement rotation (parent ←
// body at q = 0). Then the in-plane rotation parent ← body i is Rot(σ_i q_i) exactly,
// σ_i = ±1 the sign of joint i's axis along n_i = P_iᵀ n_{i−1}, and no constant angle.
// In exact arithmetic the planar algorithms give the spatial ones' torques, mass matrix
// and derivatives (tests/core/dynamics/test_planar_kernel.cpp checks both on random chains).
// Internal to core/dynamics.

#include "core/dynamics/ChainConstants.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace payload {

struct PlanarJoint {
  double sigma = 1.0;                             // ±1: joint axis = σ n
  Eigen::Vector2d p = Eigen::Vector2d::Zero();    // m, body origin in the parent's plane basis
  double armature = 0.0;                          // kg·m², τ_i += armature·q̈_i
};

struct PlanarBody {
  double m = 0.0;                                 // kg
  Eigen::Vector2d h = Eigen::Vector2d::Zero();    // kg·m, in-plane first moment m·com
  double Izz = 0.0;                               // kg·m², about the body origin, about n
};

struct PlanarChain {
  std::vector<PlanarJoint> joints;
  std::vector<PlanarBody> bodies;
  Eigen::Matrix<double, 3, 2> rootBasis;          // E_root: root-frame vectors → plane, by Eᵀ
  Eigen::Vector2d payloadOffset = Eigen::Vector2d::Zero();  // m, tip plane basis

  int dof() const { return static_cast<int>(joints.size()); }

  // The planar form of `chain` when every joint of `model` is revolute, its placement a
  // rotation (det > 0) and its axis parallel to the first one's (both after the
  // placements, to 1e-12), else nothing.
  static std::optional<PlanarChain> detect(const RobotModel& model, const ChainConstants& chain);
  // What the dynamics of `model` run on: detect() unless model.dynamicsKernel is Spatial.
  static std::optional<PlanarChain> forModel(const RobotModel& model, const ChainConstants& chain);

  // Body i with the payload point mass mp (kg) added to the tip: m + mp, h + mp r, Izz + mp|r|²,
  // r the payload's in-plane offset (its component along n adds nothing about n).
  PlanarBody body(int i, double mp) const {
    PlanarBody b = bodies[static_cast<std::size_t>(i)];
    if (i == dof() - 1 && mp != 0.0) {
      b.m += mp;
      b.h += mp * payloadOffset;
      b.Izz += mp * payloadOffset.squaredNorm();
    }
    return b;
  }

  // The root-frame vector v (gravity, m/s²) in the root's plane basis.
  Eigen::Vector2d toPlane(const Eigen::Vector3d& v) const { return rootBasis.transpose() * v; }
};

}  // namespace payload
