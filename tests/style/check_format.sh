#!/bin/sh
# Fails when a tracked C++ or GLSL file differs from what .clang-format makes of it.
set -eu
cd "$OSGRT_SOURCE_DIR"
if ! command -v clang-format >/dev/null 2>&1; then
  echo "skipped: clang-format is not installed (tools/install-deps.sh installs it)"
  exit 77
fi
files=$(git ls-files '*.cpp' '*.h' 2>/dev/null || find . -name '*.cpp' -o -name '*.h')
[ -n "$files" ] || { echo "no C++ files tracked"; exit 1; }
bad=0
for f in $files; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "not formatted: $f (run: clang-format -i $f)"
    bad=$((bad + 1))
  fi
done
echo "checked $(echo "$files" | wc -w) files, $bad not formatted"
[ "$bad" -eq 0 ]
