#pragma once
// Request and response bodies in the proto3 JSON mapping of proto/dacrt/v1/render.proto (google::protobuf::util),
// with the parser's failures turned into ApiError(invalid_argument) that names the field by its JSON path.

#include <string>

#include <google/protobuf/message.h>

namespace dacrt::server {

/// Parses a request body into `message`, strictly: malformed JSON, a root that is not an object, unknown fields,
/// a key given twice and a value of the wrong JSON type (a string where a bool goes, a number where a string goes)
/// are refused before protobuf's parser sees the text, which then refuses what is out of the field's range (an
/// int32 of 1e20, a seed of -1). Throws ApiError(invalid_argument) with the field's JSON path ("width",
/// "camera.pose.eye.x"), or no field for a syntax error.
void parse_json_message(const std::string& json, google::protobuf::Message* message);

/// The message as compact JSON (one line), lowerCamelCase names, fields at their default value included (a job's
/// state and progress are always there). Throws ApiError(internal) when protobuf refuses (it never should).
std::string to_json(const google::protobuf::Message& message);

/// Where protobuf's JSON parser names a field, its JSON path: "(camera.pose.eye) w: Cannot find field." gives
/// "camera.pose.eye.w", "(scene_id): invalid value 5 for type TYPE_STRING" gives "sceneId"; empty when it names
/// none. Exposed for tests.
std::string field_of_protobuf_json_error(const std::string& message);

}  // namespace dacrt::server
