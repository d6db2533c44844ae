#!/bin/sh
# tools/device-bundle.sh [BUNDLE_DIR]: packs what a GPU machine without Debian packages needs to
# render and benchmark through EGL into one self-contained folder (default build/device-bundle;
# at most 50 MiB, since the repository and the GL loader packages travel beside it):
#   bin/      osgrt-render, osgrt-bench (the fronts), their -egl executables (osgrt-bench's
#             built without Embree: its library alone is 44 MB, and a GPU run needs no CPU
#             anchor) and osgrt-make-scaling-scene;
#   lib/      the fork's libraries and every other library they and the plugins load, except
#             glibc's and GLVND's loader (libEGL, libGL, libGLX, libGLdispatch, libOpenGL:
#             README.md names their packages), and lib/osgPlugins-3.6.5/ with osgdb_raytrace;
#   scenes/   the bundled scenes, and bench/scene-views.txt, the bench's camera per scene;
#   run-gpu.sh and README.md (tools/device/run-gpu.sh, bundle-README.md).
# Everything is stripped. Needs a built build/ (OSGRT_BUILD_DIR). No libOSMesa, no OSMesa
# executable: the GPU machine has NVIDIA's EGL and no Mesa.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${OSGRT_BUILD_DIR:-$repo/build}
bundle=${1:-$build/device-bundle}
# OSGRT_BUNDLE_LIMIT_MIB: only for a sanitized build's bundle (tests/device), whose instrumented
# code and sanitizer runtimes do not fit.
limit_mib=${OSGRT_BUNDLE_LIMIT_MIB:-50}

fail() { echo "device-bundle: $*" >&2; exit 1; }
[ -f "$build/CMakeCache.txt" ] || fail "no build in '$build' (run tools/configure-and-build.sh)"
prefix=$(sed -n 's/^OSGRT_OSG_PREFIX:PATH=//p' "$build/CMakeCache.txt")
[ -n "$prefix" ] && [ -d "$prefix/lib" ] || fail "'$build' was not configured with the OSG fork"
bench_egl=$build/bin/osgrt-bench-egl-no-embree
[ -x "$bench_egl" ] || bench_egl=$build/bin/osgrt-bench-egl
for file in osgrt-render osgrt-render-egl osgrt-bench osgrt-make-scaling-scene; do
    [ -x "$build/bin/$file" ] || fail "'$build/bin/$file' is missing: build the project first"
done
[ -x "$bench_egl" ] || fail "'$bench_egl' is missing: build the project first"

rm -rf "$bundle"
plugins=$bundle/lib/osgPlugins-3.6.5
mkdir -p "$bundle/bin" "$plugins" "$bundle/scenes" "$bundle/bench"

cp "$build/bin/osgrt-render" "$build/bin/osgrt-render-egl" "$build/bin/osgrt-bench" \
    "$build/bin/osgrt-make-scaling-scene" "$bundle/bin/"
cp "$bench_egl" "$bundle/bin/osgrt-bench-egl"
cp "$build/lib/osgPlugins-3.6.5/osgdb_raytrace.so" "$plugins/"
# What the bundled scenes, the scaling scenes (.osgb) and the outputs (.exr, .png) need.
for plugin in osg serializers_osg deprecated_osg exr png rgb; do
    cp "$prefix/lib/osgPlugins-3.6.5/osgdb_$plugin.so" "$plugins/"
done
cp "$repo"/scenes/*.osgt "$repo"/scenes/*.obj "$repo"/scenes/*.mtl "$bundle/scenes/"
cp "$repo/apps/osgrt-bench/scene-views.txt" "$bundle/bench/"
cp "$repo/tools/device/run-gpu.sh" "$bundle/"

# The libraries every bundled ELF file loads, as ldd resolves them with the fork's RUNPATH.
# Left out: glibc's and GLVND's, which the machine has or gets from its packages.
is_left_out() {
    case "$1" in
        linux-vdso.so*|ld-linux*|libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*) return 0 ;;
        libresolv.so*|libutil.so*) return 0 ;;
        libEGL.so*|libGL.so*|libGLX.so*|libGLdispatch.so*|libOpenGL.so*) return 0 ;;
    esac
    return 1
}
loader=$bundle/.loader-libraries
: >"$loader"
for elf in "$bundle"/bin/* "$plugins"/*.so; do
    ldd "$elf" | while read -r soname arrow path rest; do
        [ "$arrow" = "=>" ] || continue
        [ "$path" = "not" ] && fail "$(basename "$elf") needs $soname, which ldd cannot find"
        if is_left_out "$soname"; then
            case "$soname" in lib*GL*|libEGL*|libOpenGL*) echo "$path" >>"$loader" ;; esac
        elif [ ! -e "$bundle/lib/$soname" ]; then
            cp -L "$path" "$bundle/lib/$soname"
        fi
    done
done
case "$(ls "$bundle/lib")" in
    *libembree*|*libOSMesa*) fail "the bundle would carry Embree or libOSMesa: $(ls "$bundle/lib")" ;;
esac

find "$bundle/bin" "$bundle/lib" -type f -exec chmod u+w {} + -exec strip --strip-unneeded {} +

# The loader packages the machine must be given, by the libraries left out above.
packages=$(sort -u "$loader" | while read -r path; do
    dpkg -S "$(readlink -f "$path")" 2>/dev/null | sed 's/:.*//'
done | sort -u | tr '\n' ' ' | sed 's/ $//')
rm -f "$loader"
{
    cat "$repo/tools/device/bundle-README.md"
    echo
    echo "## This bundle"
    echo
    echo "Made by \`tools/device-bundle.sh\` at commit" \
        "\`$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)\`." \
        "GL loader packages its libraries were linked against here: \`$packages\`."
} >"$bundle/README.md"

size_kib=$(du -sk "$bundle" | cut -f1)
echo "device-bundle: $bundle: $((size_kib / 1024)) MiB ($size_kib KiB), loader packages: $packages"
[ "$size_kib" -le $((limit_mib * 1024)) ] ||
    fail "$bundle is $size_kib KiB, over the $limit_mib MiB limit"
