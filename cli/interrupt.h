#pragma once
// Ctrl-C cancels a render cleanly: the first SIGINT sets a flag that the progress callback turns into
// "cancel" (render() then throws RenderCancelled within one phase); a second SIGINT kills the process as usual.

namespace dacrt::cli {

/// Installs the SIGINT handler (the program's main calls this once).
void install_interrupt_handler();

/// Whether SIGINT has arrived since install_interrupt_handler().
bool interrupt_requested();

}  // namespace dacrt::cli
