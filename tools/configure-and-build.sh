#!/bin/sh
# Installs what is missing, configures (building or reusing the OSG fork) and
# builds the project in build/. Extra CMake arguments: $OSGRT_CMAKE_ARGS.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
# ccache hits across clones and worktrees: paths below the repository are hashed relative to
# it (the debug info then names the first clone's paths).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$repo}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
build=${OSGRT_BUILD_DIR:-$repo/build}

sh "$repo/tools/install-deps.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  # shellcheck disable=SC2086
  cmake -S "$repo" -B "$build" -G Ninja ${OSGRT_CMAKE_ARGS:-}
fi
cmake --build "$build"
