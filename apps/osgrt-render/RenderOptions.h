#ifndef OSGRT_RENDER_RENDEROPTIONS_H
#define OSGRT_RENDER_RENDEROPTIONS_H

#include <osg/Vec3d>

#include <string>

namespace osgrt
{

/** Everything osgrt-render's command line asks for.*/
struct RenderOptions
{
    static constexpr int minImageSize = 1;
    static constexpr int maxImageSize = 16384;
    static constexpr unsigned int maxFrames = 100000;

    std::string sceneFile;
    std::string outputFile;  ///< -o: the float image (e.g. .exr); empty for none
    std::string previewFile; ///< --png: an 8-bit preview; empty for none
    int width = 640;
    int height = 480;
    bool homeCamera = true; ///< the TrackballManipulator's home position, as osgviewer starts
    osg::Vec3d eye, center, up;
    std::string readerOptions; ///< -O: osgDB::ReaderWriter::Options string
    unsigned int frames = 1;
    /// --frame-time S: frame k (from 0) is rendered at simulation time k * S; negative: the
    /// viewer's own clock.
    double frameTime = -1.0;
    std::string glVersion = "4.5";
    bool strict = false;
};

enum class ParseResult
{
    Run,
    ShowHelp,
    ShowVersion,
    Invalid
};

/** Parses argv into options; on Invalid, error says which argument is wrong and why.*/
ParseResult parseRenderOptions(int argc, char** argv, RenderOptions& options, std::string& error);

/** The --help text.*/
std::string renderUsage();

} // namespace osgrt

#endif
