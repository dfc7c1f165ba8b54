// ListJobs through the in-process Backend: names and labels on a job and the filters on them, and cursor paging
// (AIP-158) that lists every job exactly once while jobs are being added between the page calls.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "server/core/job_listing.h"
#include "tests/server/core/backend_fixture.h"

namespace dacrt::server::testing {
namespace {

v1::RenderJob labelled_job(const std::string& name, const std::map<std::string, std::string>& labels) {
  v1::RenderJob job = tiny_job();
  job.set_name(name);
  job.mutable_labels()->insert(labels.begin(), labels.end());
  return job;
}

std::set<std::string> ids_of(const v1::ListJobsResponse& page) {
  std::set<std::string> ids;
  for (const v1::Job& job : page.jobs()) ids.insert(job.id());
  return ids;
}

TEST(BackendJobListing, NameAndLabelsAreKeptAndFilterTheList) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const v1::Job a = backend.submit_job(labelled_job("shot 010", {{"show", "tide"}, {"seq", "010"}})).job;
  const v1::Job b = backend.submit_job(labelled_job("shot 020", {{"show", "tide"}, {"seq", "020"}})).job;
  const v1::Job c = backend.submit_job(labelled_job("shot 010", {{"show", "reef"}, {"seq", "010"}})).job;
  const v1::Job plain = backend.submit_job(tiny_job()).job;
  EXPECT_EQ(a.spec().name(), "shot 010");
  EXPECT_EQ(a.spec().labels().at("show"), "tide");
  EXPECT_EQ(backend.get_job(b.id()).spec().labels().at("seq"), "020");

  v1::ListJobsRequest request;
  EXPECT_EQ(ids_of(backend.list_job_page(request)), (std::set{a.id(), b.id(), c.id(), plain.id()}));
  (*request.mutable_labels())["show"] = "tide";
  EXPECT_EQ(ids_of(backend.list_job_page(request)), (std::set{a.id(), b.id()}));
  (*request.mutable_labels())["seq"] = "010";  // AND
  EXPECT_EQ(ids_of(backend.list_job_page(request)), std::set{a.id()});
  request.set_name("shot 020");
  EXPECT_TRUE(backend.list_job_page(request).jobs().empty());
  request.clear_labels();
  EXPECT_EQ(ids_of(backend.list_job_page(request)), std::set{b.id()});
  request.set_name("shot 010");
  EXPECT_EQ(ids_of(backend.list_job_page(request)), (std::set{a.id(), c.id()}));
  request.set_name("shot");  // exact, not a prefix
  EXPECT_TRUE(backend.list_job_page(request).jobs().empty());
  request.clear_name();
  (*request.mutable_labels())["show"] = "";  // a label with an empty value is not a missing one
  EXPECT_TRUE(backend.list_job_page(request).jobs().empty());

  // Filters are checked as the labels of a job are.
  v1::ListJobsRequest bad;
  (*bad.mutable_labels())["Show"] = "tide";
  EXPECT_EQ(api_error_of([&] { backend.list_job_page(bad); }).field(), "labels");
  bad.clear_labels();
  bad.set_name(std::string(129, 'n'));
  EXPECT_EQ(api_error_of([&] { backend.list_job_page(bad); }).field(), "name");
}

TEST(BackendJobListing, LabelsSurviveARestart) {
  TemporaryFolder data;
  std::string id;
  {
    Backend backend(test_config(data.path()));
    id = backend.submit_job(labelled_job("kept", {{"team", "fx"}})).job.id();
    wait_until_final(backend, id);
  }
  Backend backend(test_config(data.path()));
  const v1::Job job = backend.get_job(id);
  EXPECT_EQ(job.spec().name(), "kept");
  EXPECT_EQ(job.spec().labels().at("team"), "fx");
}

TEST(BackendJobListing, PagesListEveryJobOnceWhileJobsAreAdded) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_queued_jobs = 1000;
  Backend backend(config);
  std::set<std::string> before;
  for (int i = 0; i < 23; ++i) before.insert(backend.submit_job(tiny_job()).job.id());

  v1::ListJobsRequest request;
  request.set_page_size(5);
  std::vector<std::string> listed;
  std::set<std::string> added;
  int pages = 0;
  while (true) {
    const v1::ListJobsResponse page = backend.list_job_page(request);
    ++pages;
    ASSERT_LE(page.jobs_size(), 5);
    for (int i = 0; i < page.jobs_size(); ++i) {
      listed.push_back(page.jobs(i).id());
      if (i > 0) {
        EXPECT_GT(list_key(page.jobs(i - 1)), list_key(page.jobs(i)));  // newest first
      }
    }
    if (page.next_page_token().empty()) break;
    ASSERT_LE(pages, 10) << "the pages do not end";
    // Between two page calls, new jobs arrive (newer than every job listed so far).
    for (int i = 0; i < 3; ++i) added.insert(backend.submit_job(tiny_job()).job.id());
    request.set_page_token(page.next_page_token());
  }
  EXPECT_EQ(pages, 5);  // 23 jobs in pages of 5; the added ones are ahead of the first page's cursor
  const std::set<std::string> unique(listed.begin(), listed.end());
  EXPECT_EQ(unique.size(), listed.size()) << "a job was listed twice";
  EXPECT_EQ(unique, before);  // each job that existed at the first call, exactly once; none of the later ones
  // The first page of a new listing starts with the newest job.
  v1::ListJobsRequest first;
  first.set_page_size(1);
  const v1::ListJobsResponse newest = backend.list_job_page(first);
  ASSERT_EQ(newest.jobs_size(), 1);
  EXPECT_TRUE(added.contains(newest.jobs(0).id()));
  EXPECT_FALSE(newest.next_page_token().empty());
  // Default page size: 50, and the last page has no token.
  const v1::ListJobsResponse all = backend.list_job_page({});
  EXPECT_EQ(all.jobs_size(), int(before.size() + added.size()));
  EXPECT_TRUE(all.next_page_token().empty());
}

TEST(BackendJobListing, TokenSurvivesARestartAndAFilter) {
  TemporaryFolder data;
  std::string token;
  std::vector<std::string> ids;
  {
    Backend backend(test_config(data.path()));
    for (int i = 0; i < 3; ++i) ids.push_back(backend.submit_job(tiny_job()).job.id());
    v1::ListJobsRequest request;
    request.set_page_size(1);
    const v1::ListJobsResponse page = backend.list_job_page(request);
    ASSERT_EQ(page.jobs(0).id(), ids[2]);
    token = page.next_page_token();
    for (const std::string& id : ids) wait_until_final(backend, id);
  }
  Backend backend(test_config(data.path()));
  v1::ListJobsRequest request;
  request.set_page_token(token);
  const v1::ListJobsResponse rest = backend.list_job_page(request);
  ASSERT_EQ(rest.jobs_size(), 2);
  EXPECT_EQ(rest.jobs(0).id(), ids[1]);
  EXPECT_EQ(rest.jobs(1).id(), ids[0]);
  EXPECT_TRUE(rest.next_page_token().empty());
}

TEST(BackendJobListing, BadPagingIsRefusedNamingTheField) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const auto field_of = [&](const v1::ListJobsRequest& request) {
    return api_error_of([&] { backend.list_job_page(request); }).field();
  };
  for (const std::string& token : {std::string("x"), std::string("abc"), std::string(48, 'f'), std::string("zz"),
                                   std::string(600, '0'), std::string("6a6f627331")}) {
    v1::ListJobsRequest request;
    request.set_page_token(token);
    EXPECT_EQ(field_of(request), "pageToken") << token;
  }
  v1::ListJobsRequest request;
  request.set_page_size(1001);
  EXPECT_EQ(field_of(request), "pageSize");
  request.set_page_size(-1);
  EXPECT_EQ(field_of(request), "pageSize");
  request.clear_page_size();
  request.set_limit(2000);  // the former name of pageSize, with its bounds
  EXPECT_EQ(field_of(request), "limit");
  request.set_page_size(5);  // the new name wins: the old one is not looked at
  EXPECT_NO_THROW(backend.list_job_page(request));
}

}  // namespace
}  // namespace dacrt::server::testing
