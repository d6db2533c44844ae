#!/bin/sh
# README command 1: install, build everything (the OSG fork first, cached under
# ~/.cache/osgraytrace) and render the bundled default scene through the raytrace
# plugin to out/.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${OSGRT_BUILD_DIR:-$repo/build}

sh "$repo/tools/configure-and-build.sh"
# Put osgdb_raytrace into the fork's osgPlugins-3.6.5, so plain `osgviewer x.raytrace` finds it.
cmake --install "$build" >/dev/null
mkdir -p "$repo/out"
. "$build/osgrt-env.sh"
# The camera frames the box from its open side, a little closer than the home view.
osgrt-render "$repo/scenes/default.osgt.raytrace" --size 800x600 --strict --camera 0,-4.6,1,0,0,1,0,0,1 \
  -o "$repo/out/default.exr" --png "$repo/out/default.png"
echo "bootstrap: wrote $repo/out/default.exr and $repo/out/default.png"
