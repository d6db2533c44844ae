#!/bin/sh
# The patched OSG packages and this project's packages on a clean system:
# creates a minimal bookworm root with mmdebstrap (Debian's packages only, from
# the mirrors this machine's apt uses), offers the .debs of
# packaging/build-osg-debs.sh there as a local apt repository, and runs
# packaging/clean-system/inside-root.sh in it (install with apt, build this
# project's packages against the patched -dev, render headless and in
# osgviewer). Then compares the pictures made there with this checkout's own
# renders (build/bin/osgrt-render on the fork) through build/bin/osgrt-diff.
# Nothing is built or installed on the host, whose stock OSG the
# *_stock_osg_* tests need.
#
# Usage: packaging/clean-system-test.sh [RESULTS_DIR]
#   RESULTS_DIR (default build/clean-system) receives the root's results and
#   summary.txt. Needs root (mmdebstrap's root mode mounts /proc, /sys, /dev
#   in the new root) and the committed tree: the root builds `git archive HEAD`.
set -eu

repo=$(cd "$(dirname "$0")/.." && pwd)
sh "$repo/packaging/install-packaging-deps.sh"
results=${1:-$repo/build/clean-system}
build=${OSGRT_BUILD_DIR:-$repo/build}
# compare-with-checkout.sh's tools, checked before the long run in the root.
for tool in "$build/bin/osgrt-render" "$build/bin/osgrt-diff" "$build/bin/image_difference_check"; do
  [ -x "$tool" ] || { echo "clean-system-test: $tool is missing: run sh tools/configure-and-build.sh first" >&2; exit 1; }
done
command -v mmdebstrap >/dev/null || { echo "clean-system-test: mmdebstrap is missing (tools/install-deps.sh)" >&2; exit 1; }

debs=$(sh "$repo/packaging/build-osg-debs.sh" | tail -n 1)
. "$debs/build-info"

work=$(mktemp -d "${TMPDIR:-/var/tmp}/osgrt-clean-system.XXXXXX")
trap 'rm -rf "$work"' EXIT
trap 'exit 1' INT TERM HUP

# The local repository: the runtime and -dev packages (debug symbols stay out:
# nothing installs them, and they are half the size).
mkdir -p "$work/repo"
for deb in "$debs"/*.deb; do
  case $deb in *-dbgsym_*) ;; *) cp "$deb" "$work/repo/" ;; esac
done
(cd "$work/repo" && dpkg-scanpackages --multiversion . >Packages 2>/dev/null)
echo "$deb_version" >"$work/repo/deb-version"
git -C "$repo" archive --format=tar --prefix=src/ HEAD >"$work/project.tar"

# The mirrors of this machine's apt configuration, so the root uses the same
# archive (and the repo names no host).
mirrors=$(apt-get indextargets --format '$(REPO_URI) $(RELEASE)' 'Identifier: Packages' |
  sort -u | awk '$2 ~ /^bookworm/ { printf "deb %s %s main\n", $1, $2 }')
[ -n "$mirrors" ] || { echo "clean-system-test: no bookworm mirror in this machine's apt sources" >&2; exit 1; }
echo "clean-system-test: mirrors:"
echo "$mirrors" | sed 's/^/  /'

start=$(date +%s)
echo "$mirrors" | mmdebstrap --mode=root --variant=apt --include=ca-certificates,dpkg-dev \
  --customize-hook="mkdir -p \"\$1/srv/osgrt-repo\" \"\$1/srv/results\"" \
  --customize-hook="sync-in $work/repo /srv/osgrt-repo" \
  --customize-hook="tar-in $work/project.tar /srv" \
  --customize-hook="copy-in $repo/packaging/clean-system/inside-root.sh /srv" \
  --customize-hook="chroot \"\$1\" sh /srv/inside-root.sh" \
  --customize-hook="sync-out /srv/results $work/results" \
  bookworm "$work/root.tar" - || {
  echo "clean-system-test: FAIL: the run in the clean root failed (output above)" >&2
  exit 1
}
seconds=$(( $(date +%s) - start ))

rm -rf "$results"
mkdir -p "$results"
cp -r "$work/results/." "$results/"
echo "clean_system_seconds=$seconds" >>"$results/timings"

sh "$repo/packaging/clean-system/compare-with-checkout.sh" "$results"
