#include "server/core/job_store.h"

#include <algorithm>

#include "server/core/api_error.h"
#include "server/core/durable_file.h"
#include "server/core/frame_outputs.h"
#include "server/core/ids.h"
#include "server/core/job_outputs.h"
#include "server/core/proto_json.h"
#include "server/core/rfc3339_time.h"

namespace dacrt::server {
namespace {

constexpr const char* kJobRecord = "job.json";

/// What of a finished job stays parsed: the fields that listings (job_listing.h), retention (finished_at) and
/// the store's own look-ups read.
v1::Job slim_record(const v1::Job& job) {
  v1::Job slim;
  slim.set_id(job.id());
  slim.set_state(job.state());
  slim.set_created_at(job.created_at());
  slim.set_queued_at(job.queued_at());
  v1::RenderJob& spec = *slim.mutable_spec();
  spec.set_scene_id(job.spec().scene_id());
  spec.set_name(job.spec().name());
  *spec.mutable_labels() = job.spec().labels();
  spec.set_client_token(job.spec().client_token());
  if (!job.history().empty()) *slim.add_history() = job.history(job.history_size() - 1);
  return slim;
}

/// A finished job's record goes into its bytes (JobEntry::packed); an unfinished one stays as it is.
void pack_if_finished(JobEntry& e) {
  if (!is_final_state(e.job.state()) || !e.packed.empty()) return;
  e.job.SerializeToString(&e.packed);
  e.packed.shrink_to_fit();
  v1::Job slim = slim_record(e.job);
  e.job.Swap(&slim);  // the whole record's allocations go with `slim`
}

/// The whole record back in place (before a change).
void unpack(JobEntry& e) {
  if (e.packed.empty()) return;
  v1::Job whole;
  whole.ParseFromString(e.packed);
  e.job.Swap(&whole);
  std::string().swap(e.packed);
}

/// The whole record, as clients see it.
v1::Job whole_record(const JobEntry& e) {
  if (e.packed.empty()) return e.job;
  v1::Job whole;
  whole.ParseFromString(e.packed);
  return whole;
}

}  // namespace

bool is_final_state(v1::JobState state) {
  return state == v1::JOB_STATE_SUCCEEDED || state == v1::JOB_STATE_FAILED || state == v1::JOB_STATE_CANCELLED;
}

const char* job_state_name(v1::JobState state) {
  switch (state) {
    case v1::JOB_STATE_QUEUED: return "queued";
    case v1::JOB_STATE_RUNNING: return "running";
    case v1::JOB_STATE_SUCCEEDED: return "succeeded";
    case v1::JOB_STATE_FAILED: return "failed";
    case v1::JOB_STATE_CANCELLED: return "cancelled";
    case v1::JOB_STATE_CANCELLING: return "cancelling";
    default: return "unspecified";
  }
}

void change_state(v1::Job& job, v1::JobState state, const std::string& reason) {
  job.set_state(state);
  v1::StateChange& change = *job.add_history();
  change.set_state(state);
  change.set_reason(reason);
  change.set_at(rfc3339_now());
}

JobStore::JobStore(std::filesystem::path jobs_folder) : jobs_folder_(std::move(jobs_folder)) {}

std::filesystem::path JobStore::job_folder(const std::string& id) const { return jobs_folder_ / id; }

JobStore::Recovered JobStore::recover() {
  std::vector<std::shared_ptr<JobEntry>> found;
  std::error_code error;
  for (const auto& item : std::filesystem::directory_iterator(jobs_folder_, error)) {
    const std::string id = item.path().filename().string();
    if (!item.is_directory() || !is_job_id(id)) continue;  // not written by the server
    remove_temporary_files(item.path());
    const std::filesystem::path record = item.path() / kJobRecord;
    if (!std::filesystem::exists(record)) {
      // The folder is made just before the first record is written; without one the job was never accepted.
      std::filesystem::remove_all(item.path(), error);
      continue;
    }
    auto entry = std::make_shared<JobEntry>();
    std::string reason;
    if (!parse_record_json(read_whole_file(record), &entry->job, &reason) || entry->job.id() != id) continue;
    found.push_back(std::move(entry));
  }
  if (error) {
    throw ApiError(ErrorCode::internal, "cannot read the job folder '" + jobs_folder_.string() + "': " +
                                            error.message());
  }
  // Queue order: when each entered the queue (queued_at has microseconds; records of older versions have only
  // created_at); the id breaks ties so that every start orders them alike. The queue then puts higher
  // priorities first.
  const auto queued_at = [](const v1::Job& job) {
    return job.queued_at().empty() ? job.created_at() : job.queued_at();
  };
  std::sort(found.begin(), found.end(), [&](const auto& a, const auto& b) {
    if (queued_at(a->job) != queued_at(b->job)) return queued_at(a->job) < queued_at(b->job);
    return a->job.id() < b->job.id();
  });
  Recovered recovered;
  const auto now = std::chrono::steady_clock::now();
  for (std::shared_ptr<JobEntry>& entry : found) {
    v1::Job& job = entry->job;
    entry->queued_since = now;
    if (job.queued_at().empty()) job.set_queued_at(job.created_at());  // a record of an older version
    // A frame the process was writing when it ended is not in the record: its folder goes, the finished stay.
    if (job.spec().has_frames() && !is_final_state(job.state())) {
      remove_unfinished_frames(job_folder(job.id()), finished_frame_numbers(job));
    }
    if (job.state() == v1::JOB_STATE_QUEUED || job.state() == v1::JOB_STATE_RUNNING) {
      change_state(job, v1::JOB_STATE_QUEUED, "requeued after a server restart");
      job.mutable_progress()->Clear();
      job.mutable_progress()->set_phase("queued");
      write_record(*entry, job, entry->version);
      recovered.requeued.push_back(job.id());
    } else if (job.state() == v1::JOB_STATE_CANCELLING) {
      // The client's cancel was recorded, and then the process ended before the worker let go: honour it. The
      // render may have got as far as writing files (or some of them); none of them is served.
      remove_job_outputs(job_folder(job.id()));
      change_state(job, v1::JOB_STATE_CANCELLED, "cancelled: the server stopped while it was being cancelled");
      job.mutable_progress()->set_phase("done");
      write_record(*entry, job, entry->version);
      ++recovered.cancelled;
    }
    if (!job.spec().client_token().empty()) by_token_[job.spec().client_token()] = job.id();
    pack_if_finished(*entry);
    jobs_[entry->job.id()] = entry;
  }
  return recovered;
}

std::optional<v1::Job> JobStore::find_by_token(const std::string& token) const {
  std::lock_guard lock(mutex_);
  const auto found = by_token_.find(token);
  if (found == by_token_.end()) return std::nullopt;
  return whole_record(*jobs_.at(found->second));
}

std::optional<v1::Job> JobStore::find(const std::string& id) const {
  std::lock_guard lock(mutex_);
  const auto found = jobs_.find(id);
  if (found == jobs_.end()) return std::nullopt;
  return whole_record(*found->second);
}

void JobStore::insert(const v1::Job& job) {
  auto entry = std::make_shared<JobEntry>();
  entry->job = job;
  entry->queued_since = std::chrono::steady_clock::now();
  create_directory_durably(job_folder(job.id()));
  write_record(*entry, job, entry->version);
  std::lock_guard lock(mutex_);
  if (!job.spec().client_token().empty()) by_token_[job.spec().client_token()] = job.id();
  jobs_[job.id()] = std::move(entry);
  changed_.notify_all();
}

std::shared_ptr<JobEntry> JobStore::entry(const std::string& id) const {
  const auto found = jobs_.find(id);
  if (found == jobs_.end()) throw ApiError(ErrorCode::not_found, "no job with the id '" + id + "'", "id");
  return found->second;
}

JobSnapshot JobStore::snapshot(const std::string& id) const {
  std::lock_guard lock(mutex_);
  const std::shared_ptr<JobEntry> e = entry(id);
  return {whole_record(*e), e->version};
}

std::vector<v1::Job> JobStore::list(v1::JobState state, size_t limit) const {
  std::vector<std::shared_ptr<JobEntry>> matching;
  std::lock_guard lock(mutex_);
  for (const auto& [id, e] : jobs_) {
    if (state == v1::JOB_STATE_UNSPECIFIED || e->job.state() == state) matching.push_back(e);
  }
  std::sort(matching.begin(), matching.end(),
            [](const auto& a, const auto& b) { return list_key(a->job) > list_key(b->job); });
  if (limit > 0 && matching.size() > limit) matching.resize(limit);
  std::vector<v1::Job> out;
  out.reserve(matching.size());
  for (const auto& e : matching) out.push_back(whole_record(*e));
  return out;
}

v1::ListJobsResponse JobStore::page(const JobListing& listing) const {
  // The keys and entries of the matching jobs after the cursor; only the page's own jobs are copied.
  std::vector<std::pair<JobListKey, const JobEntry*>> matching;
  v1::ListJobsResponse response;
  std::lock_guard lock(mutex_);
  for (const auto& [id, e] : jobs_) {
    JobListKey key = list_key(e->job);
    if (listing.after && !(key < *listing.after)) continue;
    if (matches(listing, e->job)) matching.emplace_back(std::move(key), e.get());
  }
  const size_t size = std::min(matching.size(), listing.page_size);
  std::partial_sort(matching.begin(), matching.begin() + std::ptrdiff_t(size), matching.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t i = 0; i < size; ++i) *response.add_jobs() = whole_record(*matching[i].second);
  if (matching.size() > size) response.set_next_page_token(page_token_after(response.jobs(int(size) - 1)));
  return response;
}

std::vector<FinishedJob> JobStore::finished_jobs() const {
  std::vector<FinishedJob> finished;
  std::lock_guard lock(mutex_);
  for (const auto& [id, e] : jobs_) {
    if (is_final_state(e->job.state())) finished.push_back({id, finished_at(e->job)});
  }
  return finished;
}

std::optional<v1::JobState> JobStore::remove_finished(const std::string& id) {
  std::shared_ptr<JobEntry> e;
  {
    std::lock_guard lock(mutex_);
    e = entry(id);
    if (!is_final_state(e->job.state())) return e->job.state();
    const std::string& token = e->job.spec().client_token();
    if (!token.empty()) by_token_.erase(token);
    jobs_.erase(id);
    ++e->version;
    changed_.notify_all();  // waiters on the job see it gone (their next look-up is not_found)
  }
  // A record write that was under way (the final state's, just after the change in memory) ends first; none
  // starts after this.
  std::lock_guard file_lock(e->file_mutex);
  e->removed = true;
  const std::filesystem::path folder = job_folder(id);
  std::error_code error;
  std::filesystem::remove(folder / kJobRecord, error);
  if (!error) sync_directory(folder);
  if (!error) std::filesystem::remove_all(folder, error);
  if (error) {
    throw ApiError(ErrorCode::internal, "cannot remove the files of job " + id + ": " + error.message());
  }
  sync_directory(jobs_folder_);
  return std::nullopt;
}

JobSnapshot JobStore::wait_for_change(const std::string& id, uint64_t seen_version,
                                      std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  const std::shared_ptr<JobEntry> e = entry(id);
  changed_.wait_for(lock, timeout, [&] { return e->version > seen_version; });
  return {whole_record(*e), e->version};
}

v1::Job JobStore::update(const std::string& id, const std::function<bool(JobEntry&)>& change,
                         Durability durability) {
  std::shared_ptr<JobEntry> e;
  v1::Job after;
  uint64_t version = 0;
  bool changed = false;
  {
    std::lock_guard lock(mutex_);
    e = entry(id);
    unpack(*e);
    changed = change(*e);
    if (changed) {
      ++e->version;
      changed_.notify_all();
    }
    after = e->job;
    version = e->version;
    pack_if_finished(*e);
  }
  if (changed && durability == Durability::on_disk) write_record(*e, after, version);
  return after;
}

void JobStore::write_record(JobEntry& entry, const v1::Job& job, uint64_t version) const {
  std::lock_guard lock(entry.file_mutex);
  if (entry.removed) return;                      // deleted: its folder is gone
  if (version <= entry.written_version) return;  // a newer record is already on disk
  write_file_durably(job_folder(job.id()) / kJobRecord, record_json(job));
  entry.written_version = version;
}

void JobStore::stop_all() {
  std::lock_guard lock(mutex_);
  for (const auto& [id, e] : jobs_) {
    if (!is_final_state(e->job.state())) e->control->stop = true;
  }
}

std::map<v1::JobState, size_t> JobStore::count_by_state() const {
  std::map<v1::JobState, size_t> counts;
  std::lock_guard lock(mutex_);
  for (const auto& [id, e] : jobs_) ++counts[e->job.state()];
  return counts;
}

std::optional<std::string> JobStore::unfinished_job_on_scene(const std::string& scene_id) const {
  std::lock_guard lock(mutex_);
  for (const auto& [id, e] : jobs_) {
    if (e->job.spec().scene_id() == scene_id && !is_final_state(e->job.state())) return id;
  }
  return std::nullopt;
}

}  // namespace dacrt::server
