#ifndef OSGRT_BENCH_SCALINGBENCH_H
#define OSGRT_BENCH_SCALINGBENCH_H

#include "BenchOptions.h"
#include "BenchReport.h"
#include "Spread.h"
#include "TraversalCounts.h"

#include <cstdint>
#include <string>
#include <vector>

namespace osgrt::bench
{

/// One size of the scaling scene (scenes/generator/ScalingScene.h) with one acceleration
/// structure. The Embree columns are for this row's GPU rays, read back from this structure's
/// debug outputs at this row's image size. Every Spread is over the --repeat repetitions
/// (ScalingRepeats.h): the median of the repetitions' values, and their min and max.
struct ScalingRow
{
    long requestedTriangles = 0;
    std::size_t triangles = 0; ///< collected, the mirror's two included
    std::string accel;
    std::string options; ///< the raytrace option string of the timed renders
    int width = 0;
    int height = 0;
    unsigned int frames = 0;
    bool reducedSize = false; ///< measured at --reduced-size instead of --size
    unsigned repeats = 0;

    Spread frameMs; ///< of each repetition's median frame
    Spread passMs;  ///< of each repetition's median reflection pass
    /// This structure's pass time over bvh's, formed per repetition (the two took turns frame by
    /// frame in one viewer), then median, min and max: the on/off measure of a speed-up. 0 when
    /// the two were not measured at the same image size.
    Spread passOverBvh;
    std::uint64_t reflectionRays = 0; ///< rays the GPU traced at this width x height
    Spread gpuRaysPerSecond;          ///< reflectionRays over each repetition's pass time

    double packedBytesPerTriangle = 0.0; ///< everything this structure uploads, per triangle
    double bvhBuildMs = -1.0;            ///< the plugin's BVH build; -1 when it builds none

    std::size_t embreeRays = 0; ///< GPU rays read back and traced by Embree
    unsigned int embreeThreads = 0;
    Spread embreeRaysPerSecond; ///< rtcIntersect1
    double embreeBuildMs = 0.0;
    /// Fraction of those rays whose GPU first hit (debug=first-hit with this structure) is
    /// Embree's.
    double firstHitAgreement = 0.0;
    Spread gpuOverEmbree; ///< formed in each repetition; 0 without Embree

    /// The same rays in packets of 4x2 pixels (rtcIntersect8, coherent), and whether this
    /// Embree build runs those natively.
    Spread embree8RaysPerSecond;
    Spread gpuOverEmbree8;
    bool embree8Native = false;
    /// Fraction of the rays whose packet first hit is the single-ray one (anchor::sameFirstHit).
    double embree8FirstHitAgreement = 0.0;
    unsigned int glErrors = 0;
    /// What this structure's rays cost, from one debug=traversal-counts render at the row's
    /// size (TraversalCounts.h): they explain the pass time, the timed renders carry no counters.
    TraversalCounts work;
};

/// The ratios the scaling measurement is for, from one run's rows; 0 where the run
/// lacks what a ratio needs. `notes` says how each was formed.
struct ScalingRatios
{
    std::size_t largestTriangles = 0;
    /// Reflection-pass time of spheres over bvh at the largest size; per ray when the two were
    /// measured at different image sizes.
    double bvhSpeedUpOverSpheres = 0.0;
    /// bvh reflection-pass time at the largest size over the size nearest 10k triangles.
    double bvhLargestOverTenThousand = 0.0;
    std::size_t tenThousandTriangles = 0;
    /// GPU reflection rays/s (bvh, else the first structure) over Embree's, largest size: the
    /// row's median over the repetitions of the ratio formed in each.
    double gpuOverEmbree = 0.0;
    /// The same over Embree's packets (rtcIntersect8).
    double gpuOverEmbree8 = 0.0;
    std::vector<std::string> notes;
};

ScalingRatios computeScalingRatios(const std::vector<ScalingRow>& rows);

/// Runs options.scalingSizes: generates each size into options.scalingDir, measures it with
/// every acceleration structure the plugin has, and appends one row per size and structure.
/// False when something failed (printed on std::cerr).
bool runScaling(const BenchOptions& options, BenchEnvironment& environment,
                std::vector<ScalingRow>& rows);

/// CSV header and rows, the environment in columns of its own.
void writeScalingCsv(std::ostream& out, const BenchEnvironment& environment,
                     const std::vector<ScalingRow>& rows);
/// {"machine", "gl_*", "width", "height", "rows": [...], "ratios": {...}}.
void writeScalingJson(std::ostream& out, const BenchEnvironment& environment,
                      const BenchOptions& options, const std::vector<ScalingRow>& rows,
                      const ScalingRatios& ratios);

} // namespace osgrt::bench

#endif
