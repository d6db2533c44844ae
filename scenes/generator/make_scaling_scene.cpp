// osgrt-make-scaling-scene TRIANGLES FILE: writes the scaling scene with about TRIANGLES
// triangles in its relief wall to FILE (any format osgDB writes; .osgb keeps the large sizes
// compact). The sizes are generated when measured, never stored in the repository.
#include "ScalingScene.h"

#include <osgDB/WriteFile>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: osgrt-make-scaling-scene TRIANGLES FILE" << std::endl;
        return 2;
    }
    char* end = nullptr;
    const long target = std::strtol(argv[1], &end, 10);
    if (end == argv[1] || *end != '\0' || target < 1 || target > 100000000)
    {
        std::cerr << "osgrt-make-scaling-scene: TRIANGLES must be an integer in [1, 1e8], not '"
                  << argv[1] << "'" << std::endl;
        return 2;
    }
    const int quads = osgrt::scenes::scalingSceneQuadsPerTileSide(target);
    osg::ref_ptr<osg::Node> scene = osgrt::scenes::makeScalingScene(quads);
    if (!osgDB::writeNodeFile(*scene, argv[2]))
    {
        std::cerr << "osgrt-make-scaling-scene: cannot write " << argv[2] << std::endl;
        return 1;
    }
    std::cout << "osgrt-make-scaling-scene: wrote " << argv[2] << " ("
              << osgrt::scenes::scalingSceneWallTriangles(quads) + 2 << " triangles)" << std::endl;
    return 0;
}
