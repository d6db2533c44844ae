#!/bin/sh
# Drives osgrt-view in a 320x240 window on a private Xvfb server with real X input (xdotool)
# and checks what each input does through 'c' screenshots (ScreenCaptureHandler, saved by the
# fork to OSG_SCREEN_CAPTURE_FILE as WORK/shot_0_N.exr), compared with osgrt-diff against
# each other and against osgrt-render of the same view.
# Usage: view-x11.sh CASE
#   keys        'r' twice switches the plugin's mode to shader-reflective (fixed-all, the first
#               step, looks the same on this scene): the picture changes and equals
#               osgrt-render -O mode=shader-reflective; the first screenshot equals
#               osgrt-render --home
#   depth       loaded with -O depth=1: '[' gives osgrt-render's depth=0 picture, ']' the
#               first one back, ']' again depth=2's
#   drag        a left-button drag rotates the view; space brings the home view back
#   resize      xdotool windowsize 400x300: the next screenshot is 400x300
#   fullscreen  'f': the screenshot is the 800x600 screen; 'f' again: 320x240 again
#   drop        an XDND drop of cornell-box.osgt (x11-window-message.py) loads it with
#               .raytrace appended: the picture equals osgrt-render --home of
#               cornell-box.osgt.raytrace; a dropped file that does not exist leaves it
#   close       WM_DELETE_WINDOW (the close button): the viewer exits 0
#   events      osgviewer's own handlers, seen in the window's pixels (XGetImage, so not through
#               OSG's capture): 'h' shows help and 'h' hides it, 'w' twice (wireframe, points)
#               and once more (filled again), the wheel zooms and space goes home, 's' shows
#               stats, and Shift+s ('S') prints the stats report
# Environment as CTest gives it (OSGRT_BINARY_DIR, OSGRT_SOURCE_DIR, OSG_LIBRARY_PATH).
# Exit status: 0 passed, 1 failed, 77 a tool is missing.
set -eu

case_name=$1
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
bin=${OSGRT_BINARY_DIR:?}/bin
# RGBA8 window against a float render: 8-bit rounding of each of the raytrace's two passes
# gives up to 1.5/255 (measured: 0.00586); 2/255 allows that and nothing more.
same=0.00784
# A real change: more than 20 pixels off by more than 0.02 (the smallest change checked, depth 1
# to 2 on the default scene, moves 80 pixels by up to 0.37).
changed=0.02
changed_pixels=20

window_wait_s=30
shot_wait_s=20
exit_wait_s=30 # osgViewer tears down the GL state on exit: slow under ASan and load
cap_s=110

work=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-view-x11.XXXXXX")
xv_dir="$source_dir/tests/fork"
xv_class=osgrt-view
. "$xv_dir/xvfb-viewer.sh"
xv_require_tools
command -v iinfo >/dev/null 2>&1 || { echo "skipped: iinfo (openimageio-tools) missing"; exit 77; }
# Debian's python3, for which python3-xlib is installed (another python3 may come first on PATH).
xpython=/usr/bin/python3
[ -x $xpython ] || xpython=python3
$xpython -c 'import Xlib' 2>/dev/null || { echo "skipped: python3-xlib missing (tools/install-deps.sh)"; exit 77; }
trap 'xv_cleanup; rm -rf "$work"' EXIT
trap 'exit 1' INT TERM HUP

shots=0
# shot: press 'c' and wait for the next screenshot; sets shot to its path.
shot() {
  xv_keys c
  xv_wait_file $shot_wait_s "$work" "shot_0_$shots.exr"
  shot=$xv_found
  shots=$((shots + 1))
}
size_of() { iinfo "$1" | sed -n 's/^[^:]*: *\([0-9]*\) *x *\([0-9]*\),.*/\1x\2/p'; }
expect_size() {
  got=$(size_of "$1")
  [ "$got" = "$2" ] || xv_fail "$(basename "$1") is $got, expected $2"
  xv_say "$(basename "$1") is $got, as expected"
}
# expect_same A B WHAT / expect_changed A B WHAT (RGB only; the window's alpha is its own)
expect_same() {
  "$bin/osgrt-diff" "$1" "$2" --fail $same >"$work/diff.out" 2>&1 ||
    { cat "$work/diff.out"; xv_fail "$3: $(basename "$1") and $(basename "$2") differ by more than $same"; }
  xv_say "$3: equal within $same: $(grep -o 'max-abs [^,]*' "$work/diff.out")"
}
expect_changed() {
  status=0
  "$bin/osgrt-diff" "$1" "$2" --fail $changed --allowfailures $changed_pixels >"$work/diff.out" 2>&1 || status=$?
  [ $status -eq 2 ] ||
    { cat "$work/diff.out"; xv_fail "$3: $(basename "$1") and $(basename "$2") do not differ (osgrt-diff exit $status)"; }
  xv_say "$3: changed: $(grep -o '[0-9]* pixels ([0-9.]*%) over [0-9.e-]*' "$work/diff.out" | tail -n 1)"
}
render() { # render OUT SCENE [osgrt-render options]
  out=$1
  scene=$2
  shift 2
  "$bin/osgrt-render" "$scene" --home --size 320x240 -o "$out" "$@" >"$work/render.out" 2>&1 ||
    { cat "$work/render.out"; xv_fail "osgrt-render $scene $* failed"; }
}
# wait_log SECONDS PATTERN: the viewer's output has a line matching PATTERN (grep -E).
wait_log() {
  end=$(xv_deadline "$1")
  until grep -qE "$2" "$xv_viewer_log"; do
    xv_viewer_running || xv_fail "osgrt-view exited before printing '$2'"
    if xv_past "$end"; then xv_fail "osgrt-view printed no '$2' within $1 s"; fi
    sleep 0.1
  done
  xv_say "osgrt-view printed: $(grep -E "$2" "$xv_viewer_log" | tail -n 1)"
}
# plugin_key KEY SETTING: press KEY, wait for the plugin's notice of the new setting (it takes
# effect from the next frame on, so a 'c' in the same frame would still show the old one).
plugin_key() {
  xv_keys "$1"
  wait_log $shot_wait_s "keys: .*$2"
}

scene="$source_dir/scenes/default.osgt.raytrace"
options=""
[ "$case_name" != depth ] || options=depth=1

xv_start_xvfb $cap_s
# NOTICE: the plugin's key notices (and what GLErrorCounter forwards) reach the log.
# shellcheck disable=SC2086 # OSGRT_VIEW_PRELOAD: see CMakeLists.txt; no blanks in it
xv_start_viewer "$work/viewer.log" "$work" $cap_s env ${OSGRT_VIEW_PRELOAD:+LD_PRELOAD=$OSGRT_VIEW_PRELOAD} \
  OSG_SCREEN_CAPTURE_FILE="$work/shot.exr" \
  OSG_NOTIFY_LEVEL=NOTICE \
  "$bin/osgrt-view" --size 320x240 ${options:+-O "$options"} "$scene"
xv_wait_drawn $window_wait_s
wait_log $window_wait_s 'first frame shown'

# window_hash: a hash of the window's pixels as the X server has them.
window_hash() {
  python3 "$xv_dir/x11-window-drawn.py" "$xv_window" --hash 2>>"$work/xdotool.log" || echo unreadable
}
# wait_picture SECONDS changed|equal HASH WHAT: the window's pixels come to differ from HASH
# (changed) or to be HASH again (equal).
wait_picture() {
  end=$(xv_deadline "$1")
  while :; do
    now=$(window_hash)
    if [ "$2" = changed ] && [ "$now" != "$3" ] && [ "$now" != unreadable ]; then break; fi
    if [ "$2" = equal ] && [ "$now" = "$3" ]; then break; fi
    xv_viewer_running || xv_fail "osgrt-view exited while waiting for $4"
    if xv_past "$end"; then xv_fail "$4: the window's picture is not $2 within $1 s"; fi
    sleep 0.1
  done
  xv_say "$4: the window's picture is $2"
}

case $case_name in
drop)
  dropped="$source_dir/scenes/cornell-box.osgt"
  out=$($xpython "$here/x11-window-message.py" drop "$xv_window" "$dropped" 2>&1) ||
    xv_fail "the drop failed: $out"
  xv_say "$out"
  wait_log $shot_wait_s "loaded dropped $dropped.raytrace"
  shot; after=$shot
  out=$($xpython "$here/x11-window-message.py" drop "$xv_window" "$work/missing.osgt" 2>&1) ||
    xv_fail "the second drop failed: $out"
  wait_log $shot_wait_s "missing\.osgt\.raytrace.*the scene shown stays"
  shot; kept=$shot
  xv_quit $exit_wait_s
  render "$work/cornell.exr" "$dropped.raytrace"
  expect_same "$work/cornell.exr" "$after" "after the drop against osgrt-render of cornell-box.osgt.raytrace"
  expect_same "$after" "$kept" "after the drop of a missing file"
  ;;
close)
  out=$($xpython "$here/x11-window-message.py" close "$xv_window" 2>&1) || xv_fail "$out"
  xv_say "$out"
  end=$(xv_deadline $exit_wait_s)
  while xv_viewer_running; do
    if xv_past "$end"; then xv_fail "the viewer did not exit within $exit_wait_s s of WM_DELETE_WINDOW"; fi
    sleep 0.1
  done
  status=0
  wait "$xv_viewer_pid" || status=$?
  xv_viewer_pid=""
  [ $status -eq 0 ] || xv_fail "the viewer exited with status $status after WM_DELETE_WINDOW"
  xv_say "the viewer exited 0 after WM_DELETE_WINDOW"
  ;;
events)
  home=$(window_hash)
  xv_keys h
  wait_picture $shot_wait_s changed "$home" "'h' (help)"
  xv_keys h
  wait_picture $shot_wait_s equal "$home" "'h' again"
  xv_keys w
  wait_picture $shot_wait_s changed "$home" "'w' (wireframe)"
  xv_keys w w
  wait_picture $shot_wait_s equal "$home" "'w' 'w' (points, filled)"
  out=$(xdotool mousemove --window "$xv_window" 160 120 click --window "$xv_window" 4 2>&1) ||
    xv_fail "xdotool wheel failed: $out"
  wait_picture $shot_wait_s changed "$home" "the wheel (zoom)"
  xv_keys space
  wait_picture $shot_wait_s equal "$home" "space (home)"
  xv_keys s
  wait_picture $shot_wait_s changed "$home" "'s' (stats)"
  xv_keys shift+s
  wait_log $shot_wait_s 'Stats report'
  xv_quit $exit_wait_s
  ;;
keys)
  shot; first=$shot
  plugin_key r mode=fixed-all
  plugin_key r mode=shader-reflective
  shot; second=$shot
  xv_quit $exit_wait_s
  render "$work/home.exr" "$scene"
  render "$work/shader.exr" "$scene" -O mode=shader-reflective
  expect_same "$work/home.exr" "$first" "first screenshot against osgrt-render --home"
  expect_changed "$first" "$second" "'r' 'r'"
  expect_same "$work/shader.exr" "$second" "after 'r' 'r' against osgrt-render -O mode=shader-reflective"
  ;;
depth)
  shot; first=$shot
  plugin_key bracketleft depth=0
  shot; shallower=$shot
  plugin_key bracketright depth=1
  shot; back=$shot
  plugin_key bracketright depth=2
  shot; deeper=$shot
  xv_quit $exit_wait_s
  render "$work/depth0.exr" "$scene" -O depth=0
  render "$work/depth2.exr" "$scene" -O depth=2
  expect_changed "$first" "$shallower" "'['"
  expect_same "$work/depth0.exr" "$shallower" "after '[' against osgrt-render -O depth=0"
  expect_same "$first" "$back" "after '[' then ']'"
  expect_changed "$first" "$deeper" "']'"
  expect_same "$work/depth2.exr" "$deeper" "after '[' ']' ']' against osgrt-render -O depth=2"
  ;;
drag)
  shot; first=$shot
  # The pause before the release leaves the pointer still, so the trackball is not thrown and
  # keeps no spin.
  out=$(xdotool mousemove --window "$xv_window" 160 120 mousedown 1 \
    mousemove --window "$xv_window" 180 125 mousemove --window "$xv_window" 200 130 \
    mousemove --window "$xv_window" 230 140 sleep 0.5 mouseup 1 2>&1) ||
    xv_fail "xdotool drag failed: $out"
  xv_say "dragged from 160,120 to 230,140"
  shot; dragged=$shot
  xv_keys space
  shot; home=$shot
  xv_quit $exit_wait_s
  expect_changed "$first" "$dragged" "the drag"
  expect_same "$first" "$home" "space after the drag"
  ;;
resize)
  shot; first=$shot
  out=$(xdotool windowsize "$xv_window" 400 300 2>&1) || xv_fail "xdotool windowsize failed: $out"
  wait_log $shot_wait_s 'framebuffer resized to 400x300'
  shot; resized=$shot
  xv_quit $exit_wait_s
  expect_size "$first" 320x240
  expect_size "$resized" 400x300
  ;;
fullscreen)
  shot; first=$shot
  xv_keys f
  wait_log $shot_wait_s 'framebuffer resized to 800x600'
  shot; full=$shot
  xv_keys f
  wait_log $shot_wait_s 'framebuffer resized to 320x240'
  shot; back=$shot
  xv_quit $exit_wait_s
  expect_size "$first" 320x240
  expect_size "$full" 800x600
  expect_size "$back" 320x240
  ;;
*)
  echo "view-x11.sh: unknown case '$case_name'"
  exit 2
  ;;
esac
echo "PASS: $case_name"
