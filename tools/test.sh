#!/bin/sh
# README command 2: build if needed, then run every test, in three stages:
#   1. the normal build in build/ and its CTest suite;
#   2. the same targets and tests under ASan and UBSan in build-asan/ (CMakePresets.json `asan`);
#      OSGRT_ASAN=0 skips it;
#   3. the bounded fuzz run (tools/run-fuzz.sh, clang, build-fuzz/); OSGRT_FUZZ=0 skips it.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
# ccache hits across clones and worktrees: paths below the repository are hashed relative to
# it (the debug info then names the first clone's paths).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$repo}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
build=${OSGRT_BUILD_DIR:-$repo/build}
jobs=${OSGRT_TEST_JOBS:-2}

sh "$repo/tools/configure-and-build.sh"
(cd "$build" && ctest --output-on-failure --parallel "$jobs")

if [ "${OSGRT_ASAN:-1}" != 0 ]; then
    start=$(date +%s)
    cd "$repo"
    [ -f build-asan/CMakeCache.txt ] || cmake --preset asan
    cmake --build --preset asan
    # Kept for tools/reliability-report.sh, which quotes the sanitized run's result.
    status=0
    ctest --preset asan --parallel "$jobs" >build-asan/ctest-output.txt 2>&1 || status=$?
    cat build-asan/ctest-output.txt
    [ "$status" -eq 0 ] || exit "$status"
    echo "test: sanitized build and tests took $(($(date +%s) - start)) s"
else
    echo "test: OSGRT_ASAN=0: sanitized stage skipped"
fi

if [ "${OSGRT_FUZZ:-1}" != 0 ]; then
    start=$(date +%s)
    sh "$repo/tools/run-fuzz.sh"
    echo "test: fuzz stage took $(($(date +%s) - start)) s"
else
    echo "test: OSGRT_FUZZ=0: fuzz stage skipped"
fi
