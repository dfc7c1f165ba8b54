#pragma once
// Writing a file so that readers see either the old file or the complete new one, never a partial write (a
// render killed mid-write, or a server reading the EXR while the CLI writes it).

#include <functional>
#include <string>

namespace dacrt {

/// Calls `write(temporary)` with a fresh name "<path>.tmp-<random hex>" in the same folder, then renames it over
/// `path`: rename(2) is atomic within one file system, and the same folder is on the same one. If `write` throws
/// or the rename fails, the temporary file is removed and the exception (an ImageError for a failed rename)
/// propagates.
void write_file_atomically(const std::string& path, const std::function<void(const std::string& temporary)>& write);

}  // namespace dacrt
