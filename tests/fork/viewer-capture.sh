#!/bin/sh
# Runs an osgviewer binary on a scene in a 320x240 window on a private Xvfb server, presses 'c'
# (osgViewer::ScreenCaptureHandler's key) once the window is mapped, waits until a file
# matching one of PATTERNs appears, presses Escape and requires the viewer to exit 0 in time.
# The viewer runs with OSG_SCREEN_CAPTURE_FILE=WORK_DIR/shot.exr in WORK_DIR/cwd, where a
# handler that ignores the variable writes its default screen_shot_<context>_<n>.jpg.
# Every wait is bounded and `timeout` caps Xvfb and the viewer too, so nothing outlives the
# test even if this script is killed without a chance to clean up.
# Usage: viewer-capture.sh VIEWER SCENE WORK_DIR PATTERN...
#   PATTERN: a glob relative to WORK_DIR, e.g. 'shot_*.exr' or 'cwd/screen_shot_*'
# Exit status: 0 a file appeared and the viewer exited 0; 1 otherwise; 77 Xvfb or xdotool
# missing.
set -eu

viewer=$1
scene=$2
work=$3
shift 3

window_wait_s=30
capture_wait_s=20
exit_wait_s=10
cap_s=75 # > the sum of the waits above, < the test's CTest timeout

for tool in Xvfb xdotool timeout; do
  command -v $tool >/dev/null 2>&1 || { echo "skipped: $tool is not installed (tools/install-deps.sh)"; exit 77; }
done
mkdir -p "$work/cwd"

xvfb_pid=""
viewer_pid=""
cleanup() {
  [ -z "$viewer_pid" ] || kill "$viewer_pid" 2>/dev/null || true
  [ -z "$xvfb_pid" ] || kill "$xvfb_pid" 2>/dev/null || true
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

# ticks SECONDS: the number of 0.25 s polls in SECONDS.
ticks() { echo $(($1 * 4)); }

# -displayfd lets Xvfb pick a free display number and report it on fd 3.
timeout "$cap_s" Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp \
  3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
n=0
while [ ! -s "$work/display" ]; do
  n=$((n + 1))
  if [ $n -gt "$(ticks 10)" ] || ! kill -0 "$xvfb_pid" 2>/dev/null; then
    echo "FAIL: Xvfb did not start:"
    sed 's/^/  /' "$work/xvfb.log"
    exit 1
  fi
  sleep 0.25
done
DISPLAY=:$(head -n 1 "$work/display")
export DISPLAY
echo "Xvfb on $DISPLAY; $viewer $scene"

(cd "$work/cwd" && OSG_SCREEN_CAPTURE_FILE="$work/shot.exr" exec timeout "$cap_s" \
  "$viewer" --window 0 0 320 240 "$scene") >"$work/viewer.log" 2>&1 &
viewer_pid=$!

viewer_failed() {
  echo "FAIL: $*; viewer output:"
  sed 's/^/  /' "$work/viewer.log"
  exit 1
}

# The window appears once the viewer has a GL context; software GL can take a while.
window=""
n=0
while [ -z "$window" ]; do
  kill -0 "$viewer_pid" 2>/dev/null || viewer_failed "the viewer exited before opening a window"
  n=$((n + 1))
  [ $n -le "$(ticks $window_wait_s)" ] || viewer_failed "no viewer window within ${window_wait_s}s"
  window=$(xdotool search --onlyvisible --class osgViewer 2>/dev/null | head -n 1 || true)
  [ -n "$window" ] || sleep 0.25
done
echo "window $window mapped after about $((n / 4))s; pressing c"
xdotool key --window "$window" c

found=""
n=0
while [ -z "$found" ]; do
  for pattern in "$@"; do
    for f in "$work"/$pattern; do
      [ -s "$f" ] && found="$f"
    done
  done
  [ -z "$found" ] || break
  kill -0 "$viewer_pid" 2>/dev/null || viewer_failed "the viewer exited before capturing"
  n=$((n + 1))
  [ $n -le "$(ticks $capture_wait_s)" ] || viewer_failed "no capture file ($*) within ${capture_wait_s}s"
  # One more press half way, in case the first arrived before the viewer's event handling.
  if [ $n -eq "$(ticks $((capture_wait_s / 2)))" ]; then
    echo "note: nothing captured yet, pressing c again"
    xdotool key --window "$window" c
  fi
  sleep 0.25
done
echo "capture file appeared: ${found#"$work"/}; pressing Escape"
xdotool key --window "$window" Escape

n=0
while kill -0 "$viewer_pid" 2>/dev/null; do
  n=$((n + 1))
  if [ $n -gt "$(ticks $exit_wait_s)" ]; then
    kill "$viewer_pid" 2>/dev/null || true
    viewer_failed "the viewer did not exit within ${exit_wait_s}s of Escape (killed)"
  fi
  sleep 0.25
done
rc=0
wait "$viewer_pid" || rc=$?
viewer_pid=""
[ $rc -eq 0 ] || viewer_failed "the viewer exited with status $rc"
echo "viewer exited 0; files written:"
(cd "$work" && find . -path ./cwd -prune -o -type f -newer display -print; find cwd -type f) |
  sed 's|^\./||; s/^/  /'
