// The proto3 JSON mapping of request bodies: what parses, and which field each refusal names.
#include <cmath>

#include <gtest/gtest.h>

#include "dacrt/v1/render.pb.h"
#include "server/core/api_error.h"
#include "server/http/proto_json.h"

namespace dacrt::server {
namespace {

/// The field of the ApiError that parsing `json` into a RenderJob throws; "<parsed>" when it parses.
std::string refused_field(const std::string& json) {
  v1::RenderJob job;
  try {
    parse_json_message(json, &job);
  } catch (const ApiError& error) {
    EXPECT_EQ(error.code(), ErrorCode::invalid_argument);
    EXPECT_FALSE(std::string(error.what()).empty());
    return error.field();
  }
  return "<parsed>";
}

TEST(ProtoJson, ParsesTheMappingWithBothNameSpellings) {
  v1::RenderJob job;
  parse_json_message(R"({"sceneId":"cornell","width":"32","seed":"18446744073709551615","aovs":true,
                         "camera":{"pose":{"fov_y_degrees":30}},"environment":{"radiance":{"x":"NaN"}}})", &job);
  EXPECT_EQ(job.scene_id(), "cornell");
  EXPECT_EQ(job.width(), 32);  // int32 as a string is allowed
  EXPECT_EQ(job.seed(), 18446744073709551615ull);
  EXPECT_TRUE(job.aovs());
  EXPECT_EQ(job.camera().pose().fov_y_degrees(), 30);
  EXPECT_TRUE(std::isnan(job.environment().radiance().x()));  // the core refuses it, with the field
  // A whole number spelled with a fraction or an exponent is a whole number (JSON Schema counts it as an
  // integer; schemathesis sends them), for 64-bit fields as for 32-bit ones.
  v1::RenderJob spelled;
  parse_json_message(R"({"seed":29.0,"width":2.4e1})", &spelled);
  EXPECT_EQ(spelled.seed(), 29u);
  EXPECT_EQ(spelled.width(), 24);
  v1::RenderJob snake;
  parse_json_message(R"({"scene_id":"x","client_token":"t"})", &snake);
  EXPECT_EQ(snake.scene_id(), "x");
  EXPECT_EQ(snake.client_token(), "t");
}

TEST(ProtoJson, RefusalsNameTheFieldByItsJsonPath) {
  EXPECT_EQ(refused_field(R"({"width":"abc"})"), "width");
  EXPECT_EQ(refused_field(R"({"width":1e20})"), "width");
  EXPECT_EQ(refused_field(R"({"scene_id":5})"), "sceneId");
  EXPECT_EQ(refused_field(R"({"seed":-1})"), "seed");
  EXPECT_EQ(refused_field(R"({"seed":29.5})"), "seed");
  EXPECT_EQ(refused_field(R"({"seed":1e30})"), "seed");
  EXPECT_EQ(refused_field(R"({"aovs":"yes"})"), "aovs");  // protobuf alone would take it as true
  EXPECT_EQ(refused_field(R"({"camera":{"pose":{"eye":{"w":1}}}})"), "camera.pose.eye.w");
  EXPECT_EQ(refused_field(R"({"camera":{"pose":{"eye":{"x":"q"}}}})"), "camera.pose.eye.x");
  EXPECT_EQ(refused_field(R"({"camera":{"index":1,"pose":{}}})"), "camera");  // a oneof set twice
  EXPECT_EQ(refused_field(R"({"camera":[]})"), "camera");
  EXPECT_EQ(refused_field(R"({"method":"a","method":"b"})"), "method");
  EXPECT_EQ(refused_field(R"({"foo":1})"), "foo");
  EXPECT_EQ(refused_field(R"({"sceneId":)"), "");
  EXPECT_EQ(refused_field(R"([])"), "");
  EXPECT_EQ(refused_field("{\"sceneId\":\"\xff\"}"), "");
}

TEST(ProtoJson, FieldOfProtobufMessages) {
  EXPECT_EQ(field_of_protobuf_json_error("(camera.pose.eye) w: Cannot find field."), "camera.pose.eye.w");
  EXPECT_EQ(field_of_protobuf_json_error("(scene_id): invalid value 5 for type TYPE_STRING"), "sceneId");
  EXPECT_EQ(field_of_protobuf_json_error("foo: Cannot find field."), "foo");
  EXPECT_EQ(field_of_protobuf_json_error("Unexpected end of string. Expected a value.\n\n^"), "");
  EXPECT_EQ(field_of_protobuf_json_error(": Root element must be a message."), "");
}

TEST(ProtoJson, PrintsDefaultsAndLowerCamelCase) {
  v1::Job job;
  job.set_id("abc");
  job.mutable_progress()->set_phase("queued");
  const std::string json = to_json(job);
  EXPECT_NE(json.find("\"state\":\"JOB_STATE_UNSPECIFIED\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"fraction\":0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"createdAt\":\"\""), std::string::npos) << json;
  EXPECT_EQ(json.find('\n'), std::string::npos);  // one line: an event stream's data field
}

}  // namespace
}  // namespace dacrt::server
