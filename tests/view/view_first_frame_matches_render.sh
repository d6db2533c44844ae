#!/bin/sh
# osgrt-view --screenshot on a private Xvfb server: the first frame of each scene, read from the
# RGBA8 window as GL_FLOAT and written as EXR, equals osgrt-render --home of the same file and
# size (float OSMesa buffer) within 2/255: the 8-bit rounding of the raytrace's two passes
# (measured at most 0.00586, 1.5/255). Also: zero GL errors with --strict, --frames 3 works,
# --fullscreen gives the 800x600 screen's framebuffer, equal to osgrt-render --size 800x600,
# and --samples 4 --vsync off smooths edges: p99 of the error within 2/255 (measured 0.0034)
# but some edge pixels beyond it (measured 0.4%), where the single-sampled window has none.
# Usage: view_first_frame_matches_render.sh (environment as CTest gives it)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
bin=${OSGRT_BINARY_DIR:?}/bin
threshold=0.00784

work=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-view-first.XXXXXX")
xv_dir="$source_dir/tests/fork"
. "$xv_dir/xvfb-viewer.sh"
xv_require_tools
trap 'xv_cleanup; rm -rf "$work"' EXIT
trap 'exit 1' INT TERM HUP
xv_start_xvfb 100

status=0
for spec in default.osgt.raytrace:320x240:1 cornell-box.osgt.raytrace:200x150:3 lit-quad.osgt:160x120:1; do
  scene=${spec%%:*}
  rest=${spec#*:}
  size=${rest%%:*}
  frames=${rest#*:}
  name=${scene%%.*}
  # shellcheck disable=SC2086 # OSGRT_VIEW_PRELOAD: see CMakeLists.txt; no blanks in it
  timeout 60 env ${OSGRT_VIEW_PRELOAD:+LD_PRELOAD=$OSGRT_VIEW_PRELOAD} "$bin/osgrt-view" "$source_dir/scenes/$scene" --size "$size" --strict \
    --screenshot "$work/$name-view.exr" --frames "$frames" >"$work/view.log" 2>&1 ||
    { cat "$work/view.log"; xv_fail "osgrt-view $scene failed"; }
  grep -q 'GL errors detected: 0$' "$work/view.log" || xv_fail "osgrt-view $scene: GL errors"
  "$bin/osgrt-render" "$source_dir/scenes/$scene" --home --size "$size" \
    -o "$work/$name-render.exr" >"$work/render.log" 2>&1 ||
    { cat "$work/render.log"; xv_fail "osgrt-render $scene failed"; }
  if "$bin/osgrt-diff" "$work/$name-render.exr" "$work/$name-view.exr" --fail $threshold \
    >"$work/diff.out" 2>&1; then
    echo "ok:   $scene $size, $frames frame(s): $(grep -o 'max-abs [^,]*' "$work/diff.out") <= $threshold"
  else
    cat "$work/diff.out"
    echo "FAIL: $scene $size: osgrt-view's first frame differs from osgrt-render --home by more than $threshold"
    status=1
  fi
done

# view_run NAME ARGUMENT...: osgrt-view --strict on the default scene, screenshot WORK/NAME.exr
view_run() {
  name=$1
  shift
  # shellcheck disable=SC2086 # OSGRT_VIEW_PRELOAD: see CMakeLists.txt; no blanks in it
  timeout 60 env ${OSGRT_VIEW_PRELOAD:+LD_PRELOAD=$OSGRT_VIEW_PRELOAD} "$bin/osgrt-view" \
    "$source_dir/scenes/default.osgt.raytrace" --strict --screenshot "$work/$name.exr" "$@" \
    >"$work/view.log" 2>&1 || { cat "$work/view.log"; xv_fail "osgrt-view $* failed"; }
}
view_run fullscreen --fullscreen
grep -q 'wrote .*(800x600,' "$work/view.log" || { cat "$work/view.log"; xv_fail "--fullscreen did not fill the 800x600 screen"; }
"$bin/osgrt-render" "$source_dir/scenes/default.osgt.raytrace" --home --size 800x600 \
  -o "$work/render-800.exr" >"$work/render.log" 2>&1 || { cat "$work/render.log"; xv_fail "osgrt-render 800x600 failed"; }
if "$bin/osgrt-diff" "$work/render-800.exr" "$work/fullscreen.exr" --fail $threshold >"$work/diff.out" 2>&1; then
  echo "ok:   --fullscreen: 800x600, $(grep -o 'max-abs [^,]*' "$work/diff.out") <= $threshold"
else
  cat "$work/diff.out"; echo "FAIL: --fullscreen differs from osgrt-render --size 800x600"; status=1
fi

view_run samples --size 320x240 --samples 4 --vsync off
"$bin/osgrt-diff" "$work/default-render.exr" "$work/samples.exr" --max-abs-p99 $threshold \
  --bad-threshold $threshold --max-bad-fraction 0.05 >"$work/diff.out" 2>&1 ||
  { cat "$work/diff.out"; echo "FAIL: --samples 4 differs from osgrt-render beyond its edges"; status=1; }
edges=$(sed -n 's/.* bad \([0-9]*\) (fraction.*/\1/p' "$work/diff.out")
if [ "${edges:-0}" -gt 0 ]; then
  echo "ok:   --samples 4 --vsync off: $edges edge pixels differ by more than $threshold, $(grep -o 'p99-abs [^,]*' "$work/diff.out")"
else
  cat "$work/diff.out"; echo "FAIL: --samples 4 changed no edge: no multisampling"; status=1
fi
exit $status
