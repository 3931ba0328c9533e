#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer targets of test/fuzz/ with Clang (ASan + UBSan) and runs each for
# a fixed time (doc/reliability.md, "Fuzzing"):
#   bash cmake/fuzz.sh [SECONDS] [TARGET...]
#     SECONDS  run time per target (default 60)
#     TARGET   fuzz_read_obj, fuzz_read_off, fuzz_read_ply (default: all three)
# Environment: FUZZ_BUILD_DIR (default build-fuzz), JOBS (build jobs, default 2),
#   FUZZ_MAX_LEN (largest input in bytes, default 4096), FUZZ_RSS_MB (memory cap per
#   fuzzer, default 2048), FUZZ_TIMEOUT (seconds one input may take, default 10),
#   CXX (default clang++), BUILD_ONLY=1 (build, do not run), FUZZ_RUNS=N (instead of a
#   time limit: N inputs per target from a fresh copy of the seeds with -seed=1, so every
#   run tries the same inputs; what cmake/setup.sh test uses), FUZZ_SEED (default 1).
# Corpus: the seeds in test/fuzz/corpus/<format>/ plus the meshes of data/ up to 64 KB are
# copied into $FUZZ_BUILD_DIR/corpus/<format>/, which keeps what the fuzzer finds across
# runs. A crash, leak, timeout or out-of-memory input lands in
# $FUZZ_BUILD_DIR/artifacts/<target>/ and makes the script exit 1; reproduce it with
#   $FUZZ_BUILD_DIR/test/fuzz/<target> <artifact file>
# and turn it into a regression test (test/test_io.cpp) once fixed.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_read_obj fuzz_read_off fuzz_read_ply)
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${JOBS:-2}"
cxx="${CXX:-clang++}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"

if ! command -v "$cxx" >/dev/null; then
  echo "fuzz.sh: $cxx not found; on Debian 12: apt-get install clang libclang-rt-14-dev" >&2
  exit 1
fi

echo "== configuring $build ($cxx, libFuzzer + ASan + UBSan, -O1 -g)"
# Debug at -O1: CGAL assertions stay on (a failed one is a crash the fuzzer keeps).
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DFLOWREP_SANITIZE=address,undefined \
      -DFLOWREP_BUILD_FUZZERS=ON -DFLOWREP_BUILD_TESTS=OFF -DFLOWREP_BUILD_TOOLS=OFF -DFLOWREP_BUILD_EXAMPLES=OFF \
      -DFLOWREP_BUILD_DOC=OFF -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE >/dev/null
t0=$SECONDS
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
echo "== fuzzer build took $((SECONDS - t0)) s"
[ "${BUILD_ONLY:-0}" = 1 ] && exit 0

# Leaks are findings too; a report stops the fuzzer and keeps the input.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

status=0
for target in "${targets[@]}"; do
  format="${target##*_}"
  corpus="$build/corpus/$format"
  limit=(-max_total_time="$seconds")
  what="$seconds s"
  if [ -n "${FUZZ_RUNS:-}" ]; then  # reproducible: fixed seed, fixed starting corpus
    corpus="$build/corpus-fixed/$format"
    rm -rf "$corpus"
    limit=(-runs="$FUZZ_RUNS" -seed="${FUZZ_SEED:-1}")
    what="$FUZZ_RUNS inputs, seed ${FUZZ_SEED:-1}"
  fi
  artifacts="$build/artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  cp -n "$root/test/fuzz/corpus/$format/"* "$corpus/" 2>/dev/null || true
  shopt -s nullglob
  for mesh in "$root"/data/*."$format"; do
    [ "$(stat -c %s "$mesh")" -le 65536 ] && cp -n "$mesh" "$corpus/"
  done
  shopt -u nullglob
  log="$build/$target.log"
  echo "== $target: $what, corpus $corpus ($(ls "$corpus" | wc -l) inputs)"
  rc=0
  t0=$SECONDS
  "$build/test/fuzz/$target" "$corpus" -dict="$root/test/fuzz/$format.dict" \
      "${limit[@]}" -max_len="${FUZZ_MAX_LEN:-4096}" -timeout="${FUZZ_TIMEOUT:-10}" \
      -rss_limit_mb="${FUZZ_RSS_MB:-2048}" -malloc_limit_mb="${FUZZ_RSS_MB:-2048}" \
      -artifact_prefix="$artifacts/" -print_final_stats=1 >"$log" 2>&1 || rc=$?
  runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')"
  if [ $rc -ne 0 ] || compgen -G "$artifacts/*" >/dev/null; then
    echo "== $target: FAILED (exit $rc) after $runs inputs; artifacts in $artifacts/, log $log"
    grep -E 'ERROR|SUMMARY|invariant violated|Test unit written' "$log" | head -20 || true
    status=1
  else
    echo "== $target: no crash in $runs inputs, $((SECONDS - t0)) s ($(ls "$corpus" | wc -l) in the corpus now)"
  fi
done
exit $status
