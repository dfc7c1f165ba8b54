#pragma once
// Resident memory of this process from /proc (Linux): the current RSS and the peak (VmHWM), whose mark can be
// reset so that the peak of one trace call can be read on its own.

namespace dacrt::bench {

/// Returns freed heap pages to the system (malloc_trim), so memory freed by an earlier trace does not hide the
/// next one's allocations.
void release_free_memory();

/// VmRSS in MiB, or a negative value when /proc/self/status cannot be read.
double current_rss_mb();

/// VmHWM in MiB (the peak RSS since the process started or since the last reset), negative when unreadable.
double peak_rss_mb();

/// Resets VmHWM to the current RSS by writing "5" to /proc/self/clear_refs (Linux >= 4.0, see proc(5)).
/// Returns false when the kernel refuses; the peak then covers the whole run so far.
bool reset_peak_rss();

}  // namespace dacrt::bench
