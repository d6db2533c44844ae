#!/bin/sh
# osgrt-view refuses bad input with osgrt-render's exit statuses and one stderr line of its own
# naming the file and the problem (osgDB's "Error reading file" warning may come before it), never a crash or a hang (each run is capped at 20 s): a missing scene
# (3), a file that loads as nothing (4), the second of two files missing (3), a screenshot
# that cannot be written (7), no display to open a window on (5).
# Usage: view_refuses_bad_input.sh OSGRT_VIEW
set -u
view=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-view-bad.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
here=$(cd "$(dirname "$0")" && pwd)
scene="${OSGRT_SOURCE_DIR:-$here/../..}/scenes/lit-quad.osgt"
printf 'not a scene\n' >"$work/garbage.osgt"
failures=0

# expect STATUS PATTERN ARGUMENT...: exit STATUS and exactly one osgrt-view stderr line, matching
# PATTERN, and nothing else but osgDB's reading error.
expect() {
  want=$1 pattern=$2
  shift 2
  env -u DISPLAY -u WAYLAND_DISPLAY timeout 20 "$view" "$@" >/dev/null 2>"$work/err"
  code=$?
  message=$(grep '^osgrt-view: ' "$work/err")
  if [ $code -ne "$want" ]; then
    echo "FAIL: osgrt-view $*: exit $code, not $want: $message"; failures=$((failures + 1))
  elif [ "$(grep -c '^osgrt-view: ' "$work/err")" -ne 1 ] ||
       grep -v -e '^osgrt-view: ' -e '^Error reading file ' "$work/err" | grep -q .; then
    echo "FAIL: osgrt-view $*: not one message: $message"; failures=$((failures + 1))
  elif ! printf '%s\n' "$message" | grep -Eq -- "$pattern"; then
    echo "FAIL: osgrt-view $*: '$message' does not match /$pattern/"; failures=$((failures + 1))
  else
    echo "ok:   exit $code: $message"
  fi
}

expect 3 "^osgrt-view: .*$work/missing\.osgt" "$work/missing.osgt"
expect 4 "^osgrt-view: .*$work/garbage\.osgt" "$work/garbage.osgt"
expect 3 "^osgrt-view: .*$work/missing\.obj" "$scene" "$work/missing.obj"
expect 7 "^osgrt-view: .*$work/no-such-dir/shot\.exr" "$scene" --screenshot "$work/no-such-dir/shot.exr"
expect 5 "^osgrt-view: cannot initialise GLFW" "$scene"
expect 2 "^osgrt-view: no scene file given" --size 10x10
[ $failures -eq 0 ] && echo "PASS"
exit $failures
