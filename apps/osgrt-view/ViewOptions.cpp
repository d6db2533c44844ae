#include "ViewOptions.h"

#include "cli/ArgumentCursor.h"

#include <sstream>

namespace osgrt
{

ViewParseResult parseViewOptions(int argc, char** argv, ViewOptions& options, std::string& error)
{
    cli::ArgumentCursor args(argc, argv);
    while (args.next())
    {
        if (args.isHelp()) return ViewParseResult::ShowHelp;
        if (args.isVersion()) return ViewParseResult::ShowVersion;
        if (args.is("-O"))
            args.text(options.readerOptions, "an osgDB options string");
        else if (args.is("--size"))
            args.imageSize(options.width, options.height, ViewOptions::minWindowSize,
                           ViewOptions::maxWindowSize);
        else if (args.is("--fullscreen"))
            options.fullscreen = true;
        else if (args.is("--samples"))
            args.wholeNumber(options.samples, 0, ViewOptions::maxSamples);
        else if (args.is("--vsync"))
        {
            std::string value;
            if (args.text(value, "on or off"))
            {
                if (value == "on")
                    options.vsync = 1;
                else if (value == "off")
                    options.vsync = 0;
                else
                    args.reject(value, "expected on or off");
            }
        }
        else if (args.is("--screenshot"))
            args.text(options.screenshotFile, "an image file name, e.g. shot.exr");
        else if (args.is("--frames"))
            options.framesGiven = args.wholeNumber(options.frames, 1u, ViewOptions::maxFrames);
        else if (args.is("--strict"))
            options.strict = true;
        else if (args.isOption())
            args.unknownOption();
        else
            options.sceneFiles.push_back(args.argument());
    }
    if (args.failed())
    {
        error = args.error();
        return ViewParseResult::Invalid;
    }
    if (options.sceneFiles.empty())
    {
        error = "no scene file given: expected one or more files osgDB can read";
        return ViewParseResult::Invalid;
    }
    if (options.framesGiven && options.screenshotFile.empty())
    {
        error = "--frames needs --screenshot: the window otherwise runs until it is closed";
        return ViewParseResult::Invalid;
    }
    return ViewParseResult::Run;
}

std::string viewUsage()
{
    std::ostringstream text;
    text << "Usage: osgrt-view FILE... [-O \"options\"] [--size WxH] [--fullscreen] [--samples N]\n"
            "                  [--vsync on|off] [--screenshot FILE.exr [--frames N]] [--strict]\n"
            "\n"
            "Shows FILE (anything osgDB reads, pseudo-loaders such as model.osgt.raytrace\n"
            "included; several files are shown together) in a GLFW window, with osgviewer's\n"
            "keys and mouse: trackball, space home, s stats, h help, c screenshot (to\n"
            "OSG_SCREEN_CAPTURE_FILE), f full screen, Escape quits, and the raytrace plugin's\n"
            "r, i, [ and ]. Dropping a model file on the window loads it instead.\n"
            "\n"
            "  -O OPTIONS         osgDB::ReaderWriter::Options string for loading the files\n"
            "  --size WxH         window size, each in "
         << ViewOptions::minWindowSize << ".." << ViewOptions::maxWindowSize
         << " (default 640x480)\n"
            "  --fullscreen       start full screen on the primary monitor\n"
            "  --samples N        multisample anti-aliasing, 0.."
         << ViewOptions::maxSamples
         << " (default 0)\n"
            "  --vsync on|off     swap interval 1 or 0 (default: the driver's)\n"
            "  --screenshot FILE  render --frames frames, write the framebuffer read as\n"
            "                     GL_FLOAT (format from the extension, e.g. .exr), exit\n"
            "  --frames N         frames before the screenshot, 1.."
         << ViewOptions::maxFrames
         << " (default 1)\n"
            "  --strict           exit 8 if OSG detected any OpenGL error\n"
            "  --version          print the version and exit\n"
            "  -h, --help         print this help and exit\n"
            "\n"
            "Exit status (as osgrt-render's): 0 ok, 2 bad command line, 3 scene file not\n"
            "found, 4 scene unreadable or empty, 5 no window or OpenGL context, 6 read-back\n"
            "failed, 7 writing the screenshot failed, 8 OpenGL errors with --strict.\n";
    return text.str();
}

} // namespace osgrt
