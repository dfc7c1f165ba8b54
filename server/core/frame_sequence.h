#pragma once
// The render of a frame job (RenderJob.frames) on its worker: the scene read once, then each frame not yet finished
// posed, rendered and written in frame order, each recorded in the job (Job.finished_frames, durably) once its
// files are on disk, so that a restart, a shutdown or a requeue goes on from the first unfinished frame and never
// renders a finished one again. JobRunner does the rest (the job's start, its final state, the clean-up).

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "server/core/job_progress.h"
#include "server/core/job_store.h"
#include "server/core/metrics.h"
#include "server/core/scene_store.h"

namespace dacrt::server {

struct FrameSequenceRun {
  std::string id;
  v1::RenderJob spec;  ///< validated, with frames
  std::shared_ptr<JobControl> control;
  std::filesystem::path folder;
  uint32_t attempt = 0;       ///< the job's attempt, recorded with each frame it renders
  std::set<int> finished;     ///< the frames finished before this run (the record's)
  RenderSettings settings;    ///< the job's, its cancel flag wired
};

struct FrameSequenceResult {
  int rendered = 0;                 ///< frames rendered by this run
  RenderStatistics last;            ///< the last frame rendered by this run (empty when it rendered none)
  std::vector<std::string> warnings;  ///< every frame's, each once
};

/// Renders the unfinished frames of `run` and then the sequence's preview; adds each frame's times to `timings`
/// (load_ms: the scene's one read) and its rays to the metrics. Throws RenderCancelled when the job's stop flag is
/// raised (between frames or inside one), and whatever the load or the render throws; frames finished before
/// stay recorded either way.
FrameSequenceResult render_frame_sequence(SceneStore& scenes, JobStore& jobs, Metrics& metrics,
                                          const FrameSequenceRun& run, ProgressPublisher& progress,
                                          v1::Timings& timings);

}  // namespace dacrt::server
