#!/usr/bin/env bash
# the suite under the sanitizers (docs/reliability.md), run by CI after the test command; any report fails it:
#   1. every test again under AddressSanitizer and UndefinedBehaviorSanitizer (preset asan, optimised), leaks
#      checked, third-party drivers' leaks suppressed by library name (tests/lsan.supp);
#   2. the tests that run threads (sweeps over --jobs, killed and resumed; committees over --jobs) under
#      ThreadSanitizer (preset tsan);
#   3. each libFuzzer target (tests/fuzz, preset fuzz, clang) for BRIO_FUZZ_SECONDS (default 30) from a corpus of
#      the built-in files and brio's own outputs, then on every kept regression input (tests/fuzz/regressions).
# BRIO_SANITIZERS=asan,tsan,fuzz picks the stages.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
stages="${BRIO_SANITIZERS:-asan,tsan,fuzz}"
fuzz_seconds="${BRIO_FUZZ_SECONDS:-30}"
has() { [[ ",$stages," == *",$1,"* ]]; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1

if has asan; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j2
  # drivers and plugins stay loaded (dlclose does nothing), so that leaks inside them can be named by library;
  # Mesa's llvmpipe renders on the calling thread (LP_NUM_THREADS=0): its worker threads, still running at exit,
  # crashed LeakSanitizer's stop-the-world tracer ("Tracer caught signal 11") in one CI run of test_view_cli
  cc -shared -fPIC -O2 tests/keep_libraries_loaded.c -o build/asan/keep_libraries_loaded.so
  LD_PRELOAD="$root/build/asan/keep_libraries_loaded.so" ASAN_OPTIONS="$ASAN_OPTIONS:verify_asan_link_order=0" \
    LP_NUM_THREADS=0 ctest --preset asan -j2 -LE static
fi

if has tsan; then
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan -j2 --target brio_cli
  # ThreadSanitizer's shadow memory needs the classic address layout on kernels with large mmap randomisation
  setarch "$(uname -m)" -R ctest --preset tsan -R '^(test_sweep_cluster|test_train_resume|test_committee_threads)\.' \
    -E '^test_sweep_cluster\.mpi_'
fi

if has fuzz; then
  cmake --preset fuzz >/dev/null
  targets=(fuzz_maze fuzz_agent fuzz_parameters fuzz_records fuzz_trace)
  cmake --build --preset fuzz -j2 --target "${targets[@]}"
  corpus="$root/build/fuzz/corpus"
  rm -rf "$corpus"
  mkdir -p "$corpus"/{maze,agent,parameters,records,trace}
  cp libbrio/data/mazes/*.maze tests/data/*.maze "$corpus/maze/"
  # brio's own outputs as seeds: an agent, a checkpoint (each behind its reader's selector byte) and a trace
  brio=build/default/apps/brio
  [ -x "$brio" ] || { cmake --preset default >/dev/null && cmake --build --preset default -j2 --target brio_cli; }
  export BRIO_DATA_DIR="$root/libbrio/data"
  seeds="$(mktemp -d)"
  trap 'rm -rf "$seeds"' EXIT
  "$brio" train --trials 3 --steps 30 --keep-going --set replay=uniform:40:1 --out "$seeds/a.qcon" \
    --checkpoint "$seeds/c.ckpt" --checkpoint-every 3 >/dev/null
  { printf '\0'; cat "$seeds/a.qcon"; } >"$corpus/agent/agent"
  { printf '\2'; cat "$seeds/a.qcon"; } >"$corpus/agent/agent-rechecksummed"
  { printf '\3'; cat "$seeds/c.ckpt"; } >"$corpus/agent/checkpoint"
  "$brio" sim --maze two-holes --tilt 1,2 --seconds 1 --trace "$corpus/trace/sim.csv" >/dev/null
  # a journal and a shard part, each as it is and with its checks made to match after mutation
  sweep=(sweep --param alpha --values 0.01,0.02 --runs 2 --trials 3 --steps 30 --jobs 1)
  "$brio" "${sweep[@]}" --journal "$seeds/j.csv" >/dev/null
  "$brio" "${sweep[@]}" --shard 1/2 --csv "$seeds/p.csv" >/dev/null
  for f in j p; do
    { printf '\0'; cat "$seeds/$f.csv"; } >"$corpus/records/$f"
    { printf '\3'; cat "$seeds/$f.csv"; } >"$corpus/records/$f-rechecked"
  done
  "$brio" parameters --examples >"$corpus/parameters/examples"
  for t in "${targets[@]}"; do
    name="${t#fuzz_}"
    echo "fuzz: $t for $fuzz_seconds s"
    log="$root/build/fuzz/$name.log"
    rc=0
    build/fuzz/tests/fuzz/"$t" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$root/build/fuzz/$name-" "$corpus/$name" >"$log" 2>&1 || rc=$?
    grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)|DONE' "$log" || true
    if [ "$rc" -ne 0 ]; then
      tail -40 "$log"
      echo "fuzz: $t failed (exit $rc); the input is kept as build/fuzz/$name-*"
      exit 1
    fi
    if [ -d "tests/fuzz/regressions/$name" ]; then
      build/fuzz/tests/fuzz/"$t" tests/fuzz/regressions/"$name"/* >/dev/null 2>&1 ||
        { echo "fuzz: $t fails on a kept regression input"; exit 1; }
    fi
  done
fi
