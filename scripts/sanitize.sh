#!/usr/bin/env bash
# Builds build-asan/ (clang with AddressSanitizer and UndefinedBehaviorSanitizer, -O1 with line
# tables) and runs the ctest suite in it; a sanitizer report fails the test that made it.
#
#   sanitize.sh        the whole suite
#   sanitize.sh --ci   the check CI runs: the suite without the slow tests that
#                      tests/sanitizer-skip.txt lists (and says why)
#
# -O1 is what the sanitizers' authors recommend for speed with usable reports; it also compiles
# in half the time of -O2 with full debug information.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" -DCELKIT_SANITIZE=ON -DCELKIT_BUILD_BENCH=OFF > /dev/null
cmake --build build-asan -j"$(nproc)"
skip=()
if [ "${1:-}" = --ci ]; then
  slow=$(grep -v -e '^#' -e '^$' tests/sanitizer-skip.txt | paste -sd'|')
  echo "sanitize: leaving out $(ctest --test-dir build-asan -N -R "$slow" | grep -c 'Test *#') slow tests (tests/sanitizer-skip.txt)"
  skip=(-E "$slow")
fi
# One test more than cores: several wait on the processes they start.
UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build-asan --output-on-failure -j"$(($(nproc) + 1))" "${skip[@]}"
