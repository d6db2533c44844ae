#!/bin/sh
# The pictures made in the clean root (packaging/clean-system-test.sh) against
# this checkout's own renders of the same scenes (build/bin/osgrt-render on the
# fork), and the summary of the whole clean-system run: writes
# RESULTS_DIR/summary.txt, ending in "clean-system-test: PASS" or "FAIL", and
# exits 0 only on PASS. Separate from clean-system-test.sh so that a changed
# comparison can be rerun on the results of a run without a new root.
# Usage: packaging/clean-system/compare-with-checkout.sh RESULTS_DIR
set -eu

repo=$(cd "$(dirname "$0")/../.." && pwd)
results=$1
build=${OSGRT_BUILD_DIR:-$repo/build}
render="$build/bin/osgrt-render"
diff="$build/bin/osgrt-diff"
window_check="$build/bin/image_difference_check"
debs=$(sh "$repo/packaging/build-osg-debs.sh" | tail -n 1)
. "$debs/build-info"

# osgrt-render on both sides runs OSMesa from the same Mesa release on the same
# float framebuffer: only a tight threshold.
headless_threshold=1e-3
# osgviewer's window is RGBA8 and has no alpha to compare: the raytrace's two
# passes are each rounded to 8 bits (up to 1.5/255 against a float render,
# 0.00586 measured), so the threshold of the project's own window-against-render
# tests (tests/view/view-x11.sh), 2/255 on the largest R, G or B difference, with
# the tool of osgrt_render_home_view_matches_osgviewer_*.
window_threshold=0.00784

status=0
summary="$results/summary.txt"
verdict() { # LABEL COMMAND...: runs the comparison, appends its output and verdict
  label=$1
  shift
  echo "$label:" >>"$summary"
  if "$@" >"$results/compare.txt" 2>&1; then verdict=PASS; else verdict=FAIL; status=1; fi
  sed 's/^/  /' "$results/compare.txt" >>"$summary"
  echo "  => $verdict" >>"$summary"
  rm -f "$results/compare.txt"
}
{
  echo "debian packages: $deb_version (series $series_hash)"
  sed 's/^/  /' "$results/osg-versions.txt"
  echo "project packages built in the root against them:"
  sed 's/^/  /' "$results/project-debs.txt"
  echo "steps run in the root:"
  sed 's/^/  /' "$results/steps"
} >"$summary"
for scene in default cornell-box; do
  if ! "$render" "$repo/scenes/$scene.osgt.raytrace" -o "$results/host-$scene.exr" --size 320x240 --home \
    --strict >"$results/host-render-$scene.log" 2>&1; then
    echo "FAIL: this checkout's osgrt-render on $scene" >>"$summary"
    status=1
    continue
  fi
  verdict "osgrt-render --strict in the root vs this checkout's, $scene (osgrt-diff --fail $headless_threshold)" \
    "$diff" --fail "$headless_threshold" "$results/host-$scene.exr" "$results/render-$scene.exr"
  verdict "osgviewer in the root vs this checkout's osgrt-render --home, $scene (max RGB difference $window_threshold)" \
    "$window_check" "$results/host-$scene.exr" "$results/viewer-$scene.exr" "$window_threshold"
done
sed 's/^/  /' "$results/timings" >>"$summary"
if [ "$status" -eq 0 ]; then echo "clean-system-test: PASS" >>"$summary"; else echo "clean-system-test: FAIL" >>"$summary"; fi
cat "$summary"
exit "$status"
