// The workspace reuses D(q)'s factorisation and C + G when called again at the same model,
// q, q̇ and mp: every call must give the same numbers as a fresh workspace, whatever
// was evaluated in between (other states, payloads, gravity).

#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

using namespace payload;

namespace {

struct State {
  Eigen::VectorXd q, qd, U, lambda2;
  double mp;  // kg
};

CostateTerms freshTerms(const RobotModel& model, const State& s) {
  DynamicsWorkspace ws(model);
  CostateTerms out(model.dof());
  costateTerms(ws, s.q, s.qd, s.U, s.lambda2, s.mp, out, true);
  return out;
}

void expectSame(const CostateTerms& a, const CostateTerms& b) {
  EXPECT_EQ(a.qdd, b.qdd);
  EXPECT_EQ(a.Z, b.Z);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.dqdd_dq, b.dqdd_dq);
  EXPECT_EQ(a.dqdd_dqd, b.dqdd_dqd);
  EXPECT_EQ(a.dg_dX, b.dg_dX);
  EXPECT_EQ(a.dZlambda_dq, b.dZlambda_dq);
}

TEST(FactorisationReuse, InterleavedStatesMatchAFreshWorkspace) {
  RobotModel model = testmodels::makeTwoLinkModel();
  const int n = model.dof();
  const State a{Eigen::Vector2d(0.3, -1.1), Eigen::Vector2d(0.5, 0.2), Eigen::Vector2d(3.0, -1.0),
                Eigen::Vector2d(0.7, -0.4), 2.0};
  State b = a;
  b.q(1) += 1e-9;  // differs in one component only, by a hair
  State c = a;
  c.qd(0) = -0.5;  // same q (mass matrix reusable), other q̇ (bias not)
  State d = a;
  d.mp = 4.0;  // same state, other payload
  const State order[] = {a, b, a, c, a, d, a, a};
  DynamicsWorkspace ws(model);
  CostateTerms out(n);
  Eigen::VectorXd N, qdd;
  Eigen::MatrixXd Z;
  for (const State& s : order) {
    // The control law's call first, as HamiltonianSystem does, then the costate terms.
    forwardDynamicsNZ(ws, s.q, s.qd, s.mp, N, Z);
    costateTerms(ws, s.q, s.qd, s.U, s.lambda2, s.mp, out, true);
    expectSame(out, freshTerms(model, s));
    forwardDynamics(ws, s.q, s.qd, s.U, s.mp, qdd);
    EXPECT_EQ(qdd, out.qdd);
  }
}

// The joint transforms (sines and cosines of q) are shared by the algorithms called at one q
// (DynamicsData::transformsAt): each algorithm at a new q, in any order, must give what a
// fresh workspace gives, prismatic joints included (their transform moves the origin).
TEST(FactorisationReuse, JointTransformsFollowEveryNewQ) {
  // A spatial chain with prismatic joints, and the two-link arm (the planar kernel, whose
  // joint angles have a cache of their own).
  for (const RobotModel& model : {testmodels::makeRandomSpatialModel(5, 11, true), testmodels::makeTwoLinkModel()}) {
  SCOPED_TRACE(model.name);
  const int n = model.dof();
  const Eigen::VectorXd qa = Eigen::VectorXd::LinSpaced(n, -0.7, 0.9);
  Eigen::VectorXd qb = qa;
  qb(1) += 1e-9;  // a prismatic joint of the spatial chain (every third from the second), by a hair
  Eigen::VectorXd qc = qa;
  qc(n - 1) = 2.0;
  const Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(n, 0.4, -0.3);
  const Eigen::VectorXd qdd = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  DynamicsWorkspace ws(model);
  Eigen::MatrixXd D;
  Eigen::VectorXd tau;
  const Eigen::VectorXd* order[] = {&qa, &qb, &qa, &qc, &qc, &qa};
  for (const Eigen::VectorXd* q : order) {
    DynamicsWorkspace fresh(model);
    Eigen::MatrixXd Dfresh;
    Eigen::VectorXd tauFresh;
    massMatrix(fresh, *q, 1.5, Dfresh);
    inverseDynamics(fresh, *q, qd, qdd, 1.5, tauFresh);
    // Inverse dynamics first here, the mass matrix first there.
    inverseDynamics(ws, *q, qd, qdd, 1.5, tau);
    massMatrix(ws, *q, 1.5, D);
    EXPECT_EQ(D, Dfresh);
    EXPECT_EQ(tau, tauFresh);
  }
  }
}

// A workspace computes with the DynamicsModel it was built from: editing the RobotModel
// afterwards changes nothing there, and a workspace of the edited model sees the new gravity.
TEST(FactorisationReuse, AWorkspaceKeepsTheModelItWasBuiltFrom) {
  RobotModel model = testmodels::makeTwoLinkModel();
  const Eigen::VectorXd q = Eigen::Vector2d(0.3, -1.1), qd = Eigen::Vector2d(0.5, 0.2);
  const Eigen::VectorXd U = Eigen::Vector2d(3.0, -1.0);
  DynamicsWorkspace ws(model);
  Eigen::VectorXd before, after;
  forwardDynamics(ws, q, qd, U, 1.0, before);
  model.gravity *= 0.5;
  forwardDynamics(ws, q, qd, U, 1.0, after);
  EXPECT_EQ(after, before);
  DynamicsWorkspace edited(model);
  Eigen::VectorXd halfGravity;
  forwardDynamics(edited, q, qd, U, 1.0, halfGravity);
  EXPECT_GT((halfGravity - before).norm(), 1e-3);
  // Two workspaces sharing one DynamicsModel give the numbers of a workspace of its own.
  const auto shared = DynamicsModel::build(model);
  DynamicsWorkspace a(shared), b(shared);
  Eigen::VectorXd qddA, qddB;
  forwardDynamics(a, q, qd, U, 1.0, qddA);
  forwardDynamics(b, q, qd, U, 1.0, qddB);
  EXPECT_EQ(qddA, halfGravity);
  EXPECT_EQ(qddB, halfGravity);
  EXPECT_EQ(&a.model(), &b.model());
  EXPECT_THROW(DynamicsWorkspace{std::shared_ptr<const DynamicsModel>()}, std::invalid_argument);
}

}  // namespace
