#pragma once
// How the server's process uses glibc's malloc (issue 10, point 12: resident memory grew with every job).
//
// A render allocates and frees megabytes per job (path and ray buffers, the per-call triangle records of DACRT's
// partitioning, Embree's BVH), while the service keeps small allocations alive across jobs (job records,
// connection and request state). glibc maps an allocation above M_MMAP_THRESHOLD (128 KiB) with its own mmap and
// unmaps it when freed, but by default it raises that threshold to the size of every mapped block that is freed
// (up to 32 MiB): after the first jobs, the render buffers come from the arenas' heaps instead, interleaved with
// the small long-lived allocations, which pin the freed pages around them. Resident memory then rose by about
// 50 KB per job (the soak, README "The render service"), and malloc_trim(0) after each job did not stop it.
// Fixing the threshold (mallopt turns the dynamic adjustment off) keeps every large buffer in a mapping of its
// own, returned to the system when the job frees it; with it the soak stays flat.

namespace dacrt::server {

/// The threshold the server fixes: glibc's own initial value, which then no longer moves.
constexpr int kMmapThresholdBytes = 128 * 1024;

/// mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes) where the C library is glibc, unless the environment sets the
/// threshold itself (MALLOC_MMAP_THRESHOLD_, or mmap_threshold in GLIBC_TUNABLES), which then wins. Call it at
/// the start of main(), before the threads. Returns whether it set it.
bool use_fixed_mmap_threshold();

}  // namespace dacrt::server
