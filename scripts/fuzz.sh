#!/usr/bin/env bash
# Builds the fuzz targets (build-fuzz/: clang with ASan, UBSan and libFuzzer) and runs each for
# SECONDS (default 30) from a copy of its seed corpus (fuzz/corpus/<target>/, and the inputs that
# once found a fault, fuzz/regressions/<target>/). Fails on the first
# crash, hang (an input that takes over 10 s), memory blow-up (over 2 GB) or sanitizer report;
# the input that did it is left in build-fuzz/findings/. Prints each target's executions per
# second and the coverage it reached.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCELKIT_FUZZ=ON > /dev/null
cmake --build build-fuzz --target fuzzers
mkdir -p build-fuzz/findings
for seeds in fuzz/corpus/*/; do
  name=$(basename "$seeds")
  corpus="build-fuzz/corpus/$name"
  mkdir -p "$corpus" && cp -n "$seeds"* "$corpus"/
  # Inputs that once found a fault (fuzz/regressions/<target>/) are seeds too.
  if [ -d "fuzz/regressions/$name" ]; then cp -n "fuzz/regressions/$name"/* "$corpus"/; fi
  log="build-fuzz/findings/$name.log"
  # The targets that decode images run without leak checks: OpenImageIO's PNG reader leaks on
  # corrupt files (fuzz/lsan.supp), and telling its leaks from celkit's takes whole stacks at
  # every allocation, which made them 5-10x slower. celkit's own code is leak-checked by the
  # others and by the ASan suite.
  case "$name" in image | labels | layer_partition) leaks=0 ;; *) leaks=1 ;; esac
  if ! ASAN_OPTIONS="detect_leaks=$leaks" LSAN_OPTIONS="suppressions=fuzz/lsan.supp" "build-fuzz/fuzz/fuzz_$name" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$name-" > "$log" 2>&1; then
    echo "fuzz: $name found a fault; its input and log are in build-fuzz/findings/"
    grep -E "ERROR|SUMMARY|what\(\)" "$log" | head -5
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$')
  cov=$(grep -oE 'DONE +cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 | sed 's/DONE *//')
  echo "fuzz: $name: $runs runs in ${seconds} s ($((runs / seconds)) per second), $cov, no fault"
done
