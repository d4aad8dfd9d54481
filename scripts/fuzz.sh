#!/usr/bin/env bash
# Builds the fuzz targets (build-fuzz/: clang with ASan, UBSan and libFuzzer) and runs each from
# a copy of its seed corpus (fuzz/corpus/<target>/, and the inputs that once found a fault,
# fuzz/regressions/<target>/). Fails on the first crash, hang (an input that takes over 10 s),
# memory blow-up (over 2 GB) or sanitizer report; the input that did it is left in
# build-fuzz/findings/. Prints each target's executions per second and the coverage it reached.
#
#   fuzz.sh [SECONDS]   explores: a random seed, SECONDS per target (default 30), and the corpus
#                       it grows is kept in build-fuzz/corpus/ for the next run.
#   fuzz.sh --ci        the check CI runs: every seed and regression input once, then RUNS inputs
#                       (default 500) from seed 1, into a fresh corpus. The same commit gives the
#                       same inputs on every machine, so a red CI is a fault in the change, not the
#                       luck of a random seed; new faults are what the exploring runs are for.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=explore seconds=30 runs=500
case "${1:-}" in
  --ci) mode=ci ;;
  '') ;;
  *) seconds=$1 ;;
esac
# -O1 with line tables, as the sanitizer build: what the sanitizers' authors recommend, and it
# compiles in about half the time of -O2 with full debug information.
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" -DCELKIT_FUZZ=ON > /dev/null
cmake --build build-fuzz --target fuzzers
mkdir -p build-fuzz/findings
for seeds in fuzz/corpus/*/; do
  name=$(basename "$seeds")
  corpus="build-fuzz/corpus/$name"
  if [ "$mode" = ci ]; then
    corpus="build-fuzz/ci-corpus/$name"
    rm -rf "$corpus"
    limit=(-seed=1 -runs="$runs")
  else
    limit=(-max_total_time="$seconds")
  fi
  mkdir -p "$corpus" && cp -n "$seeds"* "$corpus"/
  if [ -d "fuzz/regressions/$name" ]; then cp -n "fuzz/regressions/$name"/* "$corpus"/; fi
  log="build-fuzz/findings/$name.log"
  # The targets that decode images run without leak checks: OpenImageIO's PNG reader leaks on
  # corrupt files (fuzz/lsan.supp), and telling its leaks from celkit's takes whole stacks at
  # every allocation, which made them 5-10x slower. celkit's own code is leak-checked by the
  # others and by the ASan suite.
  case "$name" in image | labels | layer_partition) leaks=0 ;; *) leaks=1 ;; esac
  start=$SECONDS
  if ! ASAN_OPTIONS="detect_leaks=$leaks" LSAN_OPTIONS="suppressions=fuzz/lsan.supp" "build-fuzz/fuzz/fuzz_$name" "$corpus" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$name-" > "$log" 2>&1; then
    echo "fuzz: $name found a fault; its input and log are in build-fuzz/findings/"
    grep -E "ERROR|SUMMARY|what\(\)" "$log" | head -5
    exit 1
  fi
  took=$((SECONDS - start > 0 ? SECONDS - start : 1))
  executed=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$')
  cov=$(grep -oE 'DONE +cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 | sed 's/DONE *//')
  echo "fuzz: $name: $executed runs in ${took} s ($((executed / took)) per second), $cov, no fault"
done
