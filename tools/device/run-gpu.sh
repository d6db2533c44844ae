#!/bin/sh
# run-gpu.sh [RESULTS_DIR]: in a bundle made by tools/device-bundle.sh, renders and benchmarks
# through EGL (--backend egl) and writes one results folder (default ./results beside this
# script), every file under 16 MiB:
#   gl.txt                      the backend line and GL vendor, renderer, version
#   default.exr, cornell-box.exr  half-float EXRs of both scenes through .raytrace (and their
#                               logs); 1920x1080 unless OSGRT_GPU_SIZE
#   bench-methods.csv/.json/.log  osgrt-bench over every bundled scene with mirrors and every
#                               intersection method (OSGRT_GPU_BENCH_SIZE, default 640x360;
#                               the CPU reference it is compared with costs per pixel)
#   bench-scaling.csv/.json/.log  osgrt-bench --scaling (OSGRT_GPU_SCALING, default
#                               1000,10000,100000,1000000), without the Embree anchor; above
#                               200000 triangles accel=spheres at OSGRT_GPU_REDUCED_SIZE (160x90);
#                               OSGRT_GPU_REPEAT repetitions per size (default 1, to stay in the
#                               budget: a GPU of its own drifts less than a shared CPU)
#   machine.txt, times.txt      where and how long; status.txt: ok, or the first failure
# Each step gets what is left of OSGRT_GPU_BUDGET_S (default 280 s, so a GPU run ends within 5
# minutes) through timeout(1); a step cut short is named in status.txt, the others' results stay.
# Environment: OSGRT_GPU_FRAMES (timed frames, default 5), OSGRT_GPU_METHODS (a comma list of
# intersection methods instead of all), GL_LOADER_DIR (a folder of the GL
# loader libraries, e.g. the packages README.md names unpacked with dpkg -x, put on the library
# path), __EGL_VENDOR_LIBRARY_FILENAMES (else NVIDIA's vendor file when found; see README.md).
set -u
here=$(cd "$(dirname "$0")" && pwd)
results=${1:-$here/results}
size=${OSGRT_GPU_SIZE:-1920x1080}
bench_size=${OSGRT_GPU_BENCH_SIZE:-640x360}
scaling=${OSGRT_GPU_SCALING:-1000,10000,100000,1000000}
reduced_size=${OSGRT_GPU_REDUCED_SIZE:-160x90}
frames=${OSGRT_GPU_FRAMES:-5}
repeat=${OSGRT_GPU_REPEAT:-1}
budget=${OSGRT_GPU_BUDGET_S:-280}
methods=${OSGRT_GPU_METHODS:-}
limit_bytes=16777216

mkdir -p "$results" || exit 1
rm -f "$results"/*
scratch=$(mktemp -d) || exit 1
trap 'rm -rf "$scratch"' EXIT

library_path=$here/lib
if [ -n "${GL_LOADER_DIR:-}" ]; then
    for dir in "$GL_LOADER_DIR" "$GL_LOADER_DIR/usr/lib/x86_64-linux-gnu" \
        "$GL_LOADER_DIR/lib/x86_64-linux-gnu"; do
        [ -d "$dir" ] && library_path=$library_path:$dir
    done
fi
LD_LIBRARY_PATH=$library_path${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
OSG_LIBRARY_PATH=$here/lib OSG_FILE_PATH=$here/scenes OSG_NOTIFY_LEVEL=WARN
export LD_LIBRARY_PATH OSG_LIBRARY_PATH OSG_FILE_PATH OSG_NOTIFY_LEVEL

# GLVND finds vendor files in its compiled-in folders; a driver installed elsewhere (or a
# GLVND carried in GL_LOADER_DIR) needs the file named.
if [ -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ]; then
    for file in /usr/share/glvnd/egl_vendor.d/10_nvidia.json /etc/glvnd/egl_vendor.d/10_nvidia.json \
        /usr/local/share/glvnd/egl_vendor.d/10_nvidia.json; do
        if [ -f "$file" ]; then __EGL_VENDOR_LIBRARY_FILENAMES=$file; break; fi
    done
    if [ -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ] &&
        ldconfig -p 2>/dev/null | grep -q 'libEGL_nvidia\.so\.0'; then
        printf '{ "file_format_version" : "1.0.0", "ICD" : { "library_path" : "libEGL_nvidia.so.0" } }\n' \
            >"$scratch/10_nvidia.json"
        __EGL_VENDOR_LIBRARY_FILENAMES=$scratch/10_nvidia.json
    fi
    [ -n "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ] && export __EGL_VENDOR_LIBRARY_FILENAMES
fi

start=$(date +%s)
status=ok
step() {
    name=$1
    shift
    step_start=$(date +%s)
    left=$((budget - (step_start - start)))
    if [ "$left" -le 0 ]; then
        echo "$name not run: the $budget s budget is spent" >>"$results/times.txt"
        [ "$status" = ok ] && status="$name not run: the $budget s budget is spent"
        return
    fi
    echo "run-gpu: $name (at most $left s)"
    limit=
    command -v timeout >/dev/null 2>&1 && limit="timeout $left"
    if $limit "$@" >"$results/$name.log" 2>&1; then
        echo "$name $(($(date +%s) - step_start)) s" >>"$results/times.txt"
    else
        code=$?
        [ "$code" -eq 124 ] && [ -n "$limit" ] && echo "$name: timed out after $left s" >>"$results/$name.log"
        echo "$name failed ($code) after $(($(date +%s) - step_start)) s" >>"$results/times.txt"
        tail -n 20 "$results/$name.log" | sed 's/^/  /'
        [ "$status" = ok ] && status="$name failed with exit status $code (see $name.log)"
    fi
}

{
    echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
    echo "host: $(uname -srm)"
    command -v nvidia-smi >/dev/null 2>&1 &&
        nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
    echo "__EGL_VENDOR_LIBRARY_FILENAMES=${__EGL_VENDOR_LIBRARY_FILENAMES:-}"
    echo "LD_LIBRARY_PATH=$LD_LIBRARY_PATH"
} >"$results/machine.txt" 2>&1

render="$here/bin/osgrt-render"
for scene in default cornell-box; do
    step "$scene" "$render" "$here/scenes/$scene.osgt.raytrace" --backend egl --size "$size" \
        --frames 2 --strict -o "$results/$scene.exr"
done
grep -E '^osgrt-render: (backend|GL_)' "$results/default.log" >"$results/gl.txt"

# Given by name the bench measures every scene, so only those with a reflective object.
scenes=$(grep -l ReflectionCoefficient "$here"/scenes/*.osgt | tr '\n' ',' | sed 's/,$//')
step bench-methods "$here/bin/osgrt-bench" --backend egl --size "$bench_size" --frames "$frames" \
    --scenes "$scenes" --views "$here/bench/scene-views.txt" ${methods:+--methods "$methods"} \
    --csv "$results/bench-methods.csv" --json "$results/bench-methods.json"
step bench-scaling "$here/bin/osgrt-bench" --backend egl --scaling "$scaling" \
    --size "$bench_size" --frames "$frames" --repeat "$repeat" --reduce-above 200000 \
    --reduced-size "$reduced_size" \
    --scaling-dir "$scratch/scaling-scenes" \
    --csv "$results/bench-scaling.csv" --json "$results/bench-scaling.json"

for file in "$results"/*; do
    bytes=$(wc -c <"$file")
    if [ "$bytes" -ge "$limit_bytes" ]; then
        [ "$status" = ok ] && status="$(basename "$file") is $bytes bytes, not under 16 MiB"
    fi
done
echo "total $(($(date +%s) - start)) s" >>"$results/times.txt"
echo "$status" >"$results/status.txt"
echo "run-gpu: $status; results in $results ($(($(date +%s) - start)) s)"
[ "$status" = ok ]
