# dacrt-server-soak: the service's memory soak (README, "The render service"). Not run by CTest: 5,000 jobs take
# minutes. It drives a real dacrt-server over HTTP (cpp-httplib) and gRPC (the generated stubs).
add_executable(dacrt-server-soak server_soak.cpp)
target_link_libraries(dacrt-server-soak PRIVATE dacrt::proto PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
add_dependencies(dacrt-server-soak dacrt-server)
target_compile_definitions(dacrt-server-soak PRIVATE
  DACRT_SERVER_EXE="$<TARGET_FILE:dacrt-server>"
  DACRT_SHARED_SCENES_DIR="${CMAKE_SOURCE_DIR}/../shared/scenes")
