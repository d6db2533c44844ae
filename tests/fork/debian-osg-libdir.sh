#!/bin/sh
# Prints the directory holding Debian's OpenSceneGraph libraries (libosgDB.so.161 from the
# package libopenscenegraph161), for the tests that compare the fork with Debian's build.
# Exits 77 (skip) when Debian's OpenSceneGraph is not installed.
set -eu

lib=$(dpkg -L libopenscenegraph161 2>/dev/null | grep '/libosgDB\.so\.161$' | head -n 1 || true)
if [ -z "$lib" ] || [ ! -e "$lib" ]; then
  echo "skipped: Debian's OpenSceneGraph (package libopenscenegraph161) is not installed" >&2
  exit 77
fi
dirname "$lib"
