#ifndef OSGRT_REFERENCE_REFERENCEOPTIONS_H
#define OSGRT_REFERENCE_REFERENCEOPTIONS_H

#include "../tracer/SubPixelPattern.h"
#include "../tracer/ViewerCamera.h"

#include <string>

namespace osgrt::reference
{

/// osgrt-reference's command line. The camera options mean exactly what they mean to
/// osgrt-render.
struct ReferenceOptions
{
    static constexpr int maxImageSize = 16384;
    static constexpr int maxDepthLimit = 64;

    std::string sceneFile;
    std::string outputFile;     ///< -o: the RGBA float EXR (required)
    std::string maskFile;       ///< --mask: reflective primary hits
    std::string interiorFile;   ///< --interior: mirror-interior pixels (ReferenceImages)
    std::string firstHitFile;   ///< --first-hit: drawable, triangle, t per pixel
    std::string reflectionFile; ///< --reflection: pass 2's colour and alpha
    /// --reflection-first-hit: drawable, triangle, t of the first reflection ray's hit
    std::string reflectionFirstHitFile;
    std::string readerOptions; ///< -O: the plugin's option string, also the osgDB options
    CameraRequest camera;
    int maxDepth = 5;
    /// --spp N: sub-samples per pixel, a square number (SubPixelPattern); 1 = the pixel centre.
    int samplesPerPixel = 1;
    /// --time T: the scene's update callbacks run at simulation times 0 and T before collecting
    /// (negative: not at all), the state osgrt-render shows after --frames N --frame-time S for
    /// T = (N - 1) S: an osg::AnimationPathCallback counts its time from its first update.
    double animationTime = -1.0;
};

enum class ReferenceParse
{
    Run,
    ShowHelp,
    Invalid
};

/// Parses argv; on Invalid `error` names the bad argument and why.
ReferenceParse parseReferenceOptions(int argc, char** argv, ReferenceOptions& options,
                                     std::string& error);

std::string referenceUsage();

} // namespace osgrt::reference

#endif
