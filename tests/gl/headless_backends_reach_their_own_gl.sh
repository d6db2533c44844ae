#!/bin/sh
# headless_backends_reach_their_own_gl.sh OSGRT_RENDER IMAGE_CHECK SCENE WORKDIR
#
# osgrt-render's front runs one executable per backend (headless/CMakeLists.txt); this checks
# that each one's GL calls reach its own library and no other:
#   - NEEDED (readelf): the front links no GL library; osgrt-render-osmesa has libOSMesa before
#     any OSG or GLVND library; osgrt-render-egl has libEGL and no libOSMesa;
#   - the backend line and GL strings each prints (Mesa's llvmpipe on this machine);
#   - a GL call observed: with lazy binding the dynamic linker binds libosg's glDrawArrays at
#     its first call, and LD_DEBUG=bindings says to which library: libOSMesa for osmesa,
#     GLVND's libGL.so.1 for egl, whose process must not load libOSMesa at all and must load
#     the EGL vendor library (libEGL_mesa here) that libGL dispatches to;
#   - each frame shows osgviewer's clear colour and lit geometry.
# OSGRT_BACKEND_TEST_MUTATION=preload-osmesa runs the egl executable with libOSMesa preloaded,
# the trap this guards against; the test must then fail (tests/mutation).
set -u
unset LD_BIND_NOW
# A mutation run gets its own folder: it may run beside the plain one.
render=$1 image_check=$2 scene=$3 workdir=$4${OSGRT_BACKEND_TEST_MUTATION:+-$OSGRT_BACKEND_TEST_MUTATION}
mkdir -p "$workdir" || exit 1
status=0
fail() { echo "FAIL: $*"; status=1; }

if ! command -v readelf >/dev/null 2>&1; then
    echo "FAIL: readelf (binutils) is needed to check the link order"
    exit 1
fi
needed() { readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'; }

front_needed=$(needed "$render")
echo "NEEDED by $(basename "$render"):" $front_needed
for library in $front_needed; do
    case "$library" in
        libOSMesa*|libGL.so*|libEGL*|libOpenGL*|libGLX*|libosg*)
            fail "the front $(basename "$render") links $library; it must link no GL library" ;;
    esac
done

egl_needed=$(needed "$render-egl")
echo "NEEDED by $(basename "$render")-egl:" $egl_needed
case " $(echo $egl_needed) " in *" libEGL.so.1 "*) echo "ok:   the egl executable links libEGL" ;;
    *) fail "the egl executable does not link libEGL.so.1" ;; esac
case " $(echo $egl_needed) " in *" libOSMesa"*) fail "the egl executable links libOSMesa" ;; esac

at=0 osmesa_at=0 other_at=0 other=
for library in $(needed "$render-osmesa"); do
    at=$((at + 1))
    case "$library" in
        libOSMesa.so*) [ "$osmesa_at" -eq 0 ] && osmesa_at=$at ;;
        libosg*|libOpenThreads*|libGL.so*|libOpenGL*|libGLX*|libEGL*)
            [ "$other_at" -eq 0 ] && other_at=$at other=$library ;;
    esac
done
if [ "$osmesa_at" -eq 0 ]; then
    fail "libOSMesa is not NEEDED by the osmesa executable"
elif [ "$other_at" -ne 0 ] && [ "$other_at" -lt "$osmesa_at" ]; then
    fail "$other (entry $other_at) is NEEDED before libOSMesa (entry $osmesa_at)"
else
    echo "ok:   the osmesa executable NEEDs libOSMesa (entry $osmesa_at) before any OSG/GL library"
fi

# backend EXPECTED_BINDING: renders with --backend and checks the log and the bindings.
backend() {
    name=$1 expected=$2
    log=$workdir/$name.log debug=$workdir/$name.bindings
    preload=
    # A sanitized build's runtime must come first (tests/CMakeLists.txt).
    [ "$name" = egl ] && [ "${OSGRT_BACKEND_TEST_MUTATION:-}" = preload-osmesa ] &&
        preload="${OSGRT_SANITIZER_PRELOAD:-} libOSMesa.so.8"
    LD_PRELOAD="${LD_PRELOAD:-} $preload" LD_DEBUG=bindings,libs \
        LD_DEBUG_OUTPUT="$debug" "$render" "$scene" --backend "$name" --size 160x120 \
        --png "$workdir/$name.png" --strict >"$log" 2>&1
    code=$?
    sed "s/^/  [$name] /" "$log"
    [ "$code" -eq 0 ] || { fail "--backend $name: osgrt-render exited with $code"; return; }
    grep -q "^osgrt-render: backend: $name (--backend $name): " "$log" ||
        fail "--backend $name: no line 'osgrt-render: backend: $name (--backend $name): ...'"
    vendor=$(sed -n 's/^osgrt-render: GL_VENDOR: //p' "$log")
    renderer=$(sed -n 's/^osgrt-render: GL_RENDERER: //p' "$log")
    case "$vendor/$renderer" in
        *Mesa*/*llvmpipe*) echo "ok:   --backend $name: GL_VENDOR '$vendor', GL_RENDERER '$renderer'" ;;
        *) fail "--backend $name: GL_VENDOR '$vendor' / GL_RENDERER '$renderer' is not Mesa's llvmpipe" ;;
    esac
    bound=$(cat "$debug".* 2>/dev/null |
        sed -n "s/.*binding file [^ ]*libosg\.so[^ ]* \[0\] to \([^ ]*\) \[0\]: normal symbol \`glDrawArrays'.*/\1/p" |
        sort -u)
    [ -n "$bound" ] || { fail "--backend $name: LD_DEBUG shows no binding of libosg's glDrawArrays"; return; }
    for library in $bound; do
        case "$(basename "$library")" in
            $expected) echo "ok:   --backend $name: libosg's glDrawArrays is bound to $library" ;;
            *) fail "--backend $name: libosg's glDrawArrays is bound to $library, not $expected" ;;
        esac
    done
    # 0.2,0.2,0.4: osgviewer's clear colour (osg::View's constructor).
    "$image_check" "$workdir/$name.png" 0.2,0.2,0.4 0.05 || fail "--backend $name: the image"
}

backend osmesa 'libOSMesa.so*'
backend egl 'libGL.so.1'
if cat "$workdir"/egl.bindings.* | grep -q "calling init: .*libOSMesa"; then
    fail "--backend egl: the process loads libOSMesa"
else
    echo "ok:   --backend egl: libOSMesa is not loaded"
fi
if cat "$workdir"/egl.bindings.* | grep -Eq "calling init: .*libEGL_[a-z]+\.so"; then
    echo "ok:   --backend egl: loads the EGL vendor library" \
        "$(cat "$workdir"/egl.bindings.* | sed -n 's/.*calling init: \(.*libEGL_[a-z]*\.so[.0-9]*\).*/\1/p' | sort -u)"
else
    fail "--backend egl: no EGL vendor library (libEGL_*.so) is loaded"
fi
rm -f "$workdir"/*.bindings.*

[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
