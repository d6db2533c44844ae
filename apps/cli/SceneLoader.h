#ifndef OSGRT_CLI_SCENELOADER_H
#define OSGRT_CLI_SCENELOADER_H

#include <osg/Node>
#include <osg/ref_ptr>

#include <string>

namespace osgrt
{

enum class SceneLoadStatus
{
    Loaded,
    NotFound,  ///< no such file, nor one a pseudo-loader name could refer to
    Unreadable ///< the file exists but yields no scene, or one with nothing in it
};

struct SceneLoadResult
{
    SceneLoadStatus status = SceneLoadStatus::NotFound;
    osg::ref_ptr<osg::Node> scene;
    std::string error; ///< why it failed, naming the file
};

/** Loads file with osgDB::readRefNodeFile and ReaderWriter::Options built from readerOptions,
 * so pseudo-loader names such as "model.osgt.90,0,0.rot" work, and says why when it fails.*/
SceneLoadResult loadScene(const std::string& file, const std::string& readerOptions);

} // namespace osgrt

#endif
