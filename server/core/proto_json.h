#pragma once
// The records the core keeps on disk (job.json, scene.json) are the proto messages in their proto3 JSON mapping,
// the same text the HTTP API sends, so an operator can read them and a newer server can add fields.

#include <string>

#include <google/protobuf/message.h>

namespace dacrt::server {

/// Pretty-printed proto3 JSON (lowerCamelCase names, enums by name). ApiError(internal) if it cannot be written.
std::string record_json(const google::protobuf::Message& message);

/// Parses a record written by record_json (unknown fields are ignored: a newer server's record still reads).
/// Returns false, with the parser's reason in *error, for text that is not such a record.
bool parse_record_json(const std::string& text, google::protobuf::Message* message, std::string* error);

}  // namespace dacrt::server
