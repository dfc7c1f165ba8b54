cmake_minimum_required(VERSION 3.25)
project(dacrt VERSION 0.1.0 LANGUAGES CXX)

# Divide-and-conquer ray tracing (DACRT): engine, benchmark and tests.
# Every dependency comes from Debian 12 packages through find_package; scripts/install_dependencies.sh installs
# them.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# `cmake --install build --prefix P` puts the three programs in P/bin (each directory's install() rules). They
# are linked against the project's static libraries, so the Debian packages they link are all they need at run
# time (the Docker runtime stage's list); the service serves no files from disk.
include(GNUInstallDirs)

option(DACRT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DACRT_BUILD_BENCH "Build dacrt-bench" ON)
# The default build runs on any x86-64 machine: the hot kernels are compiled once per ISA and picked at run time
# (engine/simd/isa.h). Turning this off leaves only the portable scalar kernels.
option(DACRT_ENABLE_ISA_DISPATCH "Compile AVX2 and AVX-512 kernels and choose one at run time" ON)

find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(OpenSSL REQUIRED)
# The three programs' command lines (header-only; Debian's libcli11-dev ships CLI11Config.cmake).
find_package(CLI11 CONFIG REQUIRED)
# The service (server/, proto/): protobuf has no CMake package file in Debian, so CMake's FindProtobuf module
# finds it; gRPC ships gRPCConfig.cmake; cpp-httplib ships a pkg-config file.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# Scene uploads in a .zip or .tar(.gz): CMake's FindLibArchive module (Debian's libarchive-dev).
find_package(LibArchive REQUIRED)

# Bit-identical results across ISAs and between DACRT and the brute-force oracle need the same IEEE operations
# everywhere: no fused multiply-add contraction, no fast-math.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)

add_subdirectory(engine)
add_subdirectory(command_line)
add_subdirectory(cli)
add_subdirectory(proto)
add_subdirectory(server)
if(DACRT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DACRT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
