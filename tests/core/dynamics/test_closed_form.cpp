// The general dynamics against independent expectations: the closed-form two-link model of
// core/model/PlanarTwoLink (built in code and loaded from models/twolink), finite
// differences of the forward kinematics for the payload Jacobian, and algebraic identities
// between RNEA, CRBA and the N/Z form.
#include "core/dynamics/Crba.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/dynamics/Kinematics.hpp"
#include "core/dynamics/Rnea.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace payload;

namespace {

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

void expectTwoLinkClosedForm(const RobotModel& model) {
  const PlanarTwoLinkParameters p;
  DynamicsWorkspace ws(model);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.2, 3.2), rate(-4.0, 4.0), mass(0.0, 8.0);
  Eigen::MatrixXd D;
  Eigen::VectorXd G, CG, tau;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d q(angle(rng), angle(rng)), qd(rate(rng), rate(rng)), qdd(rate(rng), rate(rng));
    const double mp = mass(rng);
    const Eigen::Matrix2d Dref = planarTwoLinkMassMatrix(p, q, mp);
    const Eigen::Vector2d Cref = planarTwoLinkCoriolis(p, q, qd, mp);
    const Eigen::Vector2d Gref = planarTwoLinkGravity(p, q, mp);
    massMatrix(ws, q, mp, D);
    biasForces(ws, q, zero, mp, G);
    biasForces(ws, q, qd, mp, CG);
    inverseDynamics(ws, q, qd, qdd, mp, tau);
    const double tol = 1e-12 * (1.0 + maxAbs(Dref));
    EXPECT_LE(maxAbs(D - Dref), tol) << "q = " << q.transpose() << ", mp = " << mp;
    EXPECT_LE(maxAbs(G - Gref), 1e-12 * (1.0 + maxAbs(Gref)));
    EXPECT_LE(maxAbs(CG - G - Cref), 1e-12 * (1.0 + maxAbs(Cref) + maxAbs(Gref)));
    const Eigen::Vector2d tauRef = Dref * qdd + Cref + Gref;
    EXPECT_LE(maxAbs(tau - tauRef), 1e-12 * (1.0 + maxAbs(tauRef)));
    // Forward kinematics of the payload point, in the X–Z plane.
    forwardKinematics(ws.model(), ws.data(), Eigen::VectorXd(q));
    const Eigen::Vector2d tip = planarTwoLinkTip(p, q);
    EXPECT_NEAR(ws.data().payloadPosition.x(), tip.x(), 1e-12);
    EXPECT_NEAR(ws.data().payloadPosition.y(), 0.0, 1e-12);
    EXPECT_NEAR(ws.data().payloadPosition.z(), tip.y(), 1e-12);
  }
}

TEST(TwoLinkClosedForm, ModelBuiltInCode) { expectTwoLinkClosedForm(testmodels::makeTwoLinkModel()); }

TEST(TwoLinkClosedForm, ModelLoadedFromUrdf) {
  expectTwoLinkClosedForm(testmodels::loadRepoModel("twolink"));
}

std::vector<RobotModel> spatialModels() {
  return {testmodels::makeTwoLinkModel(), testmodels::loadRepoModel("threelink"),
          testmodels::loadRepoModel("puma560"), testmodels::makeRandomSpatialModel(6, 3, true),
          testmodels::makeRandomSpatialModel(8, 5, true)};
}

TEST(Kinematics, PayloadJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const RobotModel& model : spatialModels()) {
    const DynamicsModel dynamics(model);
    DynamicsData<double> data(dynamics);
    const int n = model.dof();
    Eigen::Matrix3Xd J(3, n);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd q(n);
      for (int i = 0; i < n; ++i) q(i) = u(rng);
      payloadJacobian(dynamics, data, q, J);
      const double h = 1e-6;
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp(j) += h;
        qm(j) -= h;
        forwardKinematics(dynamics, data, qp);
        const Eigen::Vector3d pp = data.payloadPosition;
        forwardKinematics(dynamics, data, qm);
        const Eigen::Vector3d fd = (pp - data.payloadPosition) / (2 * h);
        EXPECT_LE((J.col(j) - fd).norm(), 1e-8) << model.name << " column " << j;
      }
    }
  }
}

// D from CRBA equals the columns of RNEA(q, 0, e_j) without gravity; N + Z U = q̈ and D Z = I.
TEST(Dynamics, CrbaRneaAndNZFormAgree) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2.0, 2.0), mass(0.0, 5.0);
  for (RobotModel model : spatialModels()) {
    const int n = model.dof();
    DynamicsWorkspace ws(model);
    Eigen::VectorXd q(n), qd(n), U(n), qdd, N, tau;
    Eigen::MatrixXd D, Z;
    for (int trial = 0; trial < 10; ++trial) {
      for (int i = 0; i < n; ++i) {
        q(i) = u(rng);
        qd(i) = u(rng);
        U(i) = 5.0 * u(rng);
      }
      const double mp = mass(rng);
      massMatrix(ws, q, mp, D);
      EXPECT_LE(maxAbs(D - D.transpose()), 1e-14 * maxAbs(D));
      RobotModel noGravity = model;
      noGravity.gravity.setZero();
      const DynamicsModel dynamics(noGravity);
      DynamicsData<double> data(dynamics);
      for (int j = 0; j < n; ++j) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j);
        rnea(dynamics, data, q, Eigen::VectorXd::Zero(n).eval(), e, mp);
        EXPECT_LE((data.tau - D.col(j)).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + maxAbs(D))) << model.name;
      }
      forwardDynamics(ws, q, qd, U, mp, qdd);
      forwardDynamicsNZ(ws, q, qd, mp, N, Z);
      const Eigen::VectorXd viaNZ = N + Z * U;
      EXPECT_LE((viaNZ - qdd).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + qdd.cwiseAbs().maxCoeff())) << model.name;
      EXPECT_LE(maxAbs(D * Z - Eigen::MatrixXd::Identity(n, n)), 1e-9) << model.name;
      inverseDynamics(ws, q, qd, qdd, mp, tau);
      EXPECT_LE((tau - U).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + U.cwiseAbs().maxCoeff())) << model.name;
    }
  }
}

TEST(Dynamics, RejectsBadInput) {
  const RobotModel model = testmodels::makeTwoLinkModel();
  DynamicsWorkspace ws(model);
  Eigen::VectorXd qdd;
  EXPECT_THROW(forwardDynamics(ws, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2),
                               Eigen::VectorXd::Zero(2), 0.0, qdd),
               std::invalid_argument);
  RobotModel empty;
  EXPECT_THROW(DynamicsWorkspace{empty}, ModelError);
  RobotModel zeroAxis = model;
  zeroAxis.joints[1].axis.setZero();
  EXPECT_THROW(DynamicsWorkspace{zeroAxis}, ModelError);
  EXPECT_THROW(DynamicsWorkspace{testmodels::makeRandomSpatialModel(13, 1)}, ModelError);
  // A massless arm has a singular mass matrix: a clear error, not NaNs.
  RobotModel massless = model;
  for (BodyInertia& b : massless.bodies) b = BodyInertia{};
  DynamicsWorkspace wsMassless(massless);
  EXPECT_THROW(forwardDynamics(wsMassless, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2),
                               Eigen::VectorXd::Zero(2), 0.0, qdd),
               ModelError);
}

}  // namespace
