#!/bin/sh
# Drives osgrt-view on Wayland with real input: a private weston on its X11 backend (pixman
# renderer, desktop-shell), nested in a private Xvfb, so weston has a seat whose keyboard and
# pointer are the X server's. xdotool's XTEST keys and pointer events reach weston's X window,
# and weston sends them on as wl_keyboard and wl_pointer events to its focused client, osgrt-view
# on GLFW's Wayland build (libglfw3-wayland unpacked from the cached .deb, as view-wayland.sh).
# desktop-shell activates (gives keyboard focus to) a new window, and places it at random; the
# test reads where from weston's scene graph (weston --debug, weston-debug scene-graph).
# What each input does is checked through 'c' screenshots (OSG_SCREEN_CAPTURE_FILE, the fork's
# ScreenCaptureHandler), compared with osgrt-diff against osgrt-render and each other.
# Usage: view-wayland-input.sh CASE
#   keys        the first screenshot equals osgrt-render --home; ']' gives -O depth=2's picture,
#               '[' the first one back, 'r' 'r' -O mode=shader-reflective's; Shift+s prints
#               the stats report
#   fullscreen  'f': the screenshot is weston's 720x540 output; 'f' again: 320x240
#   drag        a left-button drag rotates the view; space brings the home view back
#   scale2      HiDPI: weston --scale=2 gives the 320x240 window a 640x480 framebuffer, whose
#               first screenshot equals osgrt-render --home --size 640x480; a drag across it
#               then gives the same picture as the same drag, in the same X pixels, across a
#               640x480 window at scale 1 (osgrt-view maps the pointer, which GLFW gives in
#               window units, to framebuffer pixels: without that the scale-2 drag would turn
#               the view half as far)
# Exit status: 0 passed, 1 failed, 77 weston, a tool or the .deb missing.
set -eu

case_name=$1
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
bin=${OSGRT_BINARY_DIR:?}/bin
same=0.00784 # as view-x11.sh: RGBA8 window against a float render, within 2/255
changed=0.02 # and a real change, as view-x11.sh
changed_pixels=20
scene="$source_dir/scenes/default.osgt.raytrace"
wait_s=30
cap_s=110
# Weston's output in logical units: smaller than Xvfb's 800x600 screen at both scales, so the
# pointer can be parked outside weston's window (then no cursor is drawn over the picture).
output_w=360
output_h=270

work=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-view-wli.XXXXXX")
xv_dir="$source_dir/tests/fork"
xv_class="Weston Compositor"
. "$xv_dir/xvfb-viewer.sh"
xv_require_tools
for tool in weston weston-debug iinfo; do
  command -v $tool >/dev/null 2>&1 || { echo "skipped: $tool missing (tools/install-deps.sh)"; exit 77; }
done
deb=$(ls "$HOME"/.cache/osgraytrace/glfw-wayland/libglfw3-wayland_*.deb 2>/dev/null | tail -n 1)
[ -n "$deb" ] || { echo "skipped: no libglfw3-wayland .deb in ~/.cache/osgraytrace/glfw-wayland (tools/install-deps.sh)"; exit 77; }
weston_pid=""
stop_weston() {
  [ -n "$weston_pid" ] || return 0
  kill "$weston_pid" 2>/dev/null || true
  wait "$weston_pid" 2>/dev/null || true
  weston_pid=""
}
trap 'xv_cleanup; stop_weston; rm -rf "$work"' EXIT
trap 'exit 1' INT TERM HUP

wait_log() { # wait_log SECONDS LOG PATTERN
  end=$(xv_deadline "$1")
  until grep -qE "$3" "$2" 2>/dev/null; do
    if [ -n "$xv_viewer_pid" ] && ! xv_viewer_running; then xv_fail "osgrt-view exited before printing '$3'"; fi
    if xv_past "$end"; then xv_fail "no '$3' in $(basename "$2") within $1 s"; fi
    sleep 0.1
  done
  xv_say "$(basename "$2"): $(grep -E "$3" "$2" | tail -n 1)"
}
size_of() { iinfo "$1" | sed -n 's/^[^:]*: *\([0-9]*\) *x *\([0-9]*\),.*/\1x\2/p'; }
expect_size() {
  got=$(size_of "$1")
  [ "$got" = "$2" ] || xv_fail "$(basename "$1") is $got, expected $2"
  xv_say "$(basename "$1") is $got, as expected"
}
expect_same() { # expect_same A B WHAT
  "$bin/osgrt-diff" "$1" "$2" --fail $same >"$work/diff.out" 2>&1 ||
    { cat "$work/diff.out"; xv_fail "$3: $(basename "$1") and $(basename "$2") differ by more than $same"; }
  xv_say "$3: equal within $same: $(grep -o 'max-abs [^,]*' "$work/diff.out")"
}
expect_changed() { # expect_changed A B WHAT
  status=0
  "$bin/osgrt-diff" "$1" "$2" --fail $changed --allowfailures $changed_pixels >"$work/diff.out" 2>&1 || status=$?
  [ $status -eq 2 ] ||
    { cat "$work/diff.out"; xv_fail "$3: $(basename "$1") and $(basename "$2") do not differ (osgrt-diff exit $status)"; }
  xv_say "$3: changed: $(grep -o '[0-9]* pixels ([0-9.]*%) over [0-9.e-]*' "$work/diff.out" | tail -n 1)"
}
render() { # render OUT SIZE [osgrt-render options]
  out=$1
  size=$2
  shift 2
  "$bin/osgrt-render" "$scene" --home --size "$size" -o "$out" "$@" >"$work/render.out" 2>&1 ||
    { cat "$work/render.out"; xv_fail "osgrt-render $* failed"; }
}

dpkg -x "$deb" "$work/glfw"
glfw_dir=$(dirname "$(find "$work/glfw" -name 'libglfw.so.3' | head -n 1)")
[ -f "$glfw_dir/libglfw.so.3" ] || xv_fail "no libglfw.so.3 in $deb"
# A black desktop without a panel: the window's area is black until osgrt-view's first frame.
cat >"$work/weston.ini" <<EOF
[shell]
background-color=0xff000000
panel-position=none
EOF
mkdir -m 700 "$work/runtime"
export XDG_RUNTIME_DIR="$work/runtime"
socket=osgrt-wayland

# start_xvfb: a private Xvfb (800x600), the pointer parked in its corner, outside weston's
# window, so it is nowhere in weston until a test moves it in.
start_xvfb() {
  rm -f "$work/display" # xv_start_xvfb reads the display number from it
  xv_start_xvfb $cap_s
  xdotool mousemove 799 599 2>>"$work/xdotool.log" || xv_fail "xdotool cannot move the pointer"
}
start_xvfb

scale=1
weston_window=""
# start_weston SCALE [WxH]: weston on Xvfb, its output WxH logical pixels (default
# ${output_w}x$output_h); sets weston_window (its X window) and scale.
start_weston() {
  scale=$1
  output=${2:-${output_w}x$output_h}
  rm -f "$XDG_RUNTIME_DIR/$socket" "$XDG_RUNTIME_DIR/$socket.lock"
  # --debug: the debug protocol, for weston-debug scene-graph (where the window is).
  # --idle-time=0: never blank the output.
  timeout $cap_s weston --backend=x11-backend.so --use-pixman --shell=desktop-shell.so \
    --config="$work/weston.ini" --socket=$socket --width="${output%x*}" --height="${output#*x}" \
    --scale="$scale" --idle-time=0 --debug >"$work/weston.log" 2>&1 &
  weston_pid=$!
  wait_log $wait_s "$work/weston.log" "launching '.*weston-desktop-shell'"
  [ -S "$XDG_RUNTIME_DIR/$socket" ] || xv_fail "weston made no socket $XDG_RUNTIME_DIR/$socket"
  weston_window=$(sed -n 's/.*x11 output .*, window id \([0-9][0-9]*\).*/\1/p' "$work/weston.log" | tail -n 1)
  [ -n "$weston_window" ] || xv_fail "weston's log names no X window"
  xv_say "weston (pid $weston_pid) on $socket in X window $weston_window, output $output at scale $scale"
}

# window_origin: where weston shows osgrt-view's window content, in weston's X window pixels;
# sets origin_x, origin_y (empty while weston's scene graph has no osgrt-view window).
window_origin() {
  origin_x=""
  origin_y=""
  WAYLAND_DISPLAY=$socket timeout 10 weston-debug scene-graph >"$work/scene-graph.log" 2>&1 || true
  position=$(awk '/role xdg_toplevel/ { found = 1; next }
    found && /position:/ { gsub(/[(),]/, " "); print $2, $3; exit }' "$work/scene-graph.log")
  [ -n "$position" ] || return 0
  origin_x=$((${position% *} * scale))
  origin_y=$((${position#* } * scale))
}

# start_viewer WxH ARGUMENT...: osgrt-view in a WxH window on the Wayland socket, X11 out of its
# reach; then waits until weston shows its first frame (the window's area in weston's X window,
# black desktop until then, is drawn) and gives weston's X window the X input focus (XTEST keys
# go there). Sets origin_x, origin_y (window_origin).
start_viewer() {
  size=$1
  shift
  # shellcheck disable=SC2086 # OSGRT_VIEW_PRELOAD: see CMakeLists.txt; no blanks in it
  xv_start_viewer "$work/viewer.log" "$work" $cap_s env -u DISPLAY WAYLAND_DISPLAY=$socket \
    LD_LIBRARY_PATH="$glfw_dir" ${OSGRT_VIEW_PRELOAD:+LD_PRELOAD=$OSGRT_VIEW_PRELOAD} \
    OSG_SCREEN_CAPTURE_FILE="$work/$capture.exr" OSG_NOTIFY_LEVEL=NOTICE \
    "$bin/osgrt-view" --size "$size" "$@"
  xv_window=$weston_window
  wait_log $wait_s "$work/viewer.log" 'first frame shown'
  # GLFW learns the output's scale when the surface enters it, after the first frame.
  [ "$scale" = 1 ] ||
    wait_log $wait_s "$work/viewer.log" "framebuffer resized to $((${size%x*} * scale))x$((${size#*x} * scale))"
  end=$(xv_deadline $wait_s)
  area=""
  while :; do
    [ -n "$area" ] || { window_origin; [ -z "$origin_x" ] || area="$origin_x,$origin_y,$((${size%x*} * scale)),$((${size#*x} * scale))"; }
    if [ -n "$area" ] && drawn=$(python3 "$xv_dir/x11-window-drawn.py" "$weston_window" --area "$area" 2>&1); then break; fi
    xv_viewer_running || xv_fail "osgrt-view exited before weston showed its first frame"
    if xv_past "$end"; then xv_fail "weston showed no frame of osgrt-view within $wait_s s (area ${area:-unknown}: ${drawn:-}; scene-graph.log)"; fi
    sleep 0.1
  done
  xv_say "osgrt-view's window at $position in weston's output; its area $area of weston's X window drawn: $drawn"
  grep -q 'GLFW 3\.3.* Wayland ' "$work/viewer.log" || xv_fail "osgrt-view did not run on GLFW's Wayland build"
  out=$(xdotool windowfocus --sync "$weston_window" 2>&1) || xv_fail "xdotool windowfocus failed: $out"
}

capture=shot
shots=0
# shot: press 'c' and wait for the next screenshot (the fork saves the Nth as CAPTURE_0_N.exr);
# sets shot to its path.
shot() {
  xv_keys c
  xv_wait_file $wait_s "$work" "${capture}_0_$shots.exr"
  shot=$xv_found
  shots=$((shots + 1))
}
# xv_keys sends to xv_window with XSendEvent; these are XTEST keys, to the focus (weston).
xv_keys() {
  out=$(xdotool key "$@" 2>&1) || xv_fail "xdotool key $* failed: $out"
  xv_say "keys: $*${out:+ (xdotool: $out)}"
}
plugin_key() { # plugin_key KEY SETTING: KEY, and the plugin's notice of the new setting
  xv_keys "$1"
  wait_log $wait_s "$work/viewer.log" "keys: .*$2"
}
# drag K: a left-button drag from the middle of a 320x240 window scaled by K (in X pixels, from
# origin_x,origin_y) as view-x11.sh's, pausing before the release so the trackball keeps no spin.
# osgGA stamps an event with the time osgrt-view reads it, once a frame: a release read in the
# same frame as the last motion looks like a fast one and throws the trackball into a spin, so
# the pause (1 s) is many frames long, and a drag comes only once the viewer has answered a 'c'
# (its first, slow frames are behind it).
drag() {
  k=$1
  at() { echo "$((origin_x + $1 * k)) $((origin_y + $2 * k))"; }
  # shellcheck disable=SC2046 # at prints two numbers
  out=$(xdotool mousemove $(at 150 110) mousemove $(at 160 120) mousedown 1 \
    mousemove $(at 180 125) mousemove $(at 200 130) mousemove $(at 230 140) sleep 1 mouseup 1 \
    mousemove 799 599 2>&1) || xv_fail "xdotool drag failed: $out"
  xv_say "dragged from $(at 160 120) to $(at 230 140) in weston's X window"
}
quit_viewer() {
  xv_quit 10
  grep -q 'GL errors detected: 0$' "$work/viewer.log" || xv_fail "osgrt-view detected GL errors"
}

case $case_name in
keys)
  start_weston 1
  start_viewer 320x240 -O depth=1 "$scene"
  shot; first=$shot
  plugin_key bracketright depth=2
  shot; deeper=$shot
  plugin_key bracketleft depth=1
  plugin_key r mode=fixed-all
  plugin_key r mode=shader-reflective
  shot; shader=$shot
  xv_keys shift+s
  wait_log $wait_s "$work/viewer.log" 'Stats report'
  quit_viewer
  render "$work/home.exr" 320x240 -O depth=1
  render "$work/depth2.exr" 320x240 -O depth=2
  render "$work/shader.exr" 320x240 -O "mode=shader-reflective depth=1"
  expect_same "$work/home.exr" "$first" "first screenshot against osgrt-render --home"
  expect_same "$work/depth2.exr" "$deeper" "after ']' against osgrt-render -O depth=2"
  expect_same "$work/shader.exr" "$shader" "after '[' 'r' 'r' against osgrt-render -O 'mode=shader-reflective depth=1'"
  ;;
fullscreen)
  start_weston 1
  start_viewer 320x240 "$scene"
  shot; first=$shot
  xv_keys f
  wait_log $wait_s "$work/viewer.log" "framebuffer resized to ${output_w}x$output_h"
  shot; full=$shot
  xv_keys f
  wait_log $wait_s "$work/viewer.log" 'framebuffer resized to 320x240'
  shot; back=$shot
  quit_viewer
  expect_size "$first" 320x240
  expect_size "$full" "${output_w}x$output_h"
  expect_size "$back" 320x240
  ;;
drag)
  start_weston 1
  start_viewer 320x240 "$scene"
  shot; first=$shot
  drag 1
  shot; dragged=$shot
  xv_keys space
  shot; home=$shot
  quit_viewer
  expect_changed "$first" "$dragged" "the drag"
  expect_same "$first" "$home" "space after the drag"
  ;;
scale2)
  start_weston 2
  start_viewer 320x240 "$scene"
  shot; first=$shot
  drag 2
  shot; hidpi=$shot
  quit_viewer
  stop_weston
  mv "$work/viewer.log" "$work/viewer-scale2.log"
  mv "$work/weston.log" "$work/weston-scale2.log"
  # A fresh X server too: on the first one, after its weston has gone, the second weston's
  # window did not always get the keyboard (some 'c' never reached osgrt-view).
  kill "$xv_xvfb_pid" 2>/dev/null || true
  wait "$xv_xvfb_pid" 2>/dev/null || true
  mv "$work/xvfb.log" "$work/xvfb-scale2.log"
  start_xvfb
  start_weston 1 $((output_w * 2))x$((output_h * 2))
  capture=lowdpi
  shots=0
  start_viewer 640x480 "$scene"
  shot; lowdpi_first=$shot
  drag 2
  shot; lowdpi=$shot
  quit_viewer
  render "$work/home.exr" 640x480
  expect_size "$first" 640x480
  expect_same "$work/home.exr" "$first" "scale 2: first screenshot against osgrt-render --home --size 640x480"
  expect_changed "$first" "$hidpi" "scale 2: the drag"
  expect_same "$lowdpi_first" "$first" "first screenshots at scale 2 and at scale 1"
  expect_same "$lowdpi" "$hidpi" "the drag at scale 2 against the same drag at scale 1"
  ;;
*)
  echo "view-wayland-input.sh: unknown case '$case_name'"
  exit 2
  ;;
esac
echo "PASS: $case_name"
