# Sourced (`xv_dir=DIR_OF_THIS_FILE; . "$xv_dir/xvfb-viewer.sh"`) by the tests that drive an
# osgviewer window: a private Xvfb server, one viewer at a time in it, keys sent with xdotool.
# Every wait is on something the test can see (the server's display number, the window mapped,
# a frame drawn in it, a file, the viewer's exit) and bounded; none is a fixed sleep, and no
# key is sent twice.
#
# Why keys wait for a drawn frame, not just for the mapped window: osgViewer's X11 window
# (GraphicsWindowX11) is mapped by setWindowDecoration() before the window selects key input,
# so a key sent as soon as the window is visible reaches no client; and Viewer::realize() then
# takes the input focus, whose FocusIn the first frame's event check answers by discarding
# every key already queued (flushKeyEvents()). A frame on screen comes after that first event
# check, so every key sent once a frame is drawn is handled. (On an idle 2-core machine the
# first 'c', sent as soon as the window was visible, was lost in 13 of 30 runs.)
#
# The caller sets `work` (a directory for the logs), `xv_dir` and `set -eu`, and calls
# xv_cleanup on exit; `xv_class` names the viewer's X11 window class when it is not osgViewer's
# (osgrt-view's GLFW window is class osgrt-view). Then:
#   xv_require_tools                     exit 77 (skipped) when Xvfb, xdotool, ... is missing
#   xv_start_xvfb CAP_S                  a server capped at CAP_S seconds; exports DISPLAY
#   xv_start_viewer LOG DIR CAP_S CMD... CMD in DIR (output to LOG), capped at CAP_S seconds
#   xv_wait_drawn SECONDS                its window mapped and a frame drawn; sets xv_window
#   xv_keys KEY...                       xdotool key names, sent to the window in order
#   xv_wait_file SECONDS DIR GLOB...     a non-empty DIR/GLOB appears; sets xv_found
#   xv_quit SECONDS                      Escape; the viewer must exit 0 within SECONDS
#   xv_fail MESSAGE                      prints MESSAGE and everything seen (below), exits 1
# What xv_fail prints: whether the viewer runs or its exit status, whether Xvfb runs, the input
# focus, the viewer windows and whether one shows a frame, every file in $work with its size,
# and every $work/*.log: the viewer's output, xdotool's errors and Xvfb's log.

: "${xv_dir:?set xv_dir to the directory of xvfb-viewer.sh before sourcing it}"
: "${work:?set work to the test's directory before sourcing xvfb-viewer.sh}"
xv_t0=$(date +%s.%N)
xv_xvfb_pid=""
xv_viewer_pid=""
xv_viewer_log=""
xv_window=""
xv_found=""
xv_class=${xv_class:-osgViewer}

xv_elapsed() { awk -v a="$xv_t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }
xv_say() { echo "[$(xv_elapsed) s] $*"; }
# xv_deadline SECONDS: the time (date +%s) a wait of SECONDS from now ends at.
xv_deadline() { echo $(($(date +%s) + $1)); }
xv_past() { [ "$(date +%s)" -ge "$1" ]; }
xv_viewer_running() { [ -n "$xv_viewer_pid" ] && kill -0 "$xv_viewer_pid" 2>/dev/null; }

xv_require_tools() {
  for tool in Xvfb xdotool timeout python3; do
    command -v $tool >/dev/null 2>&1 || {
      echo "skipped: $tool is not installed (tools/install-deps.sh)"
      exit 77
    }
  done
}

xv_cleanup() {
  [ -z "$xv_viewer_pid" ] || kill "$xv_viewer_pid" 2>/dev/null || true
  [ -z "$xv_xvfb_pid" ] || kill "$xv_xvfb_pid" 2>/dev/null || true
}

# xv_show_stacks: where each process under the viewer's time cap is (state, threads and, with
# gdb installed, every thread's stack): a viewer that is alive but shows no window is waiting
# somewhere, and this is the only place that says where.
xv_show_stacks() {
  for pid in $(pgrep -P "$xv_viewer_pid" 2>/dev/null); do
    echo "  process $pid: $(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null)"
    grep -E '^(State|Threads):' "/proc/$pid/status" 2>/dev/null | sed 's/^/    /'
    if command -v gdb >/dev/null 2>&1; then
      timeout 30 gdb -p "$pid" -batch -ex 'thread apply all bt 15' 2>/dev/null |
        grep -E '^(Thread|#)' | sed 's/^/    /'
    fi
  done
}

xv_fail() {
  echo "FAIL: $*"
  echo "---- what the test saw, $(xv_elapsed) s after it started"
  if [ -n "$xv_viewer_pid" ]; then
    if kill -0 "$xv_viewer_pid" 2>/dev/null; then
      echo "viewer: pid $xv_viewer_pid still running"
      xv_show_stacks
    else
      status=0
      wait "$xv_viewer_pid" 2>/dev/null || status=$?
      echo "viewer: exited with status $status (124: stopped by its time cap)"
    fi
  fi
  if [ -n "$xv_xvfb_pid" ] && kill -0 "$xv_xvfb_pid" 2>/dev/null; then
    echo "Xvfb: pid $xv_xvfb_pid running on ${DISPLAY:-(no display yet)}"
    if [ -n "${DISPLAY:-}" ]; then
      echo "input focus: $(xdotool getwindowfocus 2>&1 | tr '\n' ' ')"
      echo "$xv_class windows: $(xdotool search --class "$xv_class" 2>&1 | tr '\n' ' ')"
      echo "  of them mapped: $(xdotool search --onlyvisible --class "$xv_class" 2>&1 | tr '\n' ' ')"
      echo "top-level windows:"
      xwininfo -root -children 2>&1 | sed -n '/child/,$p' | sed 's/^/  /'
      [ -z "$xv_window" ] ||
        echo "window $xv_window: $(python3 "$xv_dir/x11-window-drawn.py" "$xv_window" 2>&1)"
    fi
  else
    echo "Xvfb: not running"
  fi
  echo "---- files in $work"
  (cd "$work" && find . -type f -exec ls -l {} +) | sed 's/^/  /'
  for log in "$work"/*.log; do
    [ -f "$log" ] || continue
    echo "---- $log"
    sed 's/^/  /' "$log"
  done
  exit 1
}

xv_start_xvfb() {
  # -displayfd: the server picks a free display number itself (binding its sockets decides, so
  # servers started together cannot collide) and writes it to fd 3 once it accepts clients.
  # -noreset: by default an X server resets when its last client disconnects, and every
  # xdotool call below is a client that connects and leaves; a viewer connecting during such a
  # reset is refused ("Unable to open display", after which osgViewer falls back to a
  # full-screen window) or left waiting (xvfb_server_survives_client_churn.sh tests it).
  timeout "$1" Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp -noreset \
    3>"$work/display" >"$work/xvfb.log" 2>&1 &
  xv_xvfb_pid=$!
  end=$(xv_deadline 10)
  until grep -qx '[0-9][0-9]*' "$work/display" 2>/dev/null; do
    kill -0 "$xv_xvfb_pid" 2>/dev/null || xv_fail "Xvfb exited before reporting its display"
    if xv_past "$end"; then xv_fail "Xvfb reported no display within 10 s"; fi
    sleep 0.1
  done
  DISPLAY=:$(cat "$work/display")
  export DISPLAY
  xv_say "Xvfb (pid $xv_xvfb_pid) on $DISPLAY"
}

xv_start_viewer() {
  xv_viewer_log=$1
  dir=$2
  cap=$3
  shift 3
  (cd "$dir" && exec timeout "$cap" "$@") >"$xv_viewer_log" 2>&1 &
  xv_viewer_pid=$!
  xv_window=""
  xv_say "viewer (pid $xv_viewer_pid, in $dir): $*"
}

xv_wait_drawn() {
  end=$(xv_deadline "$1")
  while [ -z "$xv_window" ]; do
    xv_viewer_running || xv_fail "the viewer exited before its window was mapped"
    if xv_past "$end"; then xv_fail "no viewer window mapped within $1 s"; fi
    xv_window=$(xdotool search --onlyvisible --class "$xv_class" 2>>"$work/xdotool.log" |
      head -n 1) || true
    [ -n "$xv_window" ] || sleep 0.1
  done
  xv_say "window $xv_window mapped"
  until drawn=$(python3 "$xv_dir/x11-window-drawn.py" "$xv_window" 2>&1); do
    xv_viewer_running || xv_fail "the viewer exited before drawing a frame ($drawn)"
    if xv_past "$end"; then xv_fail "no frame drawn in window $xv_window within $1 s ($drawn)"; fi
    sleep 0.1
  done
  xv_say "frame drawn: $drawn; input focus $(xdotool getwindowfocus 2>&1 | tr '\n' ' ')"
}

xv_keys() {
  out=$(xdotool key --window "$xv_window" "$@" 2>&1) || xv_fail "xdotool key $* failed: $out"
  xv_say "keys: $*${out:+ (xdotool: $out)}"
}

xv_wait_file() {
  secs=$1
  dir=$2
  shift 2
  end=$(xv_deadline "$secs")
  xv_found=""
  while :; do
    for pattern in "$@"; do
      for f in "$dir"/$pattern; do
        if [ -s "$f" ]; then xv_found=$f; fi
      done
    done
    if [ -n "$xv_found" ]; then break; fi
    xv_viewer_running || xv_fail "the viewer exited before writing $*"
    if xv_past "$end"; then xv_fail "no file $* in $dir within $secs s"; fi
    sleep 0.1
  done
  # The viewer writes the file in its draw thread and exits only after that thread has
  # finished, so readers wait for xv_quit, not for the size to settle.
  xv_say "file appeared: ${xv_found#"$dir"/}"
}

xv_quit() {
  xv_keys Escape
  end=$(xv_deadline "$1")
  while xv_viewer_running; do
    if xv_past "$end"; then xv_fail "the viewer did not exit within $1 s of Escape"; fi
    sleep 0.1
  done
  status=0
  wait "$xv_viewer_pid" || status=$?
  xv_viewer_pid=""
  [ $status -eq 0 ] || xv_fail "the viewer exited with status $status"
  xv_say "viewer exited 0"
}
