#include "server/core/upload_path.h"

#include "server/core/message_text.h"
#include "server/core/scene_upload_check.h"

namespace dacrt::server {

std::string upload_path_problem(const std::string& path) {
  if (path.empty()) return "is empty";
  if (path.size() > kMaxUploadPathBytes) {
    return "is longer than " + std::to_string(kMaxUploadPathBytes) + " bytes";
  }
  if (!is_valid_utf8(path)) return "is not valid UTF-8";
  if (path.find('\\') != std::string::npos) {
    return "contains a backslash (folders are separated by '/'; a backslash is not allowed in a name)";
  }
  if (path.front() == '/') return "is an absolute path (paths are relative to the upload's folder)";
  int depth = 0;
  size_t start = 0;
  while (true) {
    const size_t end = path.find('/', start);
    const std::string component = path.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (component.empty()) return "has an empty folder name (\"//\" or a trailing '/')";
    if (component == "." || component == "..") {
      return "contains '" + component + "' (every folder must be a plain name below the upload's folder)";
    }
    if (start == 0 && component.find(':') != std::string::npos) {
      return "starts with " + quoted_for_message(component) +
             ", a URL scheme or a drive letter (only relative paths inside the upload are allowed)";
    }
    if (!is_plain_file_name(component)) {
      return "has the component " + quoted_for_message(component) +
             ", which is not a plain name (1 to 255 bytes, no control characters, not starting with '.')";
    }
    if (end == std::string::npos) break;
    if (++depth > kMaxUploadPathDepth) {
      return "is more than " + std::to_string(kMaxUploadPathDepth) + " folders deep";
    }
    start = end + 1;
  }
  return {};
}

std::string upload_path_folder(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

std::string join_upload_path(const std::string& folder, const std::string& relative) {
  return folder.empty() ? relative : folder + "/" + relative;
}

}  // namespace dacrt::server
