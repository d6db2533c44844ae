#!/bin/sh
# Today's point sampling against the committed 64-spp references: per scene the interior-mirror
# RMSE (mirror_error.sh) must be finite and equal, within 10% + 1e-4, the value
# docs/texture-lod.md records as the baseline ("today's sampling"), which texture level of
# detail (issue 16) is to halve. The numbers of every scene are printed, whole mirror and p99
# too. A changed value (a texture sampling change, a changed scene) fails here: update the
# table below and the document together.
# usage: point_sampling_baseline.sh BIN-DIR
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
# scene, interior-mirror RMSE measured on llvmpipe (Mesa 22.3.6), as in docs/texture-lod.md
expected="default 0.0303434
cornell-box 0.000738534
curved-mirror-textures 0.0316313
sixteen-textures 0.0195293"
out=$(sh "$here/mirror_error.sh" "$bin") || { echo "$out"; echo "FAIL: measuring failed"; exit 1; }
echo "$out"
status=0
while read -r scene want; do
    have=$(echo "$out" | sed -n "s/^$scene interior mirror: .* rmse \([^ ]*\) .*/\1/p")
    if ! awk -v h="$have" -v w="$want" 'BEGIN {
            if (h == "" || h != h + 0 || h == "inf" || h == "nan") exit 1
            d = h - w; if (d < 0) d = -d
            exit !(d <= 0.1 * w + 1e-4) }'; then
        echo "FAIL: $scene: interior-mirror RMSE '${have:-none}', recorded $want (docs/texture-lod.md)"
        status=1
        continue
    fi
    echo "$scene: interior-mirror RMSE $have, recorded $want: ok"
done <<EOF
$expected
EOF
exit $status
