#include "BenchOptions.h"

#include "cli/CommandLineValues.h"
#include "options/RaytraceOptions.h"

#include <sstream>

namespace osgrt::bench
{
namespace
{

std::string methodNames()
{
    std::string names;
    for (IntersectionMethod method : allIntersectionMethods())
        names += (names.empty() ? "" : ",") + std::string(intersectionMethodName(method));
    return names;
}

bool knownMethod(const std::string& name)
{
    for (IntersectionMethod method : allIntersectionMethods())
        if (name == intersectionMethodName(method)) return true;
    return false;
}

/// A comma-separated list without empty items.
bool parseList(const std::string& option, const std::string& text, std::vector<std::string>& items,
               std::string& error)
{
    items = cli::split(text, ',');
    for (const std::string& item : items)
        if (item.empty())
        {
            error = option + " '" + text + "': empty item in the comma-separated list";
            return false;
        }
    return true;
}

} // namespace

BenchParse parseBenchOptions(int argc, char** argv, BenchOptions& options, std::string& error)
{
    for (int i = 1; i < argc; ++i)
    {
        const std::string argument = argv[i];
        std::string text;
        auto value = [&](std::string& into)
        {
            if (i + 1 >= argc)
            {
                error = argument + " needs a value";
                return false;
            }
            into = argv[++i];
            return true;
        };

        if (argument == "-h" || argument == "--help") return BenchParse::ShowHelp;
        if (argument == "--size")
        {
            if (!value(text) || !cli::parseImageSize(text, 1, BenchOptions::maxImageSize,
                                                     options.width, options.height, error))
                return BenchParse::Invalid;
        }
        else if (argument == "--frames")
        {
            long frames = 0;
            if (!value(text)) return BenchParse::Invalid;
            if (!cli::parseWholeNumber(text, frames) || frames < 1 ||
                frames > long(BenchOptions::maxFrames))
            {
                error = "--frames '" + text + "': a whole number in 1.." +
                        std::to_string(BenchOptions::maxFrames);
                return BenchParse::Invalid;
            }
            options.frames = unsigned(frames);
        }
        else if (argument == "--scenes")
        {
            if (!value(text) || !parseList(argument, text, options.scenes, error))
                return BenchParse::Invalid;
        }
        else if (argument == "--methods")
        {
            if (!value(text) || !parseList(argument, text, options.methods, error))
                return BenchParse::Invalid;
            for (const std::string& method : options.methods)
                if (!knownMethod(method))
                {
                    error = "--methods: unknown intersection method '" + method +
                            "' (accepted: " + methodNames() + ")";
                    return BenchParse::Invalid;
                }
        }
        else if (argument == "--options")
        {
            if (!value(options.extraOptions)) return BenchParse::Invalid;
            RaytraceOptions parsed;
            if (!applyRaytraceOptions(options.extraOptions, parsed, error))
            {
                error = "--options: " + error;
                return BenchParse::Invalid;
            }
        }
        else if (argument == "--scaling")
        {
            std::vector<std::string> sizes;
            if (!value(text) || !parseList(argument, text, sizes, error))
                return BenchParse::Invalid;
            options.scalingSizes.clear();
            for (const std::string& size : sizes)
            {
                long triangles = 0;
                if (!cli::parseWholeNumber(size, triangles) || triangles < 1 ||
                    triangles > BenchOptions::maxScalingTriangles)
                {
                    error = "--scaling: '" + size + "' is not a triangle count in 1.." +
                            std::to_string(BenchOptions::maxScalingTriangles);
                    return BenchParse::Invalid;
                }
                options.scalingSizes.push_back(triangles);
            }
        }
        else if (argument == "--scaling-dir")
        {
            if (!value(options.scalingDir)) return BenchParse::Invalid;
        }
        else if (argument == "--reduced-size")
        {
            if (!value(text) ||
                !cli::parseImageSize(text, 1, BenchOptions::maxImageSize, options.reducedWidth,
                                     options.reducedHeight, error))
                return BenchParse::Invalid;
        }
        else if (argument == "--reduce-above")
        {
            if (!value(text)) return BenchParse::Invalid;
            if (!cli::parseWholeNumber(text, options.reduceAbove) || options.reduceAbove < 0)
            {
                error = "--reduce-above '" + text + "': a whole number of triangles, 0 or more";
                return BenchParse::Invalid;
            }
        }
        else if (argument == "--embree-seconds")
        {
            if (!value(text)) return BenchParse::Invalid;
            if (!cli::parseFiniteNumber(text, options.embreeSeconds) ||
                options.embreeSeconds < 0.0 || options.embreeSeconds > 60.0)
            {
                error = "--embree-seconds '" + text + "': a number of seconds in 0..60";
                return BenchParse::Invalid;
            }
        }
        else if (argument == "--csv" || argument == "--json" || argument == "--views")
        {
            std::string& target = argument == "--csv"    ? options.csvFile
                                  : argument == "--json" ? options.jsonFile
                                                         : options.viewsFile;
            if (!value(target)) return BenchParse::Invalid;
        }
        else
        {
            error = "unknown argument '" + argument + "'";
            return BenchParse::Invalid;
        }
    }
    if (options.viewsFile.empty()) options.viewsFile = defaultViewsFile();
    return BenchParse::Run;
}

std::string benchUsage()
{
    std::ostringstream text;
    text << "Usage: osgrt-bench [--size WxH] [--frames N] [--scenes a.osgt,b.osgt | --scaling "
            "N,N...]\n"
            "                   [--methods "
         << methodNames()
         << "] [--options \"raytrace options\"]\n"
            "                   [--views views.txt] [--csv out.csv] [--json out.json]\n"
            "\n"
            "Measures speed against accuracy of the raytrace plugin's reflection pass. For each\n"
            "scene and intersection method it renders N frames headless (OSMesa) and reports\n"
            "the time to complete the frame and the reflection pass (glFinish fences; median,\n"
            "min, max; one untimed warm-up frame), the frame time of the scene without\n"
            ".raytrace, reflection rays per second (counted with the plugin's debug=first-hit\n"
            "output: the first ray of every mirror pixel and each bounce), the fraction of first\n"
            "reflection hits that differ from the CPU reference tracer's and the image error\n"
            "over the mirror pixels against the reference renderer.\n"
            "\n"
            "  --size WxH      image size (default 320x240)\n"
            "  --frames N      timed frames per configuration (default 5)\n"
            "  --scenes LIST   scene files (default: every scene with mirrors in\n"
            "                  "
         << sceneFolder()
         << ")\n"
            "  --methods LIST  intersection methods (default: all, "
         << methodNames()
         << ")\n"
            "  --options TEXT  raytrace options after the bench's mode=shader-reflective\n"
            "                  method=NAME (later options win), e.g. \"depth=2\"\n"
            "  --views FILE    camera per scene, lines 'SCENE ex,ey,ez,cx,cy,cz,ux,uy,uz';\n"
            "                  others use the home view (default:\n"
            "                  "
         << defaultViewsFile()
         << ")\n"
            "  --scaling LIST  instead of the scenes: the scaling scene at these triangle counts\n"
            "                  (e.g. 1000,10000,100000,1000000), each generated into\n"
            "                  --scaling-dir DIR (default scaling-scenes) and measured with every\n"
            "                  acceleration structure, plus Embree single-ray on the GPU's own\n"
            "                  reflection rays (read back with debug=reflection-origin/direction)\n"
            "  --reduce-above N  with --scaling: accel=spheres on more than N triangles is\n"
            "                  measured at --reduced-size WxH (default 160x120; 0: never)\n"
            "  --embree-seconds S  trace the rays with Embree for at least S s (default 1)\n"
            "  --csv FILE      one row per scene and method, machine and GL renderer included\n"
            "  --json FILE     the same as JSON\n"
            "\n"
            "Exit status: 0 ok, 1 a configuration failed or had GL errors, 2 bad command line,\n"
            "7 an output could not be written.\n";
    return text.str();
}

std::string sceneFolder()
{
    return OSGRT_BENCH_SCENE_FOLDER;
}

std::string defaultViewsFile()
{
    return OSGRT_BENCH_VIEWS_FILE;
}

} // namespace osgrt::bench
