# The service's tests: in-process tests of the core (tests/server/core), and tests of the real dacrt-server
# binary over HTTP (tests/server/http) and gRPC (tests/server/grpc), started on free ports.
file(GLOB_RECURSE DACRT_SERVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dacrt_server_tests ${DACRT_SERVER_TEST_SOURCES}
  support/server_process.cpp
  support/test_archive.cpp
  support/test_gltf.cpp
)
target_include_directories(dacrt_server_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(dacrt_server_tests PRIVATE dacrt::service_http dacrt::service_grpc
  nlohmann_json::nlohmann_json LibArchive::LibArchive GTest::gtest GTest::gtest_main)
add_dependencies(dacrt_server_tests dacrt-server dacrt-render)
target_compile_definitions(dacrt_server_tests PRIVATE
  DACRT_SERVER_EXE="$<TARGET_FILE:dacrt-server>"
  DACRT_RENDER_EXE="$<TARGET_FILE:dacrt-render>"
  DACRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DACRT_SHARED_SCENES_DIR="${CMAKE_SOURCE_DIR}/../shared/scenes")
gtest_discover_tests(dacrt_server_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "server")

# The Docker runtime stage's package list covers what the binaries load (no Docker engine needed to check it).
add_test(NAME server.runtime_dependencies
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime_dependencies_test.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:dacrt-server> $<TARGET_FILE:dacrt-render>)
set_tests_properties(server.runtime_dependencies PROPERTIES LABELS "server")

# The README's service walk-through, run as written against a real server (skips without ../shared/scenes).
add_test(NAME server.readme_walkthrough
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_walkthrough_test.sh $<TARGET_FILE:dacrt-server>
          ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/../shared)
set_tests_properties(server.readme_walkthrough PROPERTIES LABELS "server" SKIP_RETURN_CODE 77)

# A short run of the memory soak (bench/soak, README "Memory soak"): 300 small jobs over HTTP and gRPC from 24
# clients, every one must succeed; it prints the server's resident memory. The growth limit here is loose (50 %
# after job 100): the 10 % check over 5,000 jobs is the full soak's, run by hand (minutes).
if(TARGET dacrt-server-soak)
  add_test(NAME server.memory_soak_short
    COMMAND $<TARGET_FILE:dacrt-server-soak> --jobs 300 --baseline-at 100 --report-every 100 --max-growth 0.5)
  set_tests_properties(server.memory_soak_short PROPERTIES LABELS "server" TIMEOUT 120)
endif()
