#pragma once
// The cancellation tests' other thread: raises a cancel flag after a delay, as a service thread would while the
// test's own thread is inside a long call.

#include <atomic>
#include <chrono>
#include <thread>

namespace dacrt::testing {

class RaiseAfter {
 public:
  using Clock = std::chrono::steady_clock;

  RaiseAfter(std::atomic<bool>& flag, std::chrono::milliseconds delay)
      : thread_([this, &flag, delay] {
          std::this_thread::sleep_for(delay);
          raised_ = Clock::now();
          flag.store(true);
        }) {}
  /// Waits for the raise, so that the thread never outlives the flag, whatever the test did meanwhile.
  ~RaiseAfter() { join(); }
  RaiseAfter(const RaiseAfter&) = delete;
  RaiseAfter& operator=(const RaiseAfter&) = delete;

  /// When the flag was raised (waits for it).
  Clock::time_point raised() {
    join();
    return raised_;
  }
  /// Milliseconds from the raise to `t` (negative when `t` came first).
  double ms_until(Clock::time_point t) { return std::chrono::duration<double, std::milli>(t - raised()).count(); }

 private:
  void join() {
    if (thread_.joinable()) thread_.join();
  }

  Clock::time_point raised_;  // declared before thread_, which writes it
  std::thread thread_;
};

}  // namespace dacrt::testing
