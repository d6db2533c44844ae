#!/bin/sh
# osgrt-view's GL is the window's, never OSMesa's: no libOSMesa in its NEEDED list nor in the
# libraries it loads (ldd), and at run time on Xvfb it reports a GLX context, glGetString
# resolved from GLVND (libOpenGL/libGL), libOSMesa not mapped, and the GL vendor and renderer
# that a GLX client of the same server gets (osgrt-view with the window's context is that
# client; OSMesa's strings would be the same on llvmpipe, so the library checks decide).
# Usage: view_uses_window_gl_not_osmesa.sh OSGRT_VIEW
set -eu
view=$1
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}

needed=$(readelf -d "$view" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | tr '\n' ' ')
echo "NEEDED: $needed"
case " $needed " in *libOSMesa*) echo "FAIL: $view links libOSMesa"; exit 1 ;; esac
case " $needed " in *libglfw*) ;; *) echo "FAIL: $view does not link libglfw"; exit 1 ;; esac
if ldd "$view" | grep -q libOSMesa; then
  echo "FAIL: $view loads libOSMesa through a dependency:"; ldd "$view" | grep libOSMesa; exit 1
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-view-gl.XXXXXX")
xv_dir="$source_dir/tests/fork"
. "$xv_dir/xvfb-viewer.sh"
xv_require_tools
trap 'xv_cleanup; rm -rf "$work"' EXIT
trap 'exit 1' INT TERM HUP
xv_start_xvfb 60
# shellcheck disable=SC2086 # OSGRT_VIEW_PRELOAD: see CMakeLists.txt; no blanks in it
timeout 50 env ${OSGRT_VIEW_PRELOAD:+LD_PRELOAD=$OSGRT_VIEW_PRELOAD} "$view" "$source_dir/scenes/lit-quad.osgt" --size 64x48 --screenshot "$work/shot.exr" \
  >"$work/view.log" 2>&1 || { cat "$work/view.log"; xv_fail "osgrt-view failed"; }
cat "$work/view.log"
status=0
grep -q 'GLFW 3\.3.* X11 .*context through the native API (GLX' "$work/view.log" ||
  { echo "FAIL: not a GLX context of GLFW's X11 build"; status=1; }
grep -Eq 'GL entry points: .*/lib(OpenGL|GL)\.so\.[0-9]+, libOSMesa loaded: no$' "$work/view.log" ||
  { echo "FAIL: glGetString does not come from GLVND, or libOSMesa is loaded"; status=1; }
grep -q 'GL_RENDERER: llvmpipe' "$work/view.log" ||
  { echo "FAIL: Xvfb's GLX renders with Mesa's llvmpipe; osgrt-view reports another renderer"; status=1; }
[ $status -eq 0 ] && echo "PASS: osgrt-view renders through the window's GLX context"
exit $status
