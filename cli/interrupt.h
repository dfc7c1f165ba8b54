#pragma once
// Ctrl-C cancels a render cleanly: the first SIGINT raises a flag that render() polls as RenderSettings::cancel
// (it then throws RenderCancelled within a fraction of a second); a second SIGINT kills the process as usual.

#include <atomic>

namespace dacrt::cli {

/// Installs the SIGINT handler (the program's main calls this once).
void install_interrupt_handler();

/// Whether SIGINT has arrived since install_interrupt_handler().
bool interrupt_requested();

/// The flag behind interrupt_requested(), for RenderSettings::cancel.
const std::atomic<bool>* interrupt_flag();

}  // namespace dacrt::cli
