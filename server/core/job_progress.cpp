#include "server/core/job_progress.h"

#include <algorithm>

namespace dacrt::server {

void ProgressPublisher::publish(double fraction, const std::string& phase, int bounce, double eta_seconds) {
  fraction_ = std::clamp(std::max(fraction_, fraction), 0.0, 1.0);
  jobs_.update(
      id_,
      [&](JobEntry& e) {
        if (e.job.state() != v1::JOB_STATE_RUNNING) return false;
        v1::JobProgress& p = *e.job.mutable_progress();
        // A version is a change: watchers are sent every version, so a repeat would be sent as news.
        const bool same_eta = eta_seconds < 0 ? !p.has_eta_seconds() : p.eta_seconds() == eta_seconds;
        const bool same_frame = frame_ ? p.has_frame() && p.frame() == *frame_ : !p.has_frame();
        if (p.fraction() == fraction_ && p.phase() == phase && p.bounce() == bounce && same_eta && same_frame &&
            p.frames_done() == frames_done_ && p.frames_total() == frames_total_) {
          return false;
        }
        p.set_fraction(fraction_);
        p.set_phase(phase);
        p.set_bounce(bounce);
        if (eta_seconds < 0) {
          p.clear_eta_seconds();
        } else {
          p.set_eta_seconds(eta_seconds);
        }
        p.set_frames_done(frames_done_);
        p.set_frames_total(frames_total_);
        if (frame_) {
          p.set_frame(*frame_);
        } else {
          p.clear_frame();
        }
        return true;
      },
      JobStore::Durability::memory_only);
}

}  // namespace dacrt::server
