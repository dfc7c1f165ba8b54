# What a finished render writes, shared by dacrt-render (cli/) and dacrt-server (server/core): the EXR with its
# dacrt/* metadata, the scene hash that names the scene in it (SHA-256 through OpenSSL's libcrypto) and atomic
# text files. A library of its own so that the server does not depend on the command-line program.
add_library(dacrt_output STATIC
  job_hash.cpp
  render_merge.cpp
  render_output.cpp
  scene_hash.cpp
  sha256.cpp
  statistics_merge.cpp
)
target_link_libraries(dacrt_output PUBLIC dacrt::render PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_compile_definitions(dacrt_output PRIVATE DACRT_VERSION="${PROJECT_VERSION}")
add_library(dacrt::output ALIAS dacrt_output)
