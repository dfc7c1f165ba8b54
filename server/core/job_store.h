#pragma once
// Every job the service has accepted: in memory for queries and waits, and on disk as <data>/jobs/<id>/job.json
// (the v1::Job record, proto3 JSON), written durably at every change of state so that a restart, even after
// kill -9, knows every accepted job and where it was. Progress changes stay in memory (they are many, and a
// restarted job starts again anyway).
//
// Thread safety: one mutex guards the entries; waiters sleep on one condition variable that every change wakes.
// Records are written outside that mutex (fsync takes milliseconds), each job's under its own file mutex, and
// a record older than the one already written is skipped, so the file always ends at the newest state.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "dacrt/v1/render.pb.h"
#include "server/core/backend.h"
#include "server/core/job_listing.h"
#include "server/core/job_retention.h"

namespace dacrt::server {

/// How a job is told to stop, read by its worker without the store's lock.
struct JobControl {
  std::atomic<bool> stop{false};              ///< render() watches it (RenderSettings::cancel)
  std::atomic<bool> cancel_requested{false};  ///< the client cancelled (stop is raised after it); else a shutdown
};

/// One job and what the store keeps about it beside the record.
struct JobEntry {
  /// The record; for a finished job only what listings, filters and retention read (id, state, times, scene,
  /// name, labels, client token, the last state change), the whole record being in `packed`.
  v1::Job job;
  /// A finished job's whole record, serialized: a server keeps every finished job it has not been told to remove,
  /// and a parsed Job, with its dozens of small allocations, costs ~6 KB of resident memory where its bytes cost
  /// ~1.5 KB (issue 10's 5,000-job soak). Empty while the job is unfinished.
  std::string packed;
  uint64_t version = 1;   ///< raised by every change (JobSnapshot::version)
  std::chrono::steady_clock::time_point queued_since;  ///< submission or requeue, for Timings.queued_ms
  /// Replaced by a requeue, so that the stop of a cancelled run does not stop the next one.
  std::shared_ptr<JobControl> control = std::make_shared<JobControl>();

  std::mutex file_mutex;        ///< serialises writes of this job's record
  uint64_t written_version = 0; ///< the version of the record on disk (under file_mutex)
  bool removed = false;         ///< the job was deleted: its folder is gone, nothing is written again (file_mutex)
};

/// SUCCEEDED, FAILED or CANCELLED: nothing changes the job any more (CANCELLING is not final: it still runs).
bool is_final_state(v1::JobState state);
/// "queued", "running", "cancelling", ... (lowercase, for text and metrics)
const char* job_state_name(v1::JobState state);
/// Sets the state and appends the change, with its reason and the time, to the job's history.
void change_state(v1::Job& job, v1::JobState state, const std::string& reason);

class JobStore {
 public:
  explicit JobStore(std::filesystem::path jobs_folder);

  struct Recovered {
    std::vector<std::string> requeued;  ///< in the order they entered the queue (queued_at), to be queued again
    size_t cancelled = 0;               ///< records found CANCELLING, now CANCELLED
  };
  /// Reads every record. Jobs that were queued or running are set back to queued with the reason "requeued after
  /// a server restart"; jobs that were being cancelled become cancelled ("cancelled: the server stopped while it
  /// was being cancelled", their partial outputs removed) and are not run again. Both are written durably.
  Recovered recover();

  /// The job a client token names, if any.
  std::optional<v1::Job> find_by_token(const std::string& token) const;
  std::optional<v1::Job> find(const std::string& id) const;  ///< nullopt when no job has the id
  /// Creates the job's folder and writes its record durably, then adds it (a job is on disk before anyone can
  /// see it). ApiError(internal) when the write fails.
  void insert(const v1::Job& job);

  JobSnapshot snapshot(const std::string& id) const;  ///< ApiError(not_found)
  /// Newest first; state UNSPECIFIED: all; limit 0: all.
  std::vector<v1::Job> list(v1::JobState state, size_t limit) const;
  /// One page of the jobs that match `listing`, newest first (job_listing.h), with the token of the next page.
  v1::ListJobsResponse page(const JobListing& listing) const;
  /// Every finished (succeeded, failed, cancelled) job and when it finished, for retention.
  std::vector<FinishedJob> finished_jobs() const;

  /// Removes a finished job: from memory (and its client token's entry) at once, then its record and its folder
  /// from disk, the record first, so that a crash in between leaves a folder without a record, which the next
  /// start removes. Returns nullopt when it was removed; the job's state, and nothing changed, when the job is not
  /// finished. ApiError(not_found); ApiError(internal) when the files cannot be removed (the job is gone from
  /// this process, and the next start finds whatever is left of the record).
  std::optional<v1::JobState> remove_finished(const std::string& id);
  JobSnapshot wait_for_change(const std::string& id, uint64_t seen_version, std::chrono::milliseconds timeout) const;

  enum class Durability { memory_only, on_disk };
  /// Calls `change` on the entry under the lock; when it returns true the version is raised, waiters are woken
  /// and (on_disk) the record is written before this returns. Returns the job after.
  v1::Job update(const std::string& id, const std::function<bool(JobEntry&)>& change, Durability durability);

  /// Raises every unfinished job's stop flag (a shutdown: they stay queued or running on disk).
  void stop_all();

  std::map<v1::JobState, size_t> count_by_state() const;
  /// An unfinished (queued, running or cancelling) job on `scene_id`, if any: its id.
  std::optional<std::string> unfinished_job_on_scene(const std::string& scene_id) const;
  std::filesystem::path job_folder(const std::string& id) const;

 private:
  std::shared_ptr<JobEntry> entry(const std::string& id) const;  // ApiError(not_found); with mutex_ held
  void write_record(JobEntry& entry, const v1::Job& job, uint64_t version) const;

  std::filesystem::path jobs_folder_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::map<std::string, std::shared_ptr<JobEntry>> jobs_;
  std::map<std::string, std::string> by_token_;  ///< client token -> job id
};

}  // namespace dacrt::server
