// Motor rotor inertia (armature, G²·Jm) adds diag(armature) to D(q) and armature·q̈ to τ;
// the exact derivatives still match central differences.
#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/model/UrdfLoader.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace payload;

namespace {

RobotModel puma(bool withRotors) {
  RobotModel model = loadUrdfFile(std::string(PAYLOAD_SOURCE_DIR) + "/models/puma560/puma560.urdf");
  const double rotor[6] = {0.784, 2.3248, 0.5769, 0.1908, 0.1707, 0.1941};
  if (withRotors) {
    for (int i = 0; i < 6; ++i) model.joints[static_cast<size_t>(i)].armature = rotor[i];
  }
  return model;
}

TEST(Armature, AddsToTheMassMatrixDiagonalAndTheTorque) {
  const RobotModel bare = puma(false), rotors = puma(true);
  DynamicsWorkspace wsBare(bare), wsRotors(rotors);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Eigen::VectorXd q(6), qd(6), qdd(6), tauBare(6), tauRotors(6), back(6);
  Eigen::MatrixXd Dbare(6, 6), Drotors(6, 6);
  for (int trial = 0; trial < 20; ++trial) {
    for (int i = 0; i < 6; ++i) {
      q(i) = u(rng);
      qd(i) = u(rng);
      qdd(i) = u(rng);
    }
    massMatrix(wsBare, q, 1.0, Dbare);
    massMatrix(wsRotors, q, 1.0, Drotors);
    Eigen::VectorXd armature(6);
    for (int i = 0; i < 6; ++i) armature(i) = rotors.joints[static_cast<size_t>(i)].armature;
    EXPECT_LT((Drotors - Dbare - Eigen::MatrixXd(armature.asDiagonal())).cwiseAbs().maxCoeff(), 1e-12);
    inverseDynamics(wsBare, q, qd, qdd, 1.0, tauBare);
    inverseDynamics(wsRotors, q, qd, qdd, 1.0, tauRotors);
    EXPECT_LT((tauRotors - tauBare - armature.cwiseProduct(qdd)).cwiseAbs().maxCoeff(), 1e-10);
    forwardDynamics(wsRotors, q, qd, tauRotors, 1.0, back);
    EXPECT_LT((back - qdd).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Armature, CostateDerivativesMatchDifferences) {
  const RobotModel model = puma(true);
  DynamicsWorkspace ws(model);
  Eigen::VectorXd q(6), qd(6), U(6), lambda2(6);
  q << 0.3, -0.4, 0.9, 0.2, -0.7, 0.5;
  qd << 0.5, -0.2, 0.3, 1.0, -0.8, 0.4;
  U << 20, -40, 10, 3, -2, 1;
  lambda2 << 0.3, -0.1, 0.2, 0.05, -0.02, 0.04;
  CostateTerms exact(6), plus(6), minus(6);
  costateTerms(ws, q, qd, U, lambda2, 2.0, exact, true);
  const double h = 1e-6;
  for (int k = 0; k < 12; ++k) {
    Eigen::VectorXd qp = q, qm = q, qdp = qd, qdm = qd;
    if (k < 6) {
      qp(k) += h;
      qm(k) -= h;
    } else {
      qdp(k - 6) += h;
      qdm(k - 6) -= h;
    }
    costateTerms(ws, qp, qdp, U, lambda2, 2.0, plus, false);
    costateTerms(ws, qm, qdm, U, lambda2, 2.0, minus, false);
    const Eigen::VectorXd dg = (plus.g - minus.g) / (2 * h);
    const double scale = 1.0 + exact.dg_dX.col(k).cwiseAbs().maxCoeff();
    EXPECT_LT((dg - exact.dg_dX.col(k)).cwiseAbs().maxCoeff(), 1e-5 * scale) << "column " << k;
    const Eigen::VectorXd dqdd = (plus.qdd - minus.qdd) / (2 * h);
    const Eigen::VectorXd column =
        k < 6 ? Eigen::VectorXd(exact.dqdd_dq.col(k)) : Eigen::VectorXd(exact.dqdd_dqd.col(k - 6));
    EXPECT_LT((dqdd - column).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + column.cwiseAbs().maxCoeff()))
        << "column " << k;
  }
}

TEST(Armature, NegativeArmatureIsRefused) {
  RobotModel model = puma(false);
  model.joints[2].armature = -1.0;
  EXPECT_THROW(DynamicsWorkspace{model}, ModelError);
}

}  // namespace
