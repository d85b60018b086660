#include "core/bvp/PointPool.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace payload::bvp {

// A run's range is cut into pieces that the threads claim one at a time, so a thread the
// scheduler holds back (a busy machine) leaves its share to the others instead of making
// the caller wait for it; the caller waits only for pieces already being evaluated.
// `claim` holds the run's number in its high 32 bits and the next piece in its low ones,
// so a thread that wakes late cannot take a piece of a later run.
struct PointPool::Shared {
  std::mutex mutex;
  std::condition_variable start, done;
  const std::function<void(int, int, int)>* job = nullptr;
  int count = 0;
  int pieces = 0;
  std::uint32_t run = 0;
  std::atomic<std::uint64_t> claim{0};
  int finished = 0;  // pieces of the current run that have ended
  bool stop = false;
  std::vector<std::exception_ptr> errors;  // per worker
  std::vector<std::thread> helpers;
};

namespace {

// Piece k of [0, count) cut into `pieces`.
void bounds(int k, int pieces, int count, int& begin, int& end) {
  const int size = count / pieces, extra = count % pieces;
  begin = k * size + std::min(k, extra);
  end = begin + size + (k < extra ? 1 : 0);
}

// Claims and evaluates pieces of run `run` until none is left; returns how many it ended.
int work(PointPool::Shared& s, int worker, std::uint32_t run, const std::function<void(int, int, int)>& job,
         int count, int pieces) {
  int ended = 0;
  for (;;) {
    std::uint64_t expected = s.claim.load();
    int piece = 0;
    for (;;) {
      if (static_cast<std::uint32_t>(expected >> 32) != run) return ended;
      piece = static_cast<int>(expected & 0xffffffffu);
      if (piece >= pieces) return ended;
      if (s.claim.compare_exchange_weak(expected, expected + 1)) break;
    }
    int begin = 0, end = 0;
    bounds(piece, pieces, count, begin, end);
    try {
      if (begin < end) job(worker, begin, end);
    } catch (...) {
      if (!s.errors[static_cast<size_t>(worker)]) s.errors[static_cast<size_t>(worker)] = std::current_exception();
    }
    ++ended;
  }
}

}  // namespace

PointPool::PointPool(int threads) : threads_(std::max(1, threads)), shared_(std::make_unique<Shared>()) {
  Shared& s = *shared_;
  s.errors.resize(static_cast<size_t>(threads_));
  for (int w = 1; w < threads_; ++w) {
    s.helpers.emplace_back([&s, w] {
      std::uint32_t seen = 0;
      for (;;) {
        std::unique_lock<std::mutex> lock(s.mutex);
        s.start.wait(lock, [&] { return s.stop || s.run != seen; });
        if (s.stop) return;
        seen = s.run;
        const auto* job = s.job;
        const int count = s.count, pieces = s.pieces;
        lock.unlock();
        const int ended = work(s, w, seen, *job, count, pieces);
        lock.lock();
        s.finished += ended;
        if (s.finished == s.pieces && s.run == seen) s.done.notify_one();
      }
    });
  }
}

PointPool::~PointPool() {
  Shared& s = *shared_;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.stop = true;
  }
  s.start.notify_all();
  for (std::thread& t : s.helpers) t.join();
}

void PointPool::run(int count, const std::function<void(int, int, int)>& job) {
  if (threads_ == 1 || count < 2) {
    if (count > 0) job(0, 0, count);
    return;
  }
  Shared& s = *shared_;
  std::uint32_t run = 0;
  int pieces = 0;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.job = &job;
    s.count = count;
    s.pieces = pieces = std::min(count, 2 * threads_);  // two per thread: some slack for a late one
    s.finished = 0;
    run = ++s.run;
    s.claim.store(static_cast<std::uint64_t>(run) << 32);
    std::fill(s.errors.begin(), s.errors.end(), nullptr);
  }
  s.start.notify_all();
  const int ended = work(s, 0, run, job, count, pieces);
  {
    std::unique_lock<std::mutex> lock(s.mutex);
    s.finished += ended;
    s.done.wait(lock, [&] { return s.finished == s.pieces; });
  }
  for (const std::exception_ptr& e : s.errors) {
    if (e) std::rethrow_exception(e);
  }
}

void Evaluators::run(int count, const std::function<void(BvpProblem&, int, int)>& job) const {
  if (!pool || pool->threads() == 1 || problems.size() < static_cast<size_t>(pool->threads())) {
    if (count > 0) job(*problems.at(0), 0, count);
    return;
  }
  pool->run(count, [&](int worker, int begin, int end) { job(*problems[static_cast<size_t>(worker)], begin, end); });
}

}  // namespace payload::bvp
