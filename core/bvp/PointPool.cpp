#include "core/bvp/PointPool.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace payload::bvp {

struct PointPool::Shared {
  std::mutex mutex;
  std::condition_variable start, done;
  const std::function<void(int, int, int)>* job = nullptr;
  int count = 0;
  unsigned generation = 0;  // one per run()
  int running = 0;          // helpers still in the current run
  bool stop = false;
  std::vector<std::exception_ptr> errors;  // per worker
  std::vector<std::thread> helpers;
};

namespace {

// Worker w's piece of [0, count) among `threads`.
void piece(int w, int threads, int count, int& begin, int& end) {
  const int size = count / threads, extra = count % threads;
  begin = w * size + std::min(w, extra);
  end = begin + size + (w < extra ? 1 : 0);
}

}  // namespace

PointPool::PointPool(int threads) : threads_(std::max(1, threads)), shared_(std::make_unique<Shared>()) {
  Shared& s = *shared_;
  s.errors.resize(static_cast<size_t>(threads_));
  for (int w = 1; w < threads_; ++w) {
    s.helpers.emplace_back([&s, w, this] {
      unsigned seen = 0;
      for (;;) {
        std::unique_lock<std::mutex> lock(s.mutex);
        s.start.wait(lock, [&] { return s.stop || s.generation != seen; });
        if (s.stop) return;
        seen = s.generation;
        const auto* job = s.job;
        const int count = s.count;
        lock.unlock();
        int begin = 0, end = 0;
        piece(w, threads_, count, begin, end);
        try {
          if (begin < end) (*job)(w, begin, end);
        } catch (...) {
          s.errors[static_cast<size_t>(w)] = std::current_exception();
        }
        lock.lock();
        if (--s.running == 0) s.done.notify_one();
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
  if (threads_ == 1) {
    if (count > 0) job(0, 0, count);
    return;
  }
  Shared& s = *shared_;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.job = &job;
    s.count = count;
    s.running = threads_ - 1;
    ++s.generation;
    std::fill(s.errors.begin(), s.errors.end(), nullptr);
  }
  s.start.notify_all();
  int begin = 0, end = 0;
  piece(0, threads_, count, begin, end);
  try {
    if (begin < end) job(0, begin, end);
  } catch (...) {
    s.errors[0] = std::current_exception();
  }
  {
    std::unique_lock<std::mutex> lock(s.mutex);
    s.done.wait(lock, [&] { return s.running == 0; });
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
