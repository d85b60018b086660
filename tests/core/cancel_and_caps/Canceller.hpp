#pragma once

// Measures how long a solve takes to honour its cancellation flag: a second thread waits
// until the solve has reached the phase under test (arm(), called from a progress callback
// or a problem decorator on the solving thread), waits `delay` more so that the flag lands
// at an arbitrary point inside that phase, then sets the flag and notes the time. The
// latency is from that store to the moment the solve call returned (returned()).

#include <atomic>
#include <chrono>
#include <thread>

namespace payload::faulttest {

class Canceller {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Canceller(std::chrono::microseconds delay) : thread_([this, delay] { run(delay); }) {}
  ~Canceller() {
    quit_.store(true);
    thread_.join();
  }
  Canceller(const Canceller&) = delete;
  Canceller& operator=(const Canceller&) = delete;

  const std::atomic<bool>* flag() const { return &cancel_; }
  // The solve has reached the phase: cancel after the delay.
  void arm() { armed_.store(true); }
  // Sets the flag at once, from the calling thread.
  void cancelNow() {
    setAt_.store(Clock::now().time_since_epoch().count());
    cancel_.store(true);
  }
  bool armed() const { return armed_.load(); }
  bool fired() const { return cancel_.load(); }

  // Call right after the solve returned. ms from the flag's store to now; −1 when the
  // flag was never set (the solve ended first).
  double returned() {
    const auto now = Clock::now();
    quit_.store(true);
    if (!cancel_.load()) return -1.0;
    const Clock::time_point set{Clock::duration{setAt_.load()}};
    return std::chrono::duration<double, std::milli>(now - set).count();
  }

 private:
  void run(std::chrono::microseconds delay) {
    while (!armed_.load()) {
      if (quit_.load()) return;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    const auto until = Clock::now() + delay;
    while (Clock::now() < until) {
      if (quit_.load()) return;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (quit_.load() || cancel_.load()) return;
    cancelNow();
  }

  std::atomic<bool> cancel_{false};
  std::atomic<bool> armed_{false};
  std::atomic<bool> quit_{false};
  std::atomic<Clock::rep> setAt_{0};
  std::thread thread_;
};

// Sanitizer builds run slower by about this factor (set by tests/core/cancel_and_caps/CMakeLists.txt).
#ifndef PAYLOAD_TIME_FACTOR
#define PAYLOAD_TIME_FACTOR 1
#endif
constexpr double kTimeFactor = PAYLOAD_TIME_FACTOR;

// The bound every phase must meet, ms (50 ms in an ordinary build).
constexpr double kCancelBound_ms = 50.0 * kTimeFactor;

}  // namespace payload::faulttest
