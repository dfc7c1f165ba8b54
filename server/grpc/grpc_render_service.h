#pragma once
// RenderService (proto/dacrt/v1/render.proto) over a Backend: each RPC only translates the request into one core
// call and its answer or ApiError into the response or grpc::Status (route_guide's final service class; the
// logic lives in server/core). Every call goes through answer_call (grpc_call.h): token check, one catch, one
// count in the metrics.

#include <string>

#include "dacrt/v1/render.grpc.pb.h"
#include "server/core/backend.h"

namespace dacrt::server {

class GrpcRenderService final : public v1::RenderService::Service {
 public:
  /// `token` empty: no authentication. `backend` must outlive the service.
  GrpcRenderService(Backend& backend, std::string token) : backend_(backend), token_(std::move(token)) {}

  /// Chunks are collected (SceneUploadAssembler: refused with RESOURCE_EXHAUSTED as soon as the total passes
  /// limits.max_upload_bytes) and handed to Backend::upload_scene once the client has sent them all.
  grpc::Status UploadScene(grpc::ServerContext* context, grpc::ServerReader<v1::SceneChunk>* reader,
                           v1::Scene* response) override;
  grpc::Status GetScene(grpc::ServerContext* context, const v1::GetSceneRequest* request,
                        v1::Scene* response) override;
  grpc::Status ListScenes(grpc::ServerContext* context, const v1::ListScenesRequest* request,
                          v1::ListScenesResponse* response) override;
  grpc::Status DeleteScene(grpc::ServerContext* context, const v1::DeleteSceneRequest* request,
                           v1::DeleteSceneResponse* response) override;

  /// The metadata "idempotency-key", when present, plays the part of HTTP's Idempotency-Key header.
  grpc::Status SubmitJob(grpc::ServerContext* context, const v1::SubmitJobRequest* request,
                         v1::Job* response) override;
  grpc::Status GetJob(grpc::ServerContext* context, const v1::GetJobRequest* request, v1::Job* response) override;
  /// Sends the job at once and after every change (Backend::wait_for_change); ends OK after a final state, and
  /// CANCELLED soon after the client cancels or the server shuts down with a deadline.
  grpc::Status WatchJob(grpc::ServerContext* context, const v1::WatchJobRequest* request,
                        grpc::ServerWriter<v1::Job>* writer) override;
  grpc::Status CancelJob(grpc::ServerContext* context, const v1::CancelJobRequest* request,
                         v1::Job* response) override;
  grpc::Status DeleteJob(grpc::ServerContext* context, const v1::DeleteJobRequest* request,
                         v1::DeleteJobResponse* response) override;
  grpc::Status RequeueJob(grpc::ServerContext* context, const v1::RequeueJobRequest* request,
                          v1::Job* response) override;
  /// One page (Backend::list_job_page): filters, page_size, page_token; next_page_token empty on the last page.
  grpc::Status ListJobs(grpc::ServerContext* context, const v1::ListJobsRequest* request,
                        v1::ListJobsResponse* response) override;
  /// Streams the output file in chunks of kImageChunkBytes; the first carries content_type and total_bytes.
  grpc::Status GetImage(grpc::ServerContext* context, const v1::GetImageRequest* request,
                        grpc::ServerWriter<v1::ImageChunk>* writer) override;
  grpc::Status GetStatistics(grpc::ServerContext* context, const v1::GetStatisticsRequest* request,
                             v1::Statistics* response) override;

  grpc::Status ListMethods(grpc::ServerContext* context, const v1::ListMethodsRequest* request,
                           v1::ListMethodsResponse* response) override;

  /// GetImage's chunk size: well under the 4 MiB clients receive by default, large enough to keep the per-message
  /// overhead small.
  static constexpr size_t kImageChunkBytes = size_t(64) << 10;

 private:
  Backend& backend_;
  const std::string token_;
};

}  // namespace dacrt::server
