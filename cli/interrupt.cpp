#include "cli/interrupt.h"

#include <csignal>

namespace dacrt::cli {
namespace {

// Only a lock-free atomic flag may be written from a signal handler (C++20 [support.signal]).
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_interrupt(int) {
  interrupted.store(true, std::memory_order_relaxed);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process even if a phase takes long
}

}  // namespace

void install_interrupt_handler() { std::signal(SIGINT, on_interrupt); }

bool interrupt_requested() { return interrupted.load(std::memory_order_relaxed); }

const std::atomic<bool>* interrupt_flag() { return &interrupted; }

}  // namespace dacrt::cli
