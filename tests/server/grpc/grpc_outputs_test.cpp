// GetImage, GetStatistics and ListMethods against the real dacrt-server: the streamed outputs are byte for byte
// what the HTTP API serves for the same job, in 64 KiB chunks, and they decode.
#include <set>

#include <httplib.h>
#include <optional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/grpc/grpc_test_client.h"
#include "image/image_io.h"

namespace dacrt::server::testing::grpc_client {
namespace {

constexpr size_t kChunkBytes = size_t(64) << 10;

class GrpcOutputs : public SharedServerTest<GrpcOutputs> {
 public:
  static std::vector<std::string> server_args() { return {}; }

 protected:
  /// One succeeded job for the whole suite: 128x128 with AOVs, so that its EXR spans several chunks.
  const std::string& job_id() {
    static const std::string id = [&] {
      v1::SubmitJobRequest request;
      *request.mutable_job() = tiny_job();
      request.mutable_job()->set_width(128);
      request.mutable_job()->set_height(128);
      request.mutable_job()->set_aovs(true);
      v1::Job job;
      const grpc::Status status = stub().SubmitJob(call_context().get(), request, &job);
      EXPECT_TRUE(status.ok()) << status.error_message();
      const v1::Job done = wait_for_final_state(stub(), job.id());
      EXPECT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error();
      return job.id();
    }();
    return id;
  }

  std::string http_get(const std::string& path, std::string* content_type) {
    httplib::Client client("127.0.0.1", server().process.http_port());
    const httplib::Result result = client.Get(path.c_str());
    if (!result) {
      ADD_FAILURE() << "GET " << path << ": " << httplib::to_string(result.error());
      return {};
    }
    EXPECT_EQ(result->status, 200) << path << ": " << result->body;
    *content_type = result->get_header_value("Content-Type");
    return result->body;
  }

  /// GetImage of `kind` against GET /v1/jobs/{id}/`file`: the same bytes and content type, chunked as promised.
  std::string expect_same_as_http(v1::OutputKind kind, const std::string& file, const std::string& content_type) {
    std::string bytes;
    v1::ImageChunk first;
    std::vector<size_t> chunk_sizes;
    const grpc::Status status = read_output(stub(), job_id(), kind, &bytes, &first, &chunk_sizes);
    EXPECT_TRUE(status.ok()) << file << ": " << status.error_message();
    std::string http_type;
    const std::string http_bytes = http_get("/v1/jobs/" + job_id() + "/" + file, &http_type);
    EXPECT_FALSE(bytes.empty()) << file;
    EXPECT_TRUE(bytes == http_bytes) << file << ": " << bytes.size() << " bytes over gRPC, " << http_bytes.size()
                                     << " over HTTP";
    EXPECT_EQ(first.content_type(), content_type) << file;
    EXPECT_EQ(http_type.rfind(content_type, 0), 0u) << file << ": HTTP says " << http_type;
    EXPECT_EQ(first.total_bytes(), bytes.size()) << file;
    EXPECT_FALSE(chunk_sizes.empty());
    for (size_t i = 0; i + 1 < chunk_sizes.size(); ++i) EXPECT_EQ(chunk_sizes[i], kChunkBytes) << file << " chunk " << i;
    if (!chunk_sizes.empty()) {
      EXPECT_LE(chunk_sizes.back(), kChunkBytes);
    }
    return bytes;
  }
};

TEST_F(GrpcOutputs, ExrIsWhatHttpServesAndDecodesAtTheJobsSize) {
  const std::string exr = expect_same_as_http(v1::OUTPUT_KIND_EXR, "image.exr", "image/x-exr");
  EXPECT_GT(exr.size(), 2 * kChunkBytes);  // so the chunking above was exercised
  const ImageRGBA image = read_image_from_memory(exr.data(), exr.size(), "image.exr");
  EXPECT_EQ(image.width, 128);
  EXPECT_EQ(image.height, 128);
  EXPECT_EQ(count_nonfinite_pixels(image), 0u);

  std::string unspecified;
  ASSERT_TRUE(read_output(stub(), job_id(), v1::OUTPUT_KIND_UNSPECIFIED, &unspecified).ok());
  EXPECT_TRUE(unspecified == exr) << "kind UNSPECIFIED is the EXR";
}

TEST_F(GrpcOutputs, UnknownOutputKindIsAnInvalidArgument) {
  auto context = call_context();
  v1::GetImageRequest request;
  request.set_job_id(job_id());
  request.set_kind(static_cast<v1::OutputKind>(42));
  auto reader = stub().GetImage(context.get(), request);
  v1::ImageChunk chunk;
  EXPECT_FALSE(reader->Read(&chunk));
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(trailing_metadata(*context, "dacrt-error-field"), "kind");
}

TEST_F(GrpcOutputs, PreviewPngIsWhatHttpServesAndDecodes) {
  const std::string png = expect_same_as_http(v1::OUTPUT_KIND_PREVIEW_PNG, "preview.png", "image/png");
  const ImageRGBA image = read_image_from_memory(png.data(), png.size(), "preview.png");
  EXPECT_EQ(image.width, 128);
  EXPECT_EQ(image.height, 128);
}

TEST_F(GrpcOutputs, PreviewWithViewAndExposureIsWhatHttpServesForTheSameQuery) {
  const auto get_image = [&](v1::OutputKind kind, const std::string& view, std::optional<double> exposure,
                             std::string* bytes, std::string* field) {
    auto context = call_context();
    v1::GetImageRequest request;
    request.set_job_id(job_id());
    request.set_kind(kind);
    request.set_view(view);
    if (exposure) request.set_exposure(*exposure);
    auto reader = stub().GetImage(context.get(), request);
    v1::ImageChunk chunk;
    while (reader->Read(&chunk)) bytes->append(chunk.data());
    const grpc::Status status = reader->Finish();
    *field = trailing_metadata(*context, "dacrt-error-field");
    return status;
  };
  std::string png, field, http_type;
  ASSERT_TRUE(get_image(v1::OUTPUT_KIND_PREVIEW_PNG, "filmic", 1.5, &png, &field).ok()) << field;
  const std::string http_png = http_get("/v1/jobs/" + job_id() + "/preview.png?view=filmic&exposure=1.5", &http_type);
  EXPECT_TRUE(png == http_png) << png.size() << " bytes over gRPC, " << http_png.size() << " over HTTP";
  std::string stored;
  ASSERT_TRUE(get_image(v1::OUTPUT_KIND_PREVIEW_PNG, "", std::nullopt, &stored, &field).ok());
  EXPECT_FALSE(stored == png) << "filmic at +1.5 stops is another image than the stored preview";

  std::string ignored;
  EXPECT_EQ(get_image(v1::OUTPUT_KIND_EXR, "filmic", std::nullopt, &ignored, &field).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(field, "view");
  EXPECT_EQ(get_image(v1::OUTPUT_KIND_PREVIEW_PNG, "agx", std::nullopt, &ignored, &field).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(field, "view");
  EXPECT_EQ(get_image(v1::OUTPUT_KIND_PREVIEW_PNG, "", 65.0, &ignored, &field).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(field, "exposure");
}

TEST_F(GrpcOutputs, PreviewOfAnAovLayerIsWhatHttpServesForTheSameLayer) {
  for (const char* layer : {"albedo", "normal", "depth"}) {
    auto context = call_context();
    v1::GetImageRequest request;
    request.set_job_id(job_id());
    request.set_kind(v1::OUTPUT_KIND_PREVIEW_PNG);
    request.set_layer(layer);
    auto reader = stub().GetImage(context.get(), request);
    std::string png;
    for (v1::ImageChunk chunk; reader->Read(&chunk);) png.append(chunk.data());
    ASSERT_TRUE(reader->Finish().ok()) << layer;
    std::string http_type;
    const std::string http_png = http_get("/v1/jobs/" + job_id() + "/preview.png?layer=" + layer, &http_type);
    EXPECT_TRUE(png == http_png) << layer << ": " << png.size() << " bytes over gRPC, " << http_png.size();
  }
  auto context = call_context();
  v1::GetImageRequest request;
  request.set_job_id(job_id());
  request.set_kind(v1::OUTPUT_KIND_EXR);
  request.set_layer("normal");
  auto reader = stub().GetImage(context.get(), request);
  v1::ImageChunk chunk;
  EXPECT_FALSE(reader->Read(&chunk));
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(trailing_metadata(*context, "dacrt-error-field"), "layer");
}

TEST_F(GrpcOutputs, StatisticsFileIsWhatHttpServesAndGetStatisticsAgrees) {
  const std::string stats = expect_same_as_http(v1::OUTPUT_KIND_STATS_JSON, "stats.json", "application/json");
  const nlohmann::json file = nlohmann::json::parse(stats);
  ASSERT_TRUE(file.is_object());

  v1::GetStatisticsRequest request;
  request.set_job_id(job_id());
  v1::Statistics statistics;
  const grpc::Status status = stub().GetStatistics(call_context().get(), request, &statistics);
  ASSERT_TRUE(status.ok()) << status.error_message();
  const nlohmann::json report = nlohmann::json::parse(statistics.report_json());
  EXPECT_EQ(report, file);
  EXPECT_GT(statistics.rays(), 0u);
  EXPECT_GT(statistics.rays_per_second(), 0.0);
  EXPECT_EQ(statistics.nonfinite_pixels(), 0u);
  EXPECT_FALSE(statistics.effects().empty());

  v1::GetJobRequest get;
  get.set_id(job_id());
  v1::Job job;
  ASSERT_TRUE(stub().GetJob(call_context().get(), get, &job).ok());
  EXPECT_EQ(job.statistics().rays(), statistics.rays());
  EXPECT_TRUE(job.statistics().report_json().empty()) << "the report comes only with GetStatistics";
}

TEST_F(GrpcOutputs, ListMethodsNamesTheThreeMethodsWithTheirDefaults) {
  v1::ListMethodsResponse response;
  const grpc::Status status = stub().ListMethods(call_context().get(), {}, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  std::set<std::string> names;
  for (const v1::Method& method : response.methods()) {
    names.insert(method.name());
    EXPECT_FALSE(method.description().empty()) << method.name();
    std::map<std::string, std::string> defaults;
    for (const v1::MethodParameter& parameter : method.parameters())
      defaults[parameter.name()] = parameter.default_value();
    EXPECT_EQ(defaults["width"], "512") << method.name();
    EXPECT_EQ(defaults["height"], "512") << method.name();
    EXPECT_EQ(defaults["spp"], "16") << method.name();
    EXPECT_EQ(defaults["bounces"], "4") << method.name();
    EXPECT_EQ(defaults["method"], "ours") << method.name();
    EXPECT_EQ(defaults["seed"], "1") << method.name();
  }
  EXPECT_EQ(names, (std::set<std::string>{"afra", "ours", "embree"}));
}

}  // namespace
}  // namespace dacrt::server::testing::grpc_client
