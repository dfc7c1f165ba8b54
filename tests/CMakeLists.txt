# One GoogleTest binary; tests/ mirrors engine/ (tests/dacrt/... checks engine/dacrt/...).
# Files named *_test.cpp are picked up by the glob below.
file(GLOB_RECURSE DACRT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER DACRT_TEST_SOURCES EXCLUDE REGEX "/tests/server/")
# tests/bench checks dacrt-bench's rules (bench/, the dacrt::bench library); without the bench there is nothing to test.
if(NOT TARGET dacrt::bench)
  list(FILTER DACRT_TEST_SOURCES EXCLUDE REGEX "/tests/bench/")
endif()
add_executable(dacrt_tests ${DACRT_TEST_SOURCES}
  support/test_scenes.cpp
)
target_include_directories(dacrt_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dacrt_tests PRIVATE dacrt::engine nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
if(TARGET dacrt::bench)
  target_link_libraries(dacrt_tests PRIVATE dacrt::bench)
endif()
# Real scanned scenes live in ../shared/scenes beside the clone; tests that need them skip when it is absent.
target_compile_definitions(dacrt_tests PRIVATE
  DACRT_SHARED_SCENES_DIR="${CMAKE_SOURCE_DIR}/../shared/scenes")
include(GoogleTest)
gtest_discover_tests(dacrt_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "engine")
# tests/cli runs the built program as a user would, and links its library for the in-process checks.
target_link_libraries(dacrt_tests PRIVATE dacrt::render dacrt::cli dacrt::command_line)
# The skinning tests evaluate the glTF formula on the files themselves, through tinygltf's model.
target_link_libraries(dacrt_tests PRIVATE TinyGLTF::TinyGLTF)
# The GIF tests read every frame of an animation back, which image_io.h (first image only) does not.
target_link_libraries(dacrt_tests PRIVATE OpenImageIO::OpenImageIO)
add_dependencies(dacrt_tests dacrt-render dacrt-merge)
target_compile_definitions(dacrt_tests PRIVATE
  DACRT_RENDER_EXE="$<TARGET_FILE:dacrt-render>"
  DACRT_MERGE_EXE="$<TARGET_FILE:dacrt-merge>"
  DACRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DACRT_PROJECT_VERSION="${PROJECT_VERSION}")

# The service's tests are a binary of their own (tests/server/), so the engine suite builds without gRPC code.
add_subdirectory(server)

# install() rules: the programs installed into a temporary prefix, and the installed dacrt-render run from there
# (it needs every program built: run it after a full build).
set(DACRT_INSTALLED_PROGRAMS dacrt-render dacrt-merge dacrt-server)
if(TARGET dacrt-bench)
  list(APPEND DACRT_INSTALLED_PROGRAMS dacrt-bench)
endif()
add_test(NAME install.installed_programs_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_programs_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
          ${PROJECT_VERSION} ${DACRT_INSTALLED_PROGRAMS})
set_tests_properties(install.installed_programs_run PROPERTIES LABELS "install")

# scripts/seed_table.py (the README's measured tables): its table logic, with the standard library's Python.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME SeedTableScript COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/seed_table_test.py)
  set_tests_properties(SeedTableScript PROPERTIES LABELS "scripts")
  # scripts/dynamic_crossover.py (the README's dynamic-scene section): its table and splicing, likewise.
  add_test(NAME DynamicCrossoverScript
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/dynamic_crossover_test.py)
  set_tests_properties(DynamicCrossoverScript PROPERTIES LABELS "scripts")
endif()
