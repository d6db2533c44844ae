// osg_reader_probe FILE: reads FILE through osgDB (the ReaderWriter for its extension) and
// computes the node's bound, the two things osgviewer does with a model before its first frame.
// Prints the libosgDB it ran on, then "read" or "refused". Exit status 0 either way: a hostile
// file's defect shows as a crash, an abort or a hang, which the calling test tells apart.
// Runs against either OSG (stock or fork), chosen by LD_LIBRARY_PATH, so it has no RPATH.
#include "loaded_library.h"

#include <osg/Node>
#include <osgDB/ReadFile>

#include <cstdio>

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::fprintf(stderr, "usage: osg_reader_probe FILE\n");
        return 2;
    }
    std::printf("libosgDB: %s\n", osgrt_test::loadedLibraryPath("libosgDB.so").c_str());
    std::fflush(stdout);
    osg::ref_ptr<osg::Node> node = osgDB::readRefNodeFile(argv[1]);
    if (!node)
    {
        std::printf("refused\n");
        return 0;
    }
    const osg::BoundingSphere bound = node->getBound();
    std::printf("read: bound radius %g\n", bound.valid() ? bound.radius() : -1.0);
    return 0;
}
