#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The two set-up commands of README.md, on a fresh Debian 12 machine:
#   bash cmake/setup.sh run       install what is missing, build (Release) the flowrep
#                                 program only, run it on every bundled mesh in data/,
#                                 writing out/<mesh name>/
#   bash cmake/setup.sh test      install what is missing, build everything (Release), run all tests
#                                 (ctest), then build the sanitizer tree and run the tests
#                                 labelled `sanitize` under ASan+UBSan (doc/reliability.md),
#                                 then a short fuzz run of the mesh readers (cmake/fuzz.sh);
#                                 `test` also installs chromium (the browser test of network.html)
# and two more:
#   bash cmake/setup.sh sanitize  only the sanitizer part of `test`
#   bash cmake/setup.sh fuzz      only the fuzz part of `test`
# Environment: BUILD_DIR (default build), ASAN_BUILD_DIR (default build-asan),
#              OUT_DIR (default out), JOBS (default 2), CMAKE_ARGS (extra configure
#              arguments for both trees), SANITIZE=0 (skip the sanitizer part of `test`),
#              FUZZ=0 (skip the fuzz part), FUZZ_RUNS (inputs per fuzz target, default 20000).
# As root it apt-get installs missing packages; as anyone else it prints the exact
# install line and exits 1.
set -euo pipefail

mode="${1:-run}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
out="${OUT_DIR:-$root/out}"
asan_build="${ASAN_BUILD_DIR:-$root/build-asan}"
jobs="${JOBS:-2}"   # 2 cores; a CGAL translation unit takes ~2.5 GB to compile
# ccache hashes absolute paths; relative to the checkout, a fresh clone reuses the cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"

packages=(cmake make g++ libcgal-dev libeigen3-dev libboost-graph-dev libgtest-dev
          libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev doxygen ccache
          clang libclang-rt-14-dev)   # clang + libFuzzer: the fuzz step (cmake/fuzz.sh)
# Only for `test`: headless Chromium runs network.html (the ctest viewer_browser, label browser).
test_packages=(chromium)

# "== <what> took N s": what each step costs (CI aims at 20 minutes on 2 cores; doc/reliability.md).
since() { echo "== $1 took $((SECONDS - $2)) s"; }

# install_missing_packages [EXTRA_PACKAGE...]: the packages above and the extra ones.
install_missing_packages() {
  local missing=() p
  for p in "${packages[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "FlowRep needs these Debian packages; install them as root, then run this again:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
  echo "== installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}" >/dev/null
}

# build_release [TARGET...]: configure the Release tree (everything, the reference
# included) and build the given targets, or all of them.
build_release() {
  echo "== configuring and building in $build (Release, $jobs jobs${1:+, target $*})"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFLOWREP_BUILD_DOC=ON \
        -DFLOWREP_SANITIZE= ${CMAKE_ARGS:-} >/dev/null
  local t0=$SECONDS targets=()
  [ $# -gt 0 ] && targets=(--target "$@")
  cmake --build "$build" -j "$jobs" "${targets[@]}"
  since "Release build${1:+ of $*}" $t0
}

# ASan + UBSan, Debug at -O1 (CGAL assertions on, still fast enough); only the test
# executables marked SANITIZE in test/CMakeLists.txt are built and run.
sanitize_tests() {
  echo "== sanitizer tree $asan_build (address,undefined; Debug -O1, $jobs jobs)"
  cmake -S "$root" -B "$asan_build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
        -DFLOWREP_SANITIZE=address,undefined -DFLOWREP_BUILD_TOOLS=OFF -DFLOWREP_BUILD_EXAMPLES=OFF \
        -DFLOWREP_BUILD_DOC=OFF \
        -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE ${CMAKE_ARGS:-} >/dev/null
  local t0=$SECONDS
  cmake --build "$asan_build" -j "$jobs" --target flowrep_sanitize_tests
  since "sanitizer build" $t0
  echo "== running the tests labelled 'sanitize' under ASan+UBSan"
  t0=$SECONDS
  ctest --test-dir "$asan_build" -L sanitize --output-on-failure -j "$jobs" --no-tests=error
  since "sanitizer tests" $t0
}

# libFuzzer on the three mesh readers (doc/reliability.md, "Fuzzing"): a fixed number of
# inputs per target from the seed corpus, with a fixed seed; any crash fails CI.
fuzz_readers() {
  echo "== fuzzing the mesh readers (${FUZZ_RUNS:-20000} inputs per target)"
  local t0=$SECONDS
  FUZZ_RUNS="${FUZZ_RUNS:-20000}" JOBS="$jobs" bash "$root/cmake/fuzz.sh"
  since "fuzzing (build included)" $t0
}

run_on_bundled_meshes() {
  local mesh name status=0
  shopt -s nullglob
  for mesh in "$root"/data/*.obj "$root"/data/*.off "$root"/data/*.ply; do
    name="$(basename "${mesh%.*}")"
    echo "== flowrep $mesh -> $out/$name/"
    "$build/tools/flowrep" "$mesh" -o "$out/$name" || status=1
  done
  return $status
}

case "$mode" in
  run)  install_missing_packages; build_release flowrep; run_on_bundled_meshes ;;
  test) install_missing_packages "${test_packages[@]}"; build_release
        echo "== running the test suite"
        t0=$SECONDS
        ctest --test-dir "$build" --output-on-failure -j "$jobs"
        since "test suite" $t0
        if [ "${SANITIZE:-1}" != 0 ]; then sanitize_tests; fi
        if [ "${FUZZ:-1}" != 0 ]; then fuzz_readers; fi ;;
  sanitize) install_missing_packages; sanitize_tests ;;
  fuzz) install_missing_packages; fuzz_readers ;;
  *)    echo "usage: bash cmake/setup.sh run|test|sanitize|fuzz" >&2; exit 2 ;;
esac
