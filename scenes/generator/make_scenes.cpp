// osgrt-make-scenes OUTDIR: writes every bundled scene as OUTDIR/<name>.osgt,
// with texture images embedded so each file stands alone.
#include "Scenes.h"

#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <functional>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: osgrt-make-scenes OUTDIR" << std::endl;
        return 2;
    }
    const std::string outDir = argv[1];
    const std::vector<std::pair<std::string, std::function<osg::ref_ptr<osg::Node>()>>> scenes = {
        {"default", osgrt::scenes::makeDefaultScene},
        {"cornell-box", osgrt::scenes::makeCornellBoxScene},
        {"facing-mirrors", osgrt::scenes::makeFacingMirrorsScene},
        {"curved-mirror-textures", osgrt::scenes::makeCurvedMirrorTexturesScene},
        {"sixteen-textures", osgrt::scenes::makeSixteenTexturesScene},
        {"several-lights", osgrt::scenes::makeSeveralLightsScene},
        {"animated-mirror", osgrt::scenes::makeAnimatedMirrorScene},
        {"instanced-shapes", osgrt::scenes::makeInstancedShapesScene},
        {"animated-shapes", osgrt::scenes::makeAnimatedShapesScene},
    };

    osg::ref_ptr<osgDB::Options> options = new osgDB::Options("WriteImageHint=IncludeData");
    int failures = 0;
    for (const auto& [name, make] : scenes)
    {
        const std::string file = outDir + "/" + name + ".osgt";
        osg::ref_ptr<osg::Node> scene = make();
        osgDB::ReaderWriter::WriteResult result =
            osgDB::Registry::instance()->writeNode(*scene, file, options.get());
        if (!result.success())
        {
            std::cerr << "osgrt-make-scenes: cannot write " << file << ": " << result.message()
                      << std::endl;
            ++failures;
            continue;
        }
        std::cout << "osgrt-make-scenes: wrote " << file << std::endl;
    }
    return failures == 0 ? 0 : 1;
}
