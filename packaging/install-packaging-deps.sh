#!/bin/sh
# Installs what the packaging commands need beyond tools/install-deps.sh
# (they are not part of the test command, so CI does not install these).
# Idempotent; uses sudo when not root.
set -eu
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
packages="dpkg-dev devscripts debhelper equivs fakeroot help2man lintian mmdebstrap abigail-tools"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "install-packaging-deps: installing:$missing" >&2
# shellcheck disable=SC2086
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing >&2
