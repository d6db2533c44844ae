#!/bin/sh
# Installs every Debian package the project needs to build the OSG fork, the
# project's own targets and to run the test suite. Idempotent; uses sudo when
# not run as root. A test whose tool or library is missing skips, and tools/test.sh
# fails on a skip the allow-list does not name: whatever a test checks for is listed
# here (tests/runner/README.md names each skip and its package).
set -eu
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
here=$(cd "$(dirname "$0")" && pwd)

PACKAGES="
  build-essential cmake ninja-build ccache pkg-config quilt dpkg-dev patch
  libgl-dev libgl1-mesa-dev libx11-dev libxext-dev libxrandr-dev libxinerama-dev
  zlib1g-dev libpng-dev libjpeg-dev libfreetype-dev libopenexr-dev libimath-dev

  libosmesa6-dev libegl-dev libegl-mesa0 libgmp-dev
  xvfb xauth xdotool x11-utils gdb clang-format binutils xz-utils git
  clang libclang-rt-14-dev llvm libembree-dev python3 python3-matplotlib python3-numpy python3-venv
  openimageio-tools chromium
  libglfw3-dev weston python3-xlib
  libopenscenegraph-dev libopenscenegraph161 openscenegraph
"

missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
done

sh "$here/enable-deb-src.sh"
if [ -n "$missing" ]; then
  echo "install-deps: installing:$missing"
  $SUDO apt-get update -q
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
elif ! apt-get indextargets --format '$(CREATED_BY)' 2>/dev/null | grep -qx Sources ||
     [ -z "$(ls /var/lib/apt/lists/*Sources* 2>/dev/null)" ]; then
  $SUDO apt-get update -q
fi

# NVIDIA's reference FLIP implementation (flip-evaluator on PyPI, with the numpy its Python API
# needs) for tests/flip, which holds reference/flip to it: a test dependency only, so into a
# virtual environment of the project's cache, never system-wide. Debian's python3 (3.11 on
# Debian 12), for which PyPI has flip-evaluator's manylinux wheel.
flip_venv="$HOME/.cache/osgraytrace/venv-flip"
if ! "$flip_venv/bin/python3" -c 'import importlib.metadata as m, numpy, flip_evaluator
assert m.version("flip-evaluator") == "1.7"' 2>/dev/null; then
  echo "install-deps: installing flip-evaluator 1.7 into $flip_venv"
  rm -rf "$flip_venv"
  if ! { /usr/bin/python3 -m venv "$flip_venv" &&
         "$flip_venv/bin/pip" install -q flip-evaluator==1.7 numpy==2.4.6; }; then
    echo "install-deps: WARNING: could not install flip-evaluator; reference.flip_* tests will fail" >&2
  fi
fi

# GLFW's Wayland build for the osgrt-view Wayland tests (tests/view): Debian's libglfw3-wayland
# ships the same libglfw.so.3 as the X11 build libglfw3-dev needs, so installing it would replace
# the library the project links. Only the .deb is downloaded, into the project's cache, and the
# tests unpack it with dpkg -x and load it through LD_LIBRARY_PATH.
glfw_wayland_dir="$HOME/.cache/osgraytrace/glfw-wayland"
if [ -z "$(ls "$glfw_wayland_dir"/libglfw3-wayland_*.deb 2>/dev/null)" ]; then
  echo "install-deps: downloading libglfw3-wayland into $glfw_wayland_dir"
  mkdir -p "$glfw_wayland_dir"
  if ! (cd "$glfw_wayland_dir" && apt-get download -q libglfw3-wayland); then
    echo "install-deps: WARNING: could not download libglfw3-wayland; view.wayland_* tests will fail" >&2
  fi
fi
