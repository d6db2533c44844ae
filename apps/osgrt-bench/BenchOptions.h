#ifndef OSGRT_BENCH_BENCHOPTIONS_H
#define OSGRT_BENCH_BENCHOPTIONS_H

#include "options/RaytraceOptions.h"

#include <string>
#include <vector>

namespace osgrt::bench
{

/// osgrt-bench's command line.
struct BenchOptions
{
    static constexpr int maxImageSize = 4096;
    static constexpr unsigned int maxFrames = 1000;
    static constexpr long maxScalingTriangles = 20000000;
    static constexpr unsigned int maxRepeats = 100;

    int width = 320;
    int height = 240;
    unsigned int frames = 5;
    /// Scene files; empty: every bundled scene with mirrors (sceneFolder()).
    std::vector<std::string> scenes;
    /// Intersection method names; empty: allIntersectionMethods().
    std::vector<std::string> methods;
    /// Raytrace options added after the bench's own (mode=shader-reflective method=NAME), so
    /// they win; and what the plugin's parser reads from them alone.
    std::string extraOptions;
    RaytraceOptions extraSettings;
    /// --alternate: per scene and method, the reflection pass also with these raytrace options
    /// added, the two taking turns frame by frame (SideBySide.h); printed, not in the CSV.
    std::string alternateOptions;
    /// Camera per scene (SceneViews.h); default: defaultViewsFile().
    std::string viewsFile;
    std::string csvFile;
    std::string jsonFile;

    /// --scaling: triangle counts of the scaling scene to measure instead of the scenes.
    std::vector<long> scalingSizes;
    /// Where the scaling scene's sizes are generated.
    std::string scalingDir = "scaling-scenes";
    /// accel=spheres above reduceAbove triangles is measured at reducedWidth x reducedHeight
    /// (0: never): it tests every triangle of each drawable a ray's sphere test lets through.
    long reduceAbove = 0;
    int reducedWidth = 160;
    int reducedHeight = 120;
    /// Minimum seconds Embree traces the rays for (repeating the batch), for a stable rate.
    double embreeSeconds = 1.0;
    /// --repeat: times each size is measured, the GPU's timed renders and Embree interleaved;
    /// the rows give median, min and max over them (ScalingRepeats.h).
    unsigned int repeats = 3;
};

enum class BenchParse
{
    Run,
    ShowHelp,
    Invalid
};

/// Parses argv; on Invalid `error` names the bad argument and why. Method names are checked
/// against allIntersectionMethods() and --options with the plugin's own parser.
BenchParse parseBenchOptions(int argc, char** argv, BenchOptions& options, std::string& error);

std::string benchUsage();

/// The bundled scenes' folder (the source tree's scenes/).
std::string sceneFolder();
/// The bundled scenes' views (scene-views.txt beside this file).
std::string defaultViewsFile();

} // namespace osgrt::bench

#endif
