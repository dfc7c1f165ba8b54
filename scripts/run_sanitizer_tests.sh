#!/usr/bin/env bash
# Every test once more in a Debug build with AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/):
# a memory error, a leak or undefined behaviour anywhere, in the test binaries or in the dacrt-server and
# dacrt-render processes they start, aborts that process and fails its test. Installs what is missing first.
# Extra arguments go to ctest. Takes about 35 min on 2 cores (build ~20, tests ~15).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
# -O1 keeps the ~700K-ray brute-force comparisons within ctest's timeout; -fno-sanitize-recover makes UBSan
# findings fatal instead of printed.
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS=$flags" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
cmake --build build-asan --parallel "$(nproc)"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Leaks inside third-party libraries, each with its reason (none of ours may be listed).
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan_suppressions.txt:print_suppressions=0"
# server.runtime_dependencies checks that a Release dacrt-server needs only the runtime image's packages; a
# sanitized binary also loads libasan and libubsan, which no runtime image has, so that one test is left out.
ctest --test-dir build-asan --parallel "$(nproc)" --timeout 1800 --output-on-failure \
  -E '^server\.runtime_dependencies$' "$@"
