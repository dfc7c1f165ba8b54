#include "server/http/proto_json.h"

#include <cmath>
#include <map>
#include <set>
#include <vector>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/util/json_util.h>
#include <nlohmann/json.hpp>

#include "server/core/api_error.h"

namespace dacrt::server {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using Json = nlohmann::json;

std::string join_path(const std::string& path, const std::string& name) {
  if (name.empty()) return path;
  return path.empty() ? name : path + "." + name;
}

[[noreturn]] void refuse(const std::string& field, const std::string& what) {
  throw ApiError(ErrorCode::invalid_argument, (field.empty() ? std::string() : field + ": ") + what, field);
}

/// proto field names are snake_case; the JSON mapping (and our error fields) use lowerCamelCase.
std::string snake_to_lower_camel(const std::string& name) {
  std::string camel;
  bool upper_next = false;
  for (const char c : name) {
    if (c == '_') {
      upper_next = true;
    } else {
      camel += upper_next ? char(std::toupper(static_cast<unsigned char>(c))) : c;
      upper_next = false;
    }
  }
  return camel;
}

std::string camel_path(const std::string& dotted) {
  std::string path;
  size_t start = 0;
  while (start <= dotted.size()) {
    size_t dot = dotted.find('.', start);
    if (dot == std::string::npos) dot = dotted.size();
    path = join_path(path, snake_to_lower_camel(dotted.substr(start, dot - start)));
    start = dot + 1;
  }
  return path;
}

void check_object(const Json& value, const Descriptor* type, const std::string& path);

/// The field a JSON key names: its JSON name (lowerCamelCase) or, as the mapping also accepts, its proto name.
const FieldDescriptor* field_by_json_key(const Descriptor* type, const std::string& key) {
  for (int i = 0; i < type->field_count(); ++i) {
    if (type->field(i)->json_name() == key) return type->field(i);
  }
  return type->FindFieldByName(key);
}

void check_value(const Json& value, const FieldDescriptor* field, const std::string& path) {
  switch (field->cpp_type()) {
    case FieldDescriptor::CPPTYPE_MESSAGE:
      check_object(value, field->message_type(), path);
      return;
    case FieldDescriptor::CPPTYPE_BOOL:
      // protobuf would take "yes" or "1" for a bool; the proto3 mapping says true or false.
      if (!value.is_boolean()) refuse(path, "expected true or false, got " + std::string(value.type_name()));
      return;
    case FieldDescriptor::CPPTYPE_STRING:
      if (!value.is_string()) refuse(path, "expected a string, got " + std::string(value.type_name()));
      return;
    case FieldDescriptor::CPPTYPE_ENUM:
      if (!value.is_string() && !value.is_number_integer()) {
        refuse(path, "expected an enum name, got " + std::string(value.type_name()));
      }
      return;
    case FieldDescriptor::CPPTYPE_UINT64:
      // As a string (64-bit integers are strings in the mapping): plain decimal digits, as openapi.yaml's UInt64
      // pattern says; protobuf alone would also take "007" or "+7". Protobuf checks the range.
      if (value.is_string()) {
        const std::string& text = value.get_ref<const std::string&>();
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || (text.size() > 1 && text[0] == '0')) {
          refuse(path, "expected a decimal number without sign or leading zeros");
        }
        return;
      }
      // A JSON number with an integral value is a whole number whatever its spelling (29.0, 2.9e1), as JSON
      // Schema counts it, and as protobuf's parser reads it.
      if (value.is_number_float()) {
        const double number = value.get<double>();
        if (std::isfinite(number) && number == std::floor(number)) return;
      }
      if (!value.is_number_unsigned() && !value.is_number_integer()) {
        refuse(path, "expected a whole number, got " + std::string(value.type_name()));
      }
      return;
    default:
      // Numbers: the mapping allows them as JSON numbers or as strings ("123", "NaN"); protobuf checks the range.
      if (!value.is_number() && !value.is_string()) {
        refuse(path, "expected a number, got " + std::string(value.type_name()));
      }
      return;
  }
}

void check_object(const Json& value, const Descriptor* type, const std::string& path) {
  if (!value.is_object()) {
    refuse(path, "expected a JSON object (" + type->name() + "), got " + std::string(value.type_name()));
  }
  // The member already given of each oneof (Camera's index or pose), so that a second is refused in our words.
  std::map<const google::protobuf::OneofDescriptor*, const FieldDescriptor*> oneof_members;
  for (const auto& [key, member] : value.items()) {
    const FieldDescriptor* field = field_by_json_key(type, key);
    if (!field) refuse(join_path(path, key), "unknown field of " + type->name());
    const std::string field_path = join_path(path, field->json_name());
    // proto3's mapping reads null as "the default"; the API documents no field as nullable, so it says so.
    if (member.is_null()) refuse(field_path, "null is not allowed; leave the field out for its default");
    if (const google::protobuf::OneofDescriptor* oneof = field->real_containing_oneof()) {
      const auto [other, first] = oneof_members.emplace(oneof, field);
      if (!first) {
        refuse(path, "give " + other->second->json_name() + " or " + field->json_name() + ", not both");
      }
    }
    if (field->is_map()) {
      // An object of string keys; its values are checked as the map's value field.
      if (!member.is_object()) refuse(field_path, "expected a JSON object, got " + std::string(member.type_name()));
      const FieldDescriptor* map_value = field->message_type()->map_value();
      for (const auto& map_member : member) {
        // The path stops at the map: a key is the client's text, named by check_labels once it is checked.
        if (map_member.is_null()) refuse(field_path, "null is not allowed as a value");
        check_value(map_member, map_value, field_path);
      }
      continue;
    }
    if (field->is_repeated()) {
      if (!member.is_array()) refuse(field_path, "expected an array, got " + std::string(member.type_name()));
      for (size_t i = 0; i < member.size(); ++i) check_value(member[i], field, field_path + "[" + std::to_string(i) + "]");
    } else {
      check_value(member, field, field_path);
    }
  }
}

/// Parses with a callback that refuses a key given twice in one object (nlohmann would keep the last silently).
Json parse_strict(const std::string& text) {
  struct Frame {
    std::set<std::string> keys;
    std::string key;
  };
  std::vector<Frame> objects;
  std::string duplicate;
  const auto callback = [&](int /*depth*/, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) {
      objects.emplace_back();
    } else if (event == Json::parse_event_t::object_end) {
      if (!objects.empty()) objects.pop_back();
    } else if (event == Json::parse_event_t::key && !objects.empty()) {
      Frame& frame = objects.back();
      frame.key = parsed.get<std::string>();
      if (!frame.keys.insert(frame.key).second && duplicate.empty()) {
        for (const Frame& f : objects) duplicate = join_path(duplicate, f.key);
      }
    }
    return true;
  };
  Json root;
  try {
    root = Json::parse(text, callback);
  } catch (const Json::exception& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 12: ..."
    std::string what = e.what();
    if (const size_t bracket = what.find("] "); what.starts_with("[json.exception") && bracket != std::string::npos) {
      what = what.substr(bracket + 2);
    }
    refuse("", "malformed JSON body: " + what);
  }
  if (!duplicate.empty()) refuse(duplicate, "given more than once");
  return root;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

/// "invalid value 1e+20 for type TYPE_INT32" reads better as "... for type int32".
std::string readable_protobuf_detail(std::string detail) {
  if (const size_t type = detail.find("TYPE_"); type != std::string::npos) {
    std::string name = detail.substr(type + 5);
    for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
    detail = detail.substr(0, type) + name;
  }
  return detail;
}

}  // namespace

std::string field_of_protobuf_json_error(const std::string& message) {
  const std::string line = first_line(message);
  std::string scope;  // "(camera.pose.eye)" names the object the error is in
  std::string rest = line;
  if (line.starts_with("(")) {
    const size_t close = line.find(')');
    if (close == std::string::npos) return {};
    scope = line.substr(1, close - 1);
    rest = line.substr(close + 1);
  }
  // After the scope: ": detail" (the scope is the field) or " name: detail" (a member of the scope).
  if (rest.starts_with(" ")) rest = rest.substr(1);
  std::string member;
  if (!rest.starts_with(":")) {
    const size_t colon = rest.find(": ");
    if (colon != std::string::npos && rest.find(' ') >= colon) member = rest.substr(0, colon);
  }
  return camel_path(join_path(scope, member));
}

void parse_json_message(const std::string& json, google::protobuf::Message* message) {
  const Json root = parse_strict(json);
  check_object(root, message->GetDescriptor(), "");
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(json, message, options);
  if (status.ok()) return;
  const std::string text = std::string(status.message());
  const std::string field = field_of_protobuf_json_error(text);
  std::string detail = first_line(text);
  if (!field.empty()) {
    // Drop protobuf's own "(path): " or "name: " prefix: ours names the field in its JSON spelling.
    const size_t colon = detail.find(": ");
    if (colon != std::string::npos) detail = detail.substr(colon + 2);
  }
  refuse(field, readable_protobuf_detail(detail));
}

std::string to_json(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = false;
  std::string out;
  const auto status = google::protobuf::util::MessageToJsonString(message, &out, options);
  if (!status.ok()) {
    throw ApiError(ErrorCode::internal, "cannot print " + message.GetTypeName() + " as JSON: " +
                                            std::string(status.message()));
  }
  return out;
}

}  // namespace dacrt::server
