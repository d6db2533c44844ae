#!/bin/sh
# device_bundle_runs_on_llvmpipe.sh SOURCE_DIR BUILD_DIR OSGRT_DIFF WORKDIR
#
# tools/device-bundle.sh and the bundle's run-gpu.sh end to end, here through EGL on Mesa's
# llvmpipe at small sizes (OSGRT_GPU_* below; the full-size run is a separate command, see
# tools/device/README.md):
#   - the bundle is at most 50 MiB ($OSGRT_BUNDLE_LIMIT_MIB in a sanitized build), stripped, without Embree, libOSMesa or an OSMesa executable;
#   - self-contained: with only its lib/ on the library path every library its executables and
#     plugins load resolves inside it, except glibc's and GLVND's loader libraries;
#   - run-gpu.sh succeeds and writes the GL strings (the egl backend), a bench row for every
#     scene with a reflective object and method, scaling rows for both sizes, and half-float
#     EXRs of the asked size, every file under 16 MiB;
#   - its default.exr equals osgrt-render --backend osmesa of the build within 1e-3.
# OSGRT_DEVICE_TEST_MUTATION=drop-library deletes one bundled library (libOpenThreads) after
# bundling: the self-containment check must then fail (tests/mutation); the run is not needed
# for that and is left out.
set -u
src=$1 build=$2 diff=$3 work=$4${OSGRT_DEVICE_TEST_MUTATION:+-$OSGRT_DEVICE_TEST_MUTATION}
bundle=$work/bundle results=$work/results
rm -rf "$work"
mkdir -p "$work" || exit 1
status=0
fail() { echo "FAIL: $*"; status=1; }

OSGRT_BUILD_DIR=$build sh "$src/tools/device-bundle.sh" "$bundle" ||
    { echo "FAIL: tools/device-bundle.sh failed"; exit 1; }
[ "${OSGRT_DEVICE_TEST_MUTATION:-}" = drop-library ] && rm -f "$bundle/lib/libOpenThreads.so.21"

limit_mib=${OSGRT_BUNDLE_LIMIT_MIB:-50}
kib=$(du -sk "$bundle" | cut -f1)
if [ "$kib" -le $((limit_mib * 1024)) ]; then
    echo "ok:   the bundle is $kib KiB (limit $limit_mib MiB)"
else
    fail "the bundle is $kib KiB, over $limit_mib MiB"
fi
case " $(ls "$bundle/lib" "$bundle/bin" | tr '\n' ' ') " in
    *libembree*|*libOSMesa*|*-osmesa\ *) fail "the bundle carries Embree, libOSMesa or an OSMesa executable" ;;
    *) echo "ok:   no Embree, no libOSMesa, no OSMesa executable" ;;
esac

elves=$(find "$bundle/bin" "$bundle/lib" -type f ! -name '*.txt' | sort)
outside=0 unstripped=0
for elf in $elves; do
    readelf -S "$elf" 2>/dev/null | grep -Eq '\.(symtab|debug_info)' && {
        unstripped=$((unstripped + 1)); echo "  not stripped: $elf"; }
    LD_LIBRARY_PATH=$bundle/lib ldd "$elf" 2>&1 | while read -r soname arrow path rest; do
        [ "$arrow" = "=>" ] || continue
        case "$path" in "$bundle"/lib/*) continue ;; esac
        case "$soname" in
            libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|libresolv.so*) continue ;;
            libEGL.so.1|libGL.so.1|libGLX.so.0|libGLdispatch.so.0|libOpenGL.so.0) continue ;;
        esac
        echo "  $(basename "$elf") loads $soname from $path, outside the bundle"
    done >>"$work/outside.txt"
done
[ "$unstripped" -eq 0 ] && echo "ok:   every ELF file is stripped" || fail "$unstripped ELF files are not stripped"
if [ -s "$work/outside.txt" ]; then
    cat "$work/outside.txt"
    fail "the bundle is not self-contained"
else
    echo "ok:   every library the bundle loads is in it, glibc's and GLVND's aside"
fi

if [ "${OSGRT_DEVICE_TEST_MUTATION:-}" = drop-library ]; then
    [ "$status" -eq 0 ] && echo PASS || echo FAIL
    exit "$status"
fi

# Two methods of five keep it short; the methods table's shape is checked below all the same.
OSGRT_GPU_SIZE=320x180 OSGRT_GPU_BENCH_SIZE=160x90 OSGRT_GPU_REDUCED_SIZE=80x45 \
    OSGRT_GPU_SCALING=1000,10000 OSGRT_GPU_FRAMES=2 OSGRT_GPU_METHODS=barycentric,watertight \
    sh "$bundle/run-gpu.sh" "$results" ||
    fail "run-gpu.sh failed: $(cat "$results/status.txt" 2>/dev/null)"
grep -q '^osgrt-render: backend: egl (--backend egl): ' "$results/gl.txt" &&
    grep -q '^osgrt-render: GL_RENDERER: ' "$results/gl.txt" &&
    echo "ok:   gl.txt: $(sed -n 's/^osgrt-render: GL_RENDERER: //p' "$results/gl.txt")" ||
    fail "gl.txt does not name the egl backend and the GL renderer"
mirrored=$(grep -l ReflectionCoefficient "$bundle"/scenes/*.osgt | wc -l)
methods=$(sed 1d "$results/bench-methods.csv" | cut -d, -f2 | sort -u | wc -l)
rows=$(($(wc -l <"$results/bench-methods.csv") - 1))
[ "$methods" -eq 2 ] && [ "$rows" -eq $((mirrored * methods)) ] &&
    echo "ok:   bench-methods.csv: $rows rows, $mirrored scenes x $methods methods" ||
    fail "bench-methods.csv has $rows rows, not $mirrored scenes x $methods methods"
for size in 1000 10000; do
    grep -q "^$size," "$results/bench-scaling.csv" || fail "bench-scaling.csv has no row for $size"
done
for scene in default cornell-box; do
    info=$(oiiotool --info "$results/$scene.exr" 2>&1)
    case "$info" in
        *"320 x  180, 4 channel, half openexr"*) echo "ok:   $scene.exr: $info" ;;
        *) fail "$scene.exr is not a 320x180 half-float RGBA EXR: $info" ;;
    esac
done
for file in "$results"/*; do
    [ "$(wc -c <"$file")" -lt 16777216 ] || fail "$(basename "$file") is not under 16 MiB"
done

"$build/bin/osgrt-render" "$src/scenes/default.osgt.raytrace" --backend osmesa --size 320x180 \
    --frames 2 -o "$work/default-osmesa.exr" >"$work/osmesa.log" 2>&1 ||
    fail "osgrt-render --backend osmesa failed: $(cat "$work/osmesa.log")"
if "$diff" "$work/default-osmesa.exr" "$results/default.exr" --fail 0.001 >"$work/diff.txt" 2>&1; then
    echo "ok:   the bundle's default.exr equals the build's OSMesa render within 1e-3"
else
    sed 's/^/  /' "$work/diff.txt"
    fail "the bundle's default.exr differs from the build's OSMesa render"
fi

[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
