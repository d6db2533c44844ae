#ifndef OSGRT_VIEW_VIEWOPTIONS_H
#define OSGRT_VIEW_VIEWOPTIONS_H

#include <string>
#include <vector>

namespace osgrt
{

/** Everything osgrt-view's command line asks for.*/
struct ViewOptions
{
    static constexpr int minWindowSize = 1;
    static constexpr int maxWindowSize = 16384;
    static constexpr unsigned int maxFrames = 100000;
    static constexpr int maxSamples = 32;

    std::vector<std::string>
        sceneFiles;            ///< one or more; several are shown side by side in one group
    std::string readerOptions; ///< -O: osgDB::ReaderWriter::Options string
    int width = 640;           ///< --size: the window's size in screen coordinates
    int height = 480;
    bool fullscreen = false;
    int samples = 0; ///< --samples: multisample anti-aliasing, 0 for none
    int vsync = -1;  ///< --vsync: 1 on, 0 off, -1 the driver's default
    std::string
        screenshotFile; ///< --screenshot: write the float framebuffer after --frames frames, exit
    unsigned int frames = 1;
    bool framesGiven = false;
    bool strict = false; ///< --strict: exit 8 when OSG detected OpenGL errors
};

enum class ViewParseResult
{
    Run,
    ShowHelp,
    ShowVersion,
    Invalid
};

/** Parses argv into options; on Invalid, error says which argument is wrong and why.*/
ViewParseResult parseViewOptions(int argc, char** argv, ViewOptions& options, std::string& error);

/** The --help text.*/
std::string viewUsage();

} // namespace osgrt

#endif
