#!/bin/sh
# Runs osgrt-view on Wayland: a private weston on its headless backend (pixman renderer, its
# default: the compositor needs no GL; the client renders with Mesa's EGL on llvmpipe and hands
# over shared-memory buffers), a private socket in a private XDG_RUNTIME_DIR, and GLFW's Wayland
# build (Debian's libglfw3-wayland, the same libglfw.so.3 as the X11 build) unpacked from the
# .deb tools/install-deps.sh downloaded into the cache, loaded through LD_LIBRARY_PATH.
# Weston's headless backend has no seat, so nothing can type into the window: what needs input
# (keys, the pointer, weston --scale=2) is view-wayland-input.sh's, on weston's X11 backend.
# Usage: view-wayland.sh CASE
#   match       --screenshot of a 320x240 window equals osgrt-render --home within 2/255
# Exit status: 0 passed, 1 failed, 77 weston or the .deb missing.
set -eu

case_name=$1
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
bin=${OSGRT_BINARY_DIR:?}/bin
same=0.00784 # as view-x11.sh: RGBA8 window against a float render
scene="$source_dir/scenes/default.osgt.raytrace"
wait_s=30
cap_s=100

deb=$(ls "$HOME"/.cache/osgraytrace/glfw-wayland/libglfw3-wayland_*.deb 2>/dev/null | tail -n 1)
command -v weston >/dev/null 2>&1 || { echo "skipped: weston missing (tools/install-deps.sh)"; exit 77; }
[ -n "$deb" ] || { echo "skipped: no libglfw3-wayland .deb in ~/.cache/osgraytrace/glfw-wayland (tools/install-deps.sh)"; exit 77; }

work=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-view-wl.XXXXXX")
weston_pid=""
viewer_pid=""
cleanup() {
  [ -z "$viewer_pid" ] || kill "$viewer_pid" 2>/dev/null || true
  [ -z "$weston_pid" ] || kill "$weston_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
t0=$(date +%s)
say() { echo "[$(($(date +%s) - t0)) s] $*"; }
fail() {
  echo "FAIL: $*"
  for log in "$work"/*.log; do
    [ -f "$log" ] || continue
    echo "---- $log"
    sed 's/^/  /' "$log"
  done
  exit 1
}
deadline() { echo $(($(date +%s) + $1)); }
# wait_log SECONDS LOG PATTERN
wait_log() {
  end=$(deadline "$1")
  until grep -qE "$3" "$2"; do
    if [ -n "$viewer_pid" ] && ! kill -0 "$viewer_pid" 2>/dev/null; then fail "osgrt-view exited before printing '$3'"; fi
    [ "$(date +%s)" -lt "$end" ] || fail "no '$3' in $(basename "$2") within $1 s"
    sleep 0.1
  done
  say "$(basename "$2"): $(grep -E "$3" "$2" | tail -n 1)"
}
size_of() { iinfo "$1" | sed -n 's/^[^:]*: *\([0-9]*\) *x *\([0-9]*\),.*/\1x\2/p'; }
expect_size() {
  got=$(size_of "$1")
  [ "$got" = "$2" ] || fail "$(basename "$1") is $got, expected $2"
  say "$(basename "$1") is $got, as expected"
}
expect_same() { # expect_same RENDER SHOT
  "$bin/osgrt-diff" "$1" "$2" --fail $same >"$work/diff.out" 2>&1 ||
    { cat "$work/diff.out"; fail "$(basename "$2") differs from osgrt-render's $(basename "$1") by more than $same"; }
  say "$(basename "$2") equals osgrt-render's $(basename "$1") within $same: $(grep -o 'max-abs [^,]*' "$work/diff.out")"
}
render() { # render OUT SIZE
  "$bin/osgrt-render" "$scene" --home --size "$2" -o "$1" >"$work/render.out" 2>&1 ||
    { cat "$work/render.out"; fail "osgrt-render failed"; }
}

dpkg -x "$deb" "$work/glfw"
glfw_dir=$(dirname "$(find "$work/glfw" -name 'libglfw.so.3' | head -n 1)")
[ -f "$glfw_dir/libglfw.so.3" ] || fail "no libglfw.so.3 in $deb"

mkdir -m 700 "$work/runtime"
export XDG_RUNTIME_DIR="$work/runtime"
socket=osgrt-wayland
# --idle-time=0: never blank the output (the default 300 s would stop repaints in long runs).
timeout $cap_s weston --backend=headless-backend.so --socket=$socket --width=800 --height=600 \
  --idle-time=0 --no-config >"$work/weston.log" 2>&1 &
weston_pid=$!
wait_log $wait_s "$work/weston.log" "launching '.*weston-desktop-shell'"
[ -S "$XDG_RUNTIME_DIR/$socket" ] || fail "weston made no socket $XDG_RUNTIME_DIR/$socket"
say "weston (pid $weston_pid) on $socket, output 800x600"

# start_viewer ARGUMENT...: osgrt-view on the Wayland socket, X11 out of its reach.
start_viewer() {
  # shellcheck disable=SC2086 # OSGRT_VIEW_PRELOAD: see CMakeLists.txt; no blanks in it
  (cd "$work" && exec env -u DISPLAY WAYLAND_DISPLAY=$socket LD_LIBRARY_PATH="$glfw_dir" \
    ${OSGRT_VIEW_PRELOAD:+LD_PRELOAD=$OSGRT_VIEW_PRELOAD} \
    timeout $cap_s "$bin/osgrt-view" "$@") \
    >"$work/viewer.log" 2>&1 &
  viewer_pid=$!
  say "osgrt-view (pid $viewer_pid): $*"
}
finish_viewer() {
  end=$(deadline 10)
  while kill -0 "$viewer_pid" 2>/dev/null; do
    [ "$(date +%s)" -lt "$end" ] || fail "osgrt-view did not exit within 10 s"
    sleep 0.1
  done
  status=0
  wait "$viewer_pid" || status=$?
  viewer_pid=""
  [ $status -eq 0 ] || fail "osgrt-view exited with status $status"
  grep -q 'GLFW 3\.3.* Wayland ' "$work/viewer.log" || fail "osgrt-view did not run on GLFW's Wayland build"
  grep -q 'GL errors detected: 0$' "$work/viewer.log" || fail "osgrt-view detected GL errors"
  say "osgrt-view exited 0 on Wayland with no GL errors"
}

case $case_name in
match)
  start_viewer "$scene" --size 320x240 --screenshot "$work/view.exr" --frames 2 --strict
  finish_viewer
  render "$work/render.exr" 320x240
  expect_size "$work/view.exr" 320x240
  expect_same "$work/render.exr" "$work/view.exr"
  ;;
*)
  echo "view-wayland.sh: unknown case '$case_name'"
  exit 2
  ;;
esac
echo "PASS: $case_name"
