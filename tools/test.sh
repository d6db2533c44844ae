#!/bin/sh
# README command 2: build if needed, then run every test.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${OSGRT_BUILD_DIR:-$repo/build}

sh "$repo/tools/configure-and-build.sh"
cd "$build"
ctest --output-on-failure --parallel "${OSGRT_TEST_JOBS:-2}"
