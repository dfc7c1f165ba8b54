#pragma once
// Text that goes from outside into error messages and records: a client's file names and URIs, the loader's
// messages (which quote bytes of the file that failed). Proto strings and JSON must be valid UTF-8, and a message
// must stay readable, so such text passes through here first.

#include <filesystem>
#include <string>

namespace dacrt::server {

/// Strict UTF-8 (no overlong forms, surrogates or code points above U+10FFFF), as protobuf requires of strings.
bool is_valid_utf8(const std::string& text);

/// `text` with every byte that is not part of valid UTF-8 replaced by '?'.
std::string as_valid_utf8(const std::string& text);

/// `text` safe to quote in a message: in single quotes, at most 120 characters, bytes outside printable ASCII
/// (and the quote and backslash) as \xNN.
std::string quoted_for_message(const std::string& text);

/// The loader names the files it read by their path; a client knows them by their names. `message` with the
/// stored scene's `folder` taken out (its files by their names, the folder itself "the upload"), as valid UTF-8
/// (the loader's messages may quote bytes of a broken file).
std::string without_folder(std::string message, const std::filesystem::path& folder);

}  // namespace dacrt::server
