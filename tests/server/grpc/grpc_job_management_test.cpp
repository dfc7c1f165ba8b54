// DeleteJob, RequeueJob and ListJobs' filters and pages against the real dacrt-server over gRPC: the same rules
// as HTTP's (tests/server/http/http_job_management_test.cpp), with gRPC's codes: FAILED_PRECONDITION for a job in
// the wrong state, INVALID_ARGUMENT for a bad page token.
#include <set>

#include <gtest/gtest.h>

#include "tests/server/grpc/grpc_test_client.h"

namespace dacrt::server::testing::grpc_client {
namespace {

class GrpcJobManagement : public SharedServerTest<GrpcJobManagement> {
 public:
  static std::vector<std::string> server_args() { return {"--workers", "1"}; }
};

v1::Job submit(Stub& stub, const v1::RenderJob& spec) {
  v1::SubmitJobRequest request;
  *request.mutable_job() = spec;
  v1::Job job;
  const grpc::Status status = stub.SubmitJob(call_context().get(), request, &job);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return job;
}

grpc::Status delete_job(Stub& stub, const std::string& id) {
  v1::DeleteJobRequest request;
  request.set_id(id);
  v1::DeleteJobResponse response;
  return stub.DeleteJob(call_context().get(), request, &response);
}

grpc::Status requeue_job(Stub& stub, const std::string& id, v1::Job* job) {
  v1::RequeueJobRequest request;
  request.set_id(id);
  return stub.RequeueJob(call_context().get(), request, job);
}

grpc::Status cancel_job(Stub& stub, const std::string& id, v1::Job* job) {
  v1::CancelJobRequest request;
  request.set_id(id);
  return stub.CancelJob(call_context().get(), request, job);
}

grpc::Status get_job(Stub& stub, const std::string& id, v1::Job* job) {
  v1::GetJobRequest request;
  request.set_id(id);
  return stub.GetJob(call_context().get(), request, job);
}

TEST_F(GrpcJobManagement, DeleteRemovesAFinishedJobAndRefusesAnUnfinishedOne) {
  const v1::Job done = submit(stub(), tiny_job());
  ASSERT_EQ(wait_for_final_state(stub(), done.id()).state(), v1::JOB_STATE_SUCCEEDED);
  const v1::Job running = submit(stub(), long_job());
  EXPECT_EQ(delete_job(stub(), running.id()).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  v1::Job job;
  EXPECT_TRUE(get_job(stub(), running.id(), &job).ok());

  ASSERT_TRUE(delete_job(stub(), done.id()).ok());
  EXPECT_EQ(get_job(stub(), done.id(), &job).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(delete_job(stub(), done.id()).error_code(), grpc::StatusCode::NOT_FOUND);
  std::string bytes;
  EXPECT_EQ(read_output(stub(), done.id(), v1::OUTPUT_KIND_EXR, &bytes).error_code(), grpc::StatusCode::NOT_FOUND);

  ASSERT_TRUE(cancel_job(stub(), running.id(), &job).ok());
  EXPECT_EQ(wait_for_final_state(stub(), running.id()).state(), v1::JOB_STATE_CANCELLED);
  EXPECT_TRUE(delete_job(stub(), running.id()).ok());
}

TEST_F(GrpcJobManagement, RequeueQueuesACancelledJobAgain) {
  const v1::Job running = submit(stub(), long_job());
  const v1::Job queued = submit(stub(), tiny_job());
  v1::Job job;
  ASSERT_TRUE(cancel_job(stub(), queued.id(), &job).ok());
  ASSERT_EQ(job.state(), v1::JOB_STATE_CANCELLED);
  ASSERT_TRUE(requeue_job(stub(), queued.id(), &job).ok());
  EXPECT_EQ(job.state(), v1::JOB_STATE_QUEUED);
  ASSERT_EQ(job.history_size(), 3);
  EXPECT_EQ(job.history(2).reason(), "requeued by the client");
  EXPECT_EQ(requeue_job(stub(), queued.id(), &job).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(requeue_job(stub(), running.id(), &job).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  ASSERT_TRUE(cancel_job(stub(), running.id(), &job).ok());
  EXPECT_EQ(wait_for_final_state(stub(), queued.id()).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(requeue_job(stub(), std::string(32, '0'), &job).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(GrpcJobManagement, ListJobsFiltersAndPagesEveryJobOnce) {
  std::set<std::string> tagged;
  for (int i = 0; i < 5; ++i) {
    v1::RenderJob spec = tiny_job();
    spec.set_name(i % 2 == 0 ? "even" : "odd");
    (*spec.mutable_labels())["suite"] = "grpc";
    spec.set_priority(i);
    tagged.insert(submit(stub(), spec).id());
  }
  v1::ListJobsRequest request;
  (*request.mutable_labels())["suite"] = "grpc";
  request.set_page_size(2);
  std::vector<std::string> listed;
  for (int pages = 0;; ++pages) {
    ASSERT_LT(pages, 10);
    v1::ListJobsResponse page;
    const grpc::Status status = stub().ListJobs(call_context().get(), request, &page);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_LE(page.jobs_size(), 2);
    for (const v1::Job& job : page.jobs()) listed.push_back(job.id());
    if (page.next_page_token().empty()) break;
    submit(stub(), tiny_job());  // arrives between two pages
    request.set_page_token(page.next_page_token());
  }
  EXPECT_EQ(listed.size(), 5u);
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), tagged);

  v1::ListJobsRequest by_name;
  by_name.set_name("even");
  (*by_name.mutable_labels())["suite"] = "grpc";
  v1::ListJobsResponse evens;
  ASSERT_TRUE(stub().ListJobs(call_context().get(), by_name, &evens).ok());
  EXPECT_EQ(evens.jobs_size(), 3);
  for (const v1::Job& job : evens.jobs()) EXPECT_EQ(job.spec().name(), "even");

  v1::ListJobsRequest bad;
  bad.set_page_token("not-a-token");
  v1::ListJobsResponse ignored;
  const grpc::Status status = stub().ListJobs(call_context().get(), bad, &ignored);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("pageToken"), std::string::npos) << status.error_message();
  bad.clear_page_token();
  bad.set_page_size(5000);
  EXPECT_EQ(stub().ListJobs(call_context().get(), bad, &ignored).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  for (const std::string& id : tagged) wait_for_final_state(stub(), id);
}

}  // namespace
}  // namespace dacrt::server::testing::grpc_client
