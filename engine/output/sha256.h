#pragma once
// SHA-256 for the dacrt/sceneHash attribute (a user can check it with `sha256sum scene.glb`), through OpenSSL's
// EVP interface: hashing is what a well-kept library is for.

#include <cstddef>
#include <memory>
#include <string>

namespace dacrt::output {

class Sha256 {
 public:
  Sha256();  ///< throws std::runtime_error if OpenSSL cannot set up the digest
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, size_t size);
  /// The digest as 64 lowercase hex digits. The object must not be updated afterwards.
  std::string finish_hex();

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

/// The digest of a byte string in one call.
std::string sha256_hex(const void* data, size_t size);

}  // namespace dacrt::output
