// Retention of finished jobs (--keep-finished-jobs N, --keep-days D): the choice itself with a clock the test
// gives, and the Backend applying it at start and after each job finishes. Ages come from the records' times
// (edited on disk between two starts), never from sleeping; queued and running jobs are never removed.

#include <gtest/gtest.h>

#include <filesystem>

#include "server/core/durable_file.h"
#include "server/core/job_retention.h"
#include "server/core/proto_json.h"
#include "server/core/rfc3339_time.h"
#include "tests/server/core/backend_fixture.h"

namespace dacrt::server::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::hours;
using Clock = std::chrono::system_clock;

bool job_on_disk(const TemporaryFolder& data, const std::string& id) {
  return fs::exists(fs::path(data.path()) / "jobs" / id / "job.json");
}

/// Rewrites the record of `id` so that it finished at `when` (its last state change), as if that long ago.
void set_finished_at(const TemporaryFolder& data, const std::string& id, Clock::time_point when) {
  const fs::path record = fs::path(data.path()) / "jobs" / id / "job.json";
  v1::Job job;
  ASSERT_TRUE(parse_record_json(read_whole_file(record), &job, nullptr));
  ASSERT_GT(job.history_size(), 0);
  job.mutable_history(job.history_size() - 1)->set_at(format_rfc3339(when));
  write_file_durably(record, record_json(job));
}

/// Runs `count` tiny jobs one after the other; their ids, oldest first.
std::vector<std::string> run_tiny_jobs(Backend& backend, int count) {
  std::vector<std::string> ids;
  for (int i = 0; i < count; ++i) {
    ids.push_back(backend.submit_job(tiny_job()).job.id());
    EXPECT_EQ(wait_until_final(backend, ids.back()).state(), v1::JOB_STATE_SUCCEEDED);
  }
  return ids;
}

TEST(JobRetention, OldestFinishedGoFirstByCountAndByAge) {
  const Clock::time_point now = Clock::now();
  const std::vector<FinishedJob> finished = {
      {"d", format_rfc3339(now - hours(1))},
      {"a", format_rfc3339(now - hours(24 * 30))},
      {"c", format_rfc3339(now - hours(24 * 2))},
      {"b", format_rfc3339(now - hours(24 * 8))},
  };
  EXPECT_TRUE(jobs_past_retention(finished, RetentionPolicy{}, now).empty());
  EXPECT_EQ(jobs_past_retention(finished, RetentionPolicy{2, 0}, now), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(jobs_past_retention(finished, RetentionPolicy{4, 0}, now), std::vector<std::string>{});
  EXPECT_EQ(jobs_past_retention(finished, RetentionPolicy{0, 7}, now), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(jobs_past_retention(finished, RetentionPolicy{0, 1}, now), (std::vector<std::string>{"a", "b", "c"}));
  // Both: whichever removes more.
  EXPECT_EQ(jobs_past_retention(finished, RetentionPolicy{1, 7}, now), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(jobs_past_retention(finished, RetentionPolicy{3, 1}, now), (std::vector<std::string>{"a", "b", "c"}));
  // The same time: the id decides, the same way every time.
  const std::vector<FinishedJob> tied = {{"y", format_rfc3339(now)}, {"x", format_rfc3339(now)}};
  EXPECT_EQ(jobs_past_retention(tied, RetentionPolicy{1, 0}, now), std::vector<std::string>{"x"});
}

TEST(BackendJobRetention, KeepFinishedJobsRemovesTheOldestAfterEachJob) {
  TemporaryFolder data;
  std::vector<std::string> ids;
  {
    ServiceConfig config = test_config(data.path());
    config.keep_finished_jobs = 2;
    Backend backend(config);
    ids = run_tiny_jobs(backend, 4);
  }  // the worker has finished its last retention pass once the Backend is gone
  EXPECT_FALSE(job_on_disk(data, ids[0]));
  EXPECT_FALSE(job_on_disk(data, ids[1]));
  EXPECT_FALSE(fs::exists(fs::path(data.path()) / "jobs" / ids[0]));  // the folder with its files
  EXPECT_TRUE(job_on_disk(data, ids[2]));
  EXPECT_TRUE(job_on_disk(data, ids[3]));
}

TEST(BackendJobRetention, AppliedAtStartAndNeverToUnfinishedJobs) {
  TemporaryFolder data;
  std::vector<std::string> finished;
  std::string running, queued;
  {
    Backend backend(test_config(data.path()));  // keeps everything
    finished = run_tiny_jobs(backend, 3);
    running = backend.submit_job(long_job()).job.id();
    queued = backend.submit_job(long_job()).job.id();
    ASSERT_EQ(wait_until_tracing(backend, running).state(), v1::JOB_STATE_RUNNING);
  }  // both stay queued on disk
  ServiceConfig config = test_config(data.path());
  config.keep_finished_jobs = 1;
  Backend backend(config);
  EXPECT_EQ(api_error_of([&] { backend.get_job(finished[0]); }).code(), ErrorCode::not_found);
  EXPECT_EQ(api_error_of([&] { backend.get_job(finished[1]); }).code(), ErrorCode::not_found);
  EXPECT_FALSE(job_on_disk(data, finished[0]));
  EXPECT_EQ(backend.get_job(finished[2]).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_FALSE(is_final(backend.get_job(running).state()));
  EXPECT_FALSE(is_final(backend.get_job(queued).state()));
  backend.cancel_job(queued);  // a cancelled job is finished: now it is the newest, and the succeeded one goes
  EXPECT_FALSE(job_on_disk(data, finished[2]));
  EXPECT_EQ(backend.get_job(queued).state(), v1::JOB_STATE_CANCELLED);
  backend.cancel_job(running);
}

TEST(BackendJobRetention, KeepDaysRemovesJobsThatFinishedLongerAgo) {
  TemporaryFolder data;
  std::vector<std::string> ids;
  {
    Backend backend(test_config(data.path()));
    ids = run_tiny_jobs(backend, 3);
  }
  set_finished_at(data, ids[0], Clock::now() - hours(24 * 10));
  set_finished_at(data, ids[1], Clock::now() - hours(24 * 6));
  ServiceConfig config = test_config(data.path());
  config.keep_days = 7;
  Backend backend(config);
  EXPECT_FALSE(job_on_disk(data, ids[0]));
  EXPECT_EQ(backend.get_job(ids[1]).state(), v1::JOB_STATE_SUCCEEDED);  // 6 days: kept
  EXPECT_EQ(backend.get_job(ids[2]).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(backend.list_jobs().size(), 2u);
}

TEST(BackendJobRetention, NegativeSettingsAreRefused) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.keep_finished_jobs = -1;
  EXPECT_THROW({ Backend backend(config); }, std::invalid_argument);
  config.keep_finished_jobs = 0;
  config.keep_days = -1;
  EXPECT_THROW({ Backend backend(config); }, std::invalid_argument);
}

}  // namespace
}  // namespace dacrt::server::testing
