// Physics check of the forward dynamics: with zero torque the arm is a conservative system,
// so CVODE integrating q̈ = N(q, q̇) (Eq. 5–6 with U = 0) at tight tolerances must keep the
// kinetic energy (gravity off) or the kinetic plus potential energy (gravity on) constant.
#include "core/dynamics/Energy.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

using namespace payload;

namespace {

struct Arm {
  const RobotModel* model;
  DynamicsWorkspace* ws;
  double mp;  // kg
  Eigen::VectorXd q, qd, zero, qdd;
};

// y = [q; q̇], ẏ = [q̇; q̈(q, q̇, U = 0)].
int rhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user) {
  auto* arm = static_cast<Arm*>(user);
  const int n = arm->model->dof();
  const sunrealtype* yv = N_VGetArrayPointer(y);
  sunrealtype* dv = N_VGetArrayPointer(ydot);
  for (int i = 0; i < n; ++i) {
    arm->q(i) = yv[i];
    arm->qd(i) = yv[n + i];
  }
  try {
    forwardDynamics(*arm->ws, arm->q, arm->qd, arm->zero, arm->mp, arm->qdd);
  } catch (const std::exception&) {
    return -1;
  }
  for (int i = 0; i < n; ++i) {
    dv[i] = arm->qd(i);
    dv[n + i] = arm->qdd(i);
  }
  return 0;
}

// Largest |E(t) − E(0)| / scale over 2 s, sampled every 0.05 s; scale = the largest kinetic
// energy met (the energy that changes form along the motion).
double energyDrift(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                   double mp) {
  const int n = model.dof();
  DynamicsWorkspace ws(model);
  DynamicsWorkspace wsEnergy(model);
  Arm arm{&model, &ws, mp, q0, qd0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  const auto energy = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double& kinetic) {
    kinetic = kineticEnergy(wsEnergy, q, qd, mp);
    return kinetic + potentialEnergy(wsEnergy, q, mp);
  };

  SUNContext ctx = nullptr;
  EXPECT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  N_Vector y = N_VNew_Serial(2 * n, ctx);
  EXPECT_NE(y, nullptr);
  for (int i = 0; i < n; ++i) {
    NV_Ith_S(y, i) = q0(i);
    NV_Ith_S(y, n + i) = qd0(i);
  }
  void* mem = CVodeCreate(CV_ADAMS, ctx);
  EXPECT_NE(mem, nullptr);
  EXPECT_EQ(CVodeInit(mem, rhs, 0.0, y), CV_SUCCESS);
  EXPECT_EQ(CVodeSStolerances(mem, 1e-12, 1e-12), CV_SUCCESS);
  EXPECT_EQ(CVodeSetUserData(mem, &arm), CV_SUCCESS);
  EXPECT_EQ(CVodeSetMaxNumSteps(mem, 1000000), CV_SUCCESS);
  SUNMatrix A = SUNDenseMatrix(2 * n, 2 * n, ctx);
  SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
  EXPECT_NE(A, nullptr);
  EXPECT_NE(LS, nullptr);
  EXPECT_EQ(CVodeSetLinearSolver(mem, LS, A), CVLS_SUCCESS);

  double K0 = 0.0;
  const double E0 = energy(q0, qd0, K0);
  double scale = K0, maxDrift = 0.0;
  Eigen::VectorXd q(n), qd(n);
  for (int k = 1; k <= 40; ++k) {
    sunrealtype t = 0.0;
    const int flag = CVode(mem, 0.05 * k, y, &t, CV_NORMAL);
    EXPECT_GE(flag, 0) << "CVode failed at step " << k;
    if (flag < 0) break;
    for (int i = 0; i < n; ++i) {
      q(i) = NV_Ith_S(y, i);
      qd(i) = NV_Ith_S(y, n + i);
    }
    double K = 0.0;
    const double E = energy(q, qd, K);
    scale = std::max(scale, K);
    maxDrift = std::max(maxDrift, std::abs(E - E0));
  }
  long steps = 0;
  EXPECT_EQ(CVodeGetNumSteps(mem, &steps), CV_SUCCESS);
  EXPECT_GT(steps, 100);  // the motion really was integrated
  EXPECT_GT((q - q0).norm(), 0.1);
  CVodeFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(A);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return maxDrift / scale;
}

void expectConservative(RobotModel model, double mp, unsigned seed) {
  const int n = model.dof();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q0(n), qd0(n);
  for (int i = 0; i < n; ++i) {
    q0(i) = 1.5 * u(rng);
    qd0(i) = u(rng);
  }
  const double withGravity = energyDrift(model, q0, qd0, mp);
  EXPECT_LT(withGravity, 1e-8) << model.name << " with gravity";
  model.gravity.setZero();
  const double withoutGravity = energyDrift(model, q0, qd0, mp);
  EXPECT_LT(withoutGravity, 1e-8) << model.name << " without gravity";
  std::ostringstream record;
  record << std::scientific << std::setprecision(2) << withGravity << " (gravity), " << withoutGravity
         << " (no gravity)";
  ::testing::Test::RecordProperty("relative_energy_drift", record.str());
}

TEST(EnergyConservation, TwoLinkUnderCvode) {
  expectConservative(testmodels::loadRepoModel("twolink"), 3.0, 1);
}

TEST(EnergyConservation, Puma560UnderCvode) {
  expectConservative(testmodels::loadRepoModel("puma560"), 1.0, 2);
}

TEST(EnergyConservation, SpatialChainWithPrismaticJointsUnderCvode) {
  expectConservative(testmodels::makeRandomSpatialModel(4, 8, true), 0.5, 3);
}

// The energy functions themselves: potential energy changes by m g Δh when the two-link arm
// is raised, and kinetic energy is ½ q̇ᵀ D q̇ with the closed-form D.
TEST(Energy, TwoLinkMatchesClosedForm) {
  const PlanarTwoLinkParameters p;
  const RobotModel model = testmodels::makeTwoLinkModel(p);
  DynamicsWorkspace ws(model);
  const Eigen::Vector2d q(0.3, -0.7), qd(1.1, -0.4);
  const double mp = 2.5;
  const double K = kineticEnergy(ws, q, qd, mp);
  EXPECT_NEAR(K, 0.5 * qd.dot(planarTwoLinkMassMatrix(p, q, mp) * qd), 1e-12);
  const double z1 = p.lc1 * std::sin(q(0));
  const double z2 = p.L1 * std::sin(q(0)) + p.lc2 * std::sin(q(0) + q(1));
  const double zt = p.L1 * std::sin(q(0)) + p.L2 * std::sin(q(0) + q(1));
  EXPECT_NEAR(potentialEnergy(ws, q, mp), p.g * (p.m1 * z1 + p.m2 * z2 + mp * zt), 1e-12);
}

}  // namespace
