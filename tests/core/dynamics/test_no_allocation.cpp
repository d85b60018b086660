// The hot path allocates nothing: after a first call has sized the outputs, forward
// dynamics, its derivatives and the costate terms run without one call to operator new.
// This executable interposes malloc/calloc/realloc (Eigen allocates through malloc, operator
// new ends there too) and counts the calls; glibc's __libc_* entry points do the work.
#include "core/dynamics/ForwardDynamics.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

using namespace payload;

namespace {
std::atomic<long> allocations{0};
}

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

namespace {

void expectNoAllocation(const RobotModel& model) {
  const int n = model.dof();
  DynamicsWorkspace ws(model);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.3), qd = Eigen::VectorXd::Constant(n, -0.2);
  Eigen::VectorXd U = Eigen::VectorXd::Constant(n, 1.0), lambda2 = Eigen::VectorXd::Constant(n, 0.5);
  Eigen::VectorXd qdd(n), N(n);
  Eigen::MatrixXd Z(n, n);
  ForwardDynamicsDerivatives fdd;
  fdd.resize(n);
  CostateTerms terms(n);
  const long before = allocations.load();
  for (int k = 0; k < 10; ++k) {
    q(0) += 0.01;
    forwardDynamics(ws, q, qd, U, 1.5, qdd);
    forwardDynamicsNZ(ws, q, qd, 1.5, N, Z);
    forwardDynamicsDerivatives(ws, q, qd, U, 1.5, fdd);
    costateTerms(ws, q, qd, U, lambda2, 1.5, terms, false);
    costateTerms(ws, q, qd, U, lambda2, 1.5, terms, true);
  }
  EXPECT_EQ(allocations.load() - before, 0) << model.name;
  // The counter works: a fresh vector allocates.
  const Eigen::VectorXd probe = Eigen::VectorXd::Zero(n);
  EXPECT_GT(allocations.load() - before, 0);
}

TEST(NoAllocation, TwoLink) { expectNoAllocation(testmodels::loadRepoModel("twolink")); }
TEST(NoAllocation, Puma560) { expectNoAllocation(testmodels::loadRepoModel("puma560")); }
TEST(NoAllocation, EightJointChain) { expectNoAllocation(testmodels::makeRandomSpatialModel(8, 4)); }

}  // namespace
