#pragma once

// Threads for the collocation solver's point evaluations: f (and its Jacobian) at every
// node, midpoint and residual-check point are independent of each other, and on a small
// arm they are four fifths of a solve. PointPool runs one job over a range of indices cut
// into contiguous pieces (two per thread), which the calling thread and the helpers
// (started once per solve) claim one at a time: a helper the scheduler holds back leaves
// its share to the others. An exception thrown in any piece (a stop request, a model
// error) is rethrown in the caller once every claimed piece has ended.
//
// With one thread there are no helpers and run() simply calls the job: the serial solver.

#include <functional>
#include <memory>
#include <vector>

namespace payload::bvp {

class BvpProblem;

class PointPool {
 public:
  explicit PointPool(int threads);
  ~PointPool();
  PointPool(const PointPool&) = delete;
  PointPool& operator=(const PointPool&) = delete;

  int threads() const { return threads_; }
  // job(worker, begin, end) on contiguous pieces covering [0, count) once, on threads
  // 0 … threads − 1 (0 is the caller); a worker may get several pieces, never two at once.
  // Returns when all have ended.
  void run(int count, const std::function<void(int worker, int begin, int end)>& job);

  struct Shared;  // internal

 private:
  int threads_;
  std::unique_ptr<Shared> shared_;
};

// What a collocation solve evaluates f on: one problem object per pool worker (problems[0]
// is the caller's, the others its clones) and the pool. No pool: serial, on problems[0].
struct Evaluators {
  PointPool* pool = nullptr;
  std::vector<BvpProblem*> problems;
  // job(problem, begin, end) over [0, count), in parallel when there is a pool.
  void run(int count, const std::function<void(BvpProblem& problem, int begin, int end)>& job) const;
};

}  // namespace payload::bvp
