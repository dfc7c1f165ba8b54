#include "image/atomic_file_write.h"

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <system_error>

#include "image/image.h"

namespace dacrt {
namespace {

std::string temporary_path_for(const std::string& path) {
  // Unique across processes (the random seed) and across threads of one process (the counter). This is the one
  // place where nondeterminism is wanted: it never touches pixel values.
  static const uint64_t process_salt = (uint64_t(std::random_device{}()) << 32) ^ std::random_device{}();
  static std::atomic<uint64_t> counter{0};
  uint64_t x = process_salt + 0x9E3779B97F4A7C15ull * (counter.fetch_add(1) + 1);
  // splitmix64 finaliser: consecutive counters give unrelated-looking names.
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(x));
  return path + ".tmp-" + hex;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(const std::string& temporary)>& write) {
  const std::string temporary = temporary_path_for(path);
  auto discard = [&temporary] {
    std::error_code ignored;  // the file may never have been created
    std::filesystem::remove(temporary, ignored);
  };
  try {
    write(temporary);
  } catch (...) {
    discard();
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    discard();
    throw ImageError("cannot write '" + path + "': renaming the temporary file '" + temporary +
                     "' failed: " + error.message());
  }
}

}  // namespace dacrt
