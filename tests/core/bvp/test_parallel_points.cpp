// Point evaluations on several threads (CollocationOptions::threads, PointPool): the same
// solution bit for bit as on one thread, errors from a helper thread reach the caller, and
// a problem that cannot be cloned is solved on one thread.
#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/CollocationSolver.hpp"
#include "core/bvp/PointPool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace payload::bvp;

namespace {

// ε y'' = 1 − y' − 2y², y(0) = 0, y(1) = 0.5: a nonlinear boundary layer that needs mesh
// refinement and several Newton steps (y1 = y, y2 = y'). `throwAfter` makes the clone (not
// the original) throw after that many evaluations.
class NonlinearLayer : public BvpProblem {
 public:
  explicit NonlinearLayer(double epsilon, bool cloneable = true, int throwAfter = -1)
      : epsilon_(epsilon), cloneable_(cloneable), throwAfter_(throwAfter) {}
  int dimension() const override { return 2; }
  void evaluate(double, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    if (throwAfter_ >= 0) {
      // The original waits at its first call, so that the helper thread claims pieces.
      if (!isClone_ && calls_++ == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (isClone_ && calls_++ >= throwAfter_) throw std::runtime_error("clone failed");
    }
    f.resize(2);
    f << y(1), (1.0 - y(1) - 2.0 * y(0) * y(0)) / epsilon_;
    if (J) *J << 0, 1, -4.0 * y(0) / epsilon_, -1.0 / epsilon_;
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    g.resize(2);
    g << ya(0), yb(0) - 0.5;
    if (A) *A << 1, 0, 0, 0;
    if (B) *B << 0, 0, 1, 0;
  }
  std::unique_ptr<BvpProblem> clone() const override {
    if (!cloneable_) return nullptr;
    auto c = std::make_unique<NonlinearLayer>(epsilon_, cloneable_, throwAfter_);
    c->isClone_ = true;
    return c;
  }

 private:
  double epsilon_;
  bool cloneable_;
  int throwAfter_;
  bool isClone_ = false;
  int calls_ = 0;
};

BvpSolution solveWith(NonlinearLayer& problem, int threads) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(2, t.size());
  y.row(0) = 0.5 * t.transpose();
  CollocationOptions options;
  options.threads = threads;
  return solveCollocation(problem, t, y, options);
}

TEST(ParallelPoints, SameSolutionBitForBitOnTwoAndThreeThreads) {
  NonlinearLayer serialProblem(0.02);
  const BvpSolution serial = solveWith(serialProblem, 1);
  ASSERT_TRUE(serial.converged()) << serial.message;
  ASSERT_GT(serial.stats.meshRefinements, 0);  // the case exercises the mesh check too
  ASSERT_GT(serial.stats.newtonIterations, 2);
  for (int threads : {2, 3}) {
    NonlinearLayer problem(0.02);
    const BvpSolution parallel = solveWith(problem, threads);
    ASSERT_TRUE(parallel.converged()) << parallel.message;
    ASSERT_EQ(parallel.t.size(), serial.t.size()) << threads << " threads";
    EXPECT_EQ((parallel.t - serial.t).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((parallel.y - serial.y).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((parallel.yp - serial.yp).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(parallel.stats.newtonIterations, serial.stats.newtonIterations);
    EXPECT_EQ(parallel.stats.jacobianEvaluations, serial.stats.jacobianEvaluations);
  }
}

TEST(ParallelPoints, AProblemThatCannotBeClonedIsSolvedOnOneThread) {
  NonlinearLayer reference(0.02);
  NonlinearLayer notCloneable(0.02, false);
  const BvpSolution serial = solveWith(reference, 1);
  const BvpSolution asked = solveWith(notCloneable, 2);
  ASSERT_TRUE(asked.converged()) << asked.message;
  EXPECT_EQ((asked.y - serial.y).cwiseAbs().maxCoeff(), 0.0);
}

TEST(ParallelPoints, AnErrorOnAHelperThreadReachesTheCaller) {
  NonlinearLayer failing(0.02, true, 5);
  EXPECT_THROW(solveWith(failing, 2), std::runtime_error);
}

TEST(PointPool, EveryIndexOnceAndErrorsRethrown) {
  for (int threads : {1, 2, 3}) {
    PointPool pool(threads);
    for (int count : {0, 1, 2, 7, 100}) {
      for (int repeat = 0; repeat < 50; ++repeat) {
        std::vector<std::atomic<int>> visits(static_cast<size_t>(count));
        std::vector<std::atomic<int>> busy(static_cast<size_t>(threads));
        pool.run(count, [&](int worker, int begin, int end) {
          ASSERT_LT(begin, end);
          ASSERT_GE(worker, 0);
          ASSERT_LT(worker, threads);
          EXPECT_EQ(busy[static_cast<size_t>(worker)]++, 0);  // one piece at a time per worker
          for (int i = begin; i < end; ++i) ++visits[static_cast<size_t>(i)];
          --busy[static_cast<size_t>(worker)];
        });
        for (const auto& v : visits) EXPECT_EQ(v.load(), 1);
      }
    }
    if (threads > 1) {
      EXPECT_THROW(pool.run(10,
                            [&](int, int begin, int) {
                              if (begin > 0) throw std::logic_error("piece failed");
                            }),
                   std::logic_error);
      // The pool still works after an error.
      std::atomic<int> sum{0};
      pool.run(10, [&](int, int begin, int end) { sum += end - begin; });
      EXPECT_EQ(sum.load(), 10);
    }
  }
}

// A helper thread held back (here: its first piece sleeps) does not hold up the others:
// the caller takes the remaining pieces, and waits only for the piece in progress.
TEST(PointPool, AHeldBackThreadLeavesItsShareToTheOthers) {
  PointPool pool(2);
  std::atomic<int> byHelper{0}, byCaller{0};
  std::atomic<bool> slept{false};
  pool.run(100, [&](int worker, int begin, int end) {
    if (worker == 1 && !slept.exchange(true)) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    (worker == 0 ? byCaller : byHelper) += end - begin;
  });
  EXPECT_EQ(byCaller + byHelper, 100);
  if (slept) {
    EXPECT_GE(byCaller.load(), 50);  // the caller did at least the pieces the helper could not
  }
}

}  // namespace
