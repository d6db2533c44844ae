#!/bin/sh
# Runs inside the minimal bookworm root that packaging/clean-system-test.sh
# creates, as root: installs the patched OSG packages from the local
# repository /srv/osgrt-repo through apt (dependencies from Debian), builds
# this project's packages from /srv/src against the patched -dev, installs
# them, and renders headless and in osgviewer. Writes /srv/results.
set -eu

results=/srv/results
mkdir -p "$results"
export DEBIAN_FRONTEND=noninteractive
step() { echo "== $*"; echo "$*" >>"$results/steps"; }

step "apt: the local repository of the patched OSG packages"
echo "deb [trusted=yes] file:/srv/osgrt-repo ./" >/etc/apt/sources.list.d/osgrt-local.list
apt-get update -q
apt-cache policy libopenscenegraph161 >"$results/policy.txt"

step "apt: installing the patched OSG packages"
apt-get install -y -q libopenscenegraph161 libopenscenegraph-dev openscenegraph \
  openscenegraph-plugin-exr
dpkg-query -W -f '${Package} ${Version}\n' libopenthreads21 libopenscenegraph161 \
  libopenscenegraph-dev openscenegraph openscenegraph-plugin-exr >"$results/osg-versions.txt"
cat "$results/osg-versions.txt"
expected=$(cat /srv/osgrt-repo/deb-version)
while read -r package version; do
  [ "$version" = "$expected" ] || { echo "FAIL: $package $version is not the patched $expected"; exit 1; }
done <"$results/osg-versions.txt"

step "smoke: osgversion, osgconv --formats, the exr plugin"
osgversion | tee "$results/osgversion.txt"
osgconv --format exr >"$results/osgconv-exr.txt" 2>&1 || true
grep -q 'exr' "$results/osgconv-exr.txt" || { cat "$results/osgconv-exr.txt"; echo "FAIL: no exr plugin"; exit 1; }

step "build: this project's packages against the patched -dev"
apt-get install -y -q build-essential devscripts equivs
cd /srv/src
mk-build-deps --install --remove --tool 'apt-get -y -q --no-install-recommends' debian/control
start=$(date +%s)
DEB_BUILD_OPTIONS="parallel=$(nproc)" dpkg-buildpackage -b -uc -us >"$results/project-build.log" 2>&1 ||
  { tail -n 80 "$results/project-build.log"; echo "FAIL: dpkg-buildpackage"; exit 1; }
echo "project_build_seconds=$(( $(date +%s) - start ))" >>"$results/timings"
ls ../*.deb | tee "$results/project-debs.txt"

step "apt: installing this project's packages"
apt-get install -y -q ../*.deb
dpkg-query -W -f '${Package} ${Version} ${Depends}\n' $(dpkg-deb -f ../*.deb Package 2>/dev/null | sort -u) \
  >"$results/project-versions.txt" 2>/dev/null || true
for deb in ../*.deb; do dpkg-deb -f "$deb" Package Version Depends; echo; done >"$results/project-control.txt"

step "render: osgrt-render --strict through OSMesa"
for scene in default cornell-box; do
  osgrt-render "/srv/src/scenes/$scene.osgt.raytrace" -o "$results/render-$scene.exr" \
    --size 320x240 --home --strict >"$results/render-$scene.log" 2>&1 ||
    { cat "$results/render-$scene.log"; echo "FAIL: osgrt-render $scene"; exit 1; }
  cat "$results/render-$scene.log"
done

step "viewer: osgviewer under Xvfb, screenshot through OSG_SCREEN_CAPTURE_FILE"
apt-get install -y -q --no-install-recommends xvfb xdotool python3 x11-utils
# ON is ONCE_PER_ATTRIBUTE: osg::State reports every GL error after the attribute that caused it.
export OSG_GL_ERROR_CHECKING=ON
for scene in default cornell-box; do
  sh /srv/src/tests/fork/viewer-capture.sh /usr/bin/osgviewer "/srv/src/scenes/$scene.osgt.raytrace" \
    "/srv/viewer-$scene" 'shot_*.exr' >"$results/viewer-$scene.log" 2>&1 ||
    { cat "$results/viewer-$scene.log"; echo "FAIL: osgviewer $scene"; exit 1; }
  if grep -q 'detected OpenGL error' "$results/viewer-$scene.log"; then
    grep 'detected OpenGL error' "$results/viewer-$scene.log" | head; echo "FAIL: GL errors in osgviewer $scene"; exit 1
  fi
  cp "/srv/viewer-$scene"/shot_0_0.exr "$results/viewer-$scene.exr"
done
step "done"
