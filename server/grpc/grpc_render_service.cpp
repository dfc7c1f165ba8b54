#include "server/grpc/grpc_render_service.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>

#include "server/core/preview_render.h"
#include "server/grpc/grpc_call.h"
#include "server/grpc/scene_upload_assembler.h"

namespace dacrt::server {
namespace {

using namespace std::chrono_literals;

/// How long WatchJob waits for a change before it looks whether the client is still there: the delay after which
/// a cancelled watch gives its server thread back.
constexpr std::chrono::milliseconds kWatchPollInterval = 200ms;

/// Where a watch ends. CANCELLING is not final: the watch goes on to the CANCELLED that follows it.
bool is_final(v1::JobState state) {
  return state == v1::JOB_STATE_SUCCEEDED || state == v1::JOB_STATE_FAILED || state == v1::JOB_STATE_CANCELLED;
}

/// A stream whose client went away (cancelled, deadline, connection lost) ends with this; nobody reads it, but
/// the metrics count it.
grpc::Status client_gone() { return grpc::Status(grpc::StatusCode::CANCELLED, "the client cancelled the call"); }

std::string idempotency_key(const grpc::ServerContext& context) {
  const auto& metadata = context.client_metadata();
  const auto entry = metadata.find("idempotency-key");
  return entry == metadata.end() ? std::string() : std::string(entry->second.data(), entry->second.size());
}

/// Sends `total_bytes` in chunks of kImageChunkBytes, each filled by read(buffer, n); the first chunk says what
/// they are and how long. At least one chunk, even when empty.
template <class Read>
grpc::Status stream_chunks(const std::string& content_type, uint64_t total_bytes, Read read,
                           grpc::ServerContext& context, grpc::ServerWriter<v1::ImageChunk>& writer) {
  std::string buffer(GrpcRenderService::kImageChunkBytes, '\0');
  v1::ImageChunk chunk;
  chunk.set_content_type(content_type);
  chunk.set_total_bytes(total_bytes);
  uint64_t sent_bytes = 0;
  do {
    if (context.IsCancelled()) return client_gone();
    const uint64_t wanted = std::min<uint64_t>(buffer.size(), total_bytes - sent_bytes);
    read(buffer.data(), wanted);
    chunk.set_data(buffer.data(), wanted);
    if (!writer.Write(chunk)) return client_gone();
    chunk.Clear();
    sent_bytes += wanted;
  } while (sent_bytes < total_bytes);
  return grpc::Status::OK;
}

/// Sends an output file as it is on disk.
grpc::Status stream_file(const OutputFile& output, grpc::ServerContext& context,
                         grpc::ServerWriter<v1::ImageChunk>& writer) {
  const std::string name = output.path.filename().string();  // not the server's folders, in messages
  std::ifstream file(output.path, std::ios::binary | std::ios::ate);
  if (!file) throw ApiError(ErrorCode::internal, "cannot open the job's output " + name);
  // The size of the file opened (outputs are replaced by rename, so this one stays whole while it is read).
  const uint64_t total_bytes = static_cast<uint64_t>(file.tellg());
  file.seekg(0);
  const auto read = [&](char* into, uint64_t wanted) {
    file.read(into, static_cast<std::streamsize>(wanted));
    if (static_cast<uint64_t>(file.gcount()) != wanted) {
      throw ApiError(ErrorCode::internal, "cannot read the job's output " + name);
    }
  };
  return stream_chunks(output.content_type, total_bytes, read, context, writer);
}

/// Sends bytes made for this call (a preview made again).
grpc::Status stream_bytes(const std::string& bytes, const std::string& content_type, grpc::ServerContext& context,
                          grpc::ServerWriter<v1::ImageChunk>& writer) {
  uint64_t at = 0;
  const auto read = [&](char* into, uint64_t wanted) {
    std::copy_n(bytes.data() + at, wanted, into);
    at += wanted;
  };
  return stream_chunks(content_type, bytes.size(), read, context, writer);
}

}  // namespace

grpc::Status GrpcRenderService::UploadScene(grpc::ServerContext* context, grpc::ServerReader<v1::SceneChunk>* reader,
                                            v1::Scene* response) {
  return answer_call(backend_, token_, *context, [&] {
    SceneUploadAssembler assembler(backend_.config().limits.max_upload_bytes,
                                   backend_.config().limits.max_upload_files);
    v1::SceneChunk chunk;
    while (reader->Read(&chunk)) assembler.add(chunk);  // throws, ending the call, once over the limit
    // Read() also ends when the call dies mid-stream (the client cancelled, or sent a message over the receive
    // limit): store nothing then. gRPC may mark the call cancelled a moment after Read() returns, so a partial
    // upload can still get through here; it is then stored only if the files that did arrive form a complete
    // scene on their own, under their own content hash, which a retry of the whole upload leaves as it is.
    if (context->IsCancelled()) return client_gone();
    const std::string name = assembler.scene_name();
    *response = backend_.upload_scene(assembler.take_files(), name).scene;
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::GetScene(grpc::ServerContext* context, const v1::GetSceneRequest* request,
                                         v1::Scene* response) {
  return answer_call(backend_, token_, *context, [&] {
    *response = backend_.get_scene(request->id());
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::ListScenes(grpc::ServerContext* context, const v1::ListScenesRequest*,
                                           v1::ListScenesResponse* response) {
  return answer_call(backend_, token_, *context, [&] {
    for (v1::Scene& scene : backend_.list_scenes()) *response->add_scenes() = std::move(scene);
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::DeleteScene(grpc::ServerContext* context, const v1::DeleteSceneRequest* request,
                                            v1::DeleteSceneResponse*) {
  return answer_call(backend_, token_, *context, [&] {
    backend_.delete_scene(request->id());
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::SubmitJob(grpc::ServerContext* context, const v1::SubmitJobRequest* request,
                                          v1::Job* response) {
  return answer_call(backend_, token_, *context, [&] {
    *response = backend_.submit_job(request->job(), idempotency_key(*context)).job;
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::GetJob(grpc::ServerContext* context, const v1::GetJobRequest* request,
                                       v1::Job* response) {
  return answer_call(backend_, token_, *context, [&] {
    *response = backend_.get_job(request->id());
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::WatchJob(grpc::ServerContext* context, const v1::WatchJobRequest* request,
                                         grpc::ServerWriter<v1::Job>* writer) {
  return answer_call(backend_, token_, *context, [&] {
    // Seen version 0 and no wait: the job as it is now, whatever its version.
    JobSnapshot snapshot = backend_.wait_for_change(request->id(), 0, 0ms);
    if (!writer->Write(snapshot.job)) return client_gone();
    while (!is_final(snapshot.job.state())) {
      if (context->IsCancelled()) return client_gone();
      JobSnapshot next = backend_.wait_for_change(request->id(), snapshot.version, kWatchPollInterval);
      if (next.version == snapshot.version) continue;  // timed out without a change
      snapshot = std::move(next);
      if (!writer->Write(snapshot.job)) return client_gone();
    }
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::CancelJob(grpc::ServerContext* context, const v1::CancelJobRequest* request,
                                          v1::Job* response) {
  return answer_call(backend_, token_, *context, [&] {
    *response = backend_.cancel_job(request->id());
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::DeleteJob(grpc::ServerContext* context, const v1::DeleteJobRequest* request,
                                          v1::DeleteJobResponse*) {
  return answer_call(backend_, token_, *context, [&] {
    backend_.delete_job(request->id());
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::RequeueJob(grpc::ServerContext* context, const v1::RequeueJobRequest* request,
                                           v1::Job* response) {
  return answer_call(backend_, token_, *context, [&] {
    *response = backend_.requeue_job(request->id());
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::ListJobs(grpc::ServerContext* context, const v1::ListJobsRequest* request,
                                         v1::ListJobsResponse* response) {
  return answer_call(backend_, token_, *context, [&] {
    *response = backend_.list_job_page(*request);
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::GetImage(grpc::ServerContext* context, const v1::GetImageRequest* request,
                                         grpc::ServerWriter<v1::ImageChunk>* writer) {
  return answer_call(backend_, token_, *context, [&] {
    // A frame's files (GetImageRequest.frame), or the job's own.
    const auto locate = [&](v1::OutputKind kind) {
      return request->has_frame() ? backend_.frame_output_file(request->job_id(), request->frame(), kind)
                                  : backend_.output_file(request->job_id(), kind);
    };
    if (!request->view().empty() || request->has_exposure() || !request->layer().empty()) {
      if (request->kind() != v1::OUTPUT_KIND_PREVIEW_PNG) {
        throw ApiError(ErrorCode::invalid_argument, "view, exposure and layer are for kind OUTPUT_KIND_PREVIEW_PNG only",
                       !request->view().empty() ? "view" : request->has_exposure() ? "exposure" : "layer");
      }
      const OutputFile exr = locate(v1::OUTPUT_KIND_EXR);
      return stream_bytes(preview_png_of(exr, request->view(), request->exposure(), request->layer()), "image/png",
                          *context, *writer);
    }
    return stream_file(locate(request->kind()), *context, *writer);
  });
}

grpc::Status GrpcRenderService::GetStatistics(grpc::ServerContext* context, const v1::GetStatisticsRequest* request,
                                              v1::Statistics* response) {
  return answer_call(backend_, token_, *context, [&] {
    *response = request->has_frame() ? backend_.frame_statistics(request->job_id(), request->frame())
                                     : backend_.statistics(request->job_id());
    return grpc::Status::OK;
  });
}

grpc::Status GrpcRenderService::ListMethods(grpc::ServerContext* context, const v1::ListMethodsRequest*,
                                            v1::ListMethodsResponse* response) {
  return answer_call(backend_, token_, *context, [&] {
    *response = backend_.methods();
    return grpc::Status::OK;
  });
}

}  // namespace dacrt::server
