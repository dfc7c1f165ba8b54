#include "cli/interrupt.h"

#include <csignal>

namespace dacrt::cli {
namespace {

// Only a lock-free atomic flag may be written from a signal handler (C++20 [support.signal]).
volatile std::sig_atomic_t interrupted = 0;

extern "C" void on_interrupt(int) {
  interrupted = 1;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process even if a phase takes long
}

}  // namespace

void install_interrupt_handler() { std::signal(SIGINT, on_interrupt); }

bool interrupt_requested() { return interrupted != 0; }

}  // namespace dacrt::cli
