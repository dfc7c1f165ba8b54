#include "server/core/proto_json.h"

#include <google/protobuf/util/json_util.h>

#include "server/core/api_error.h"

namespace dacrt::server {

std::string record_json(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  std::string text;
  const auto status = google::protobuf::util::MessageToJsonString(message, &text, options);
  if (!status.ok()) {
    throw ApiError(ErrorCode::internal, "cannot write a " + message.GetTypeName() + " record: " +
                                            std::string(status.message()));
  }
  return text;
}

bool parse_record_json(const std::string& text, google::protobuf::Message* message, std::string* error) {
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = true;
  const auto status = google::protobuf::util::JsonStringToMessage(text, message, options);
  if (!status.ok() && error) *error = std::string(status.message());
  return status.ok();
}

}  // namespace dacrt::server
