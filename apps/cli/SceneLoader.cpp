#include "cli/SceneLoader.h"

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/Options>
#include <osgDB/ReadFile>
#include <osgDB/Registry>

namespace osgrt
{

namespace
{

/** True if file, or a name it is built on by pseudo-loader extensions ("a.osgt.90,0,0.rot" is
 * built on "a.osgt"), exists on disk or in the data file path.*/
bool sceneFileExists(const std::string& file, const osgDB::Options* options)
{
    std::string name = file;
    while (!name.empty())
    {
        if (!osgDB::findDataFile(name, options).empty()) return true;
        const std::string shorter = osgDB::getNameLessExtension(name);
        if (shorter == name) return false;
        name = shorter;
    }
    return false;
}

std::string whyUnreadable(const std::string& file)
{
    const std::string extension = osgDB::getLowerCaseFileExtension(file);
    if (extension.empty()) return "it has no file extension, so no osgDB plugin is chosen for it";
    if (!osgDB::Registry::instance()->getReaderWriterForExtension(extension))
        return "no OpenSceneGraph plugin reads '." + extension + "' files";
    return "the '." + extension + "' plugin could not read a scene from it (not a scene file?)";
}

} // namespace

SceneLoadResult loadScene(const std::string& file, const std::string& readerOptions)
{
    SceneLoadResult result;
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options(readerOptions);

    result.scene = osgDB::readRefNodeFile(file, options.get());
    if (!result.scene)
    {
        if (!sceneFileExists(file, options.get()))
        {
            result.status = SceneLoadStatus::NotFound;
            result.error = "cannot read '" + file + "': file not found";
        }
        else
        {
            result.status = SceneLoadStatus::Unreadable;
            result.error =
                "cannot read '" + file + "': it loads as nothing: " + whyUnreadable(file);
        }
        return result;
    }

    if (!result.scene->getBound().valid())
    {
        result.status = SceneLoadStatus::Unreadable;
        result.error = "cannot render '" + file + "': it loads as an empty scene (nothing to draw)";
        result.scene = nullptr;
        return result;
    }

    result.status = SceneLoadStatus::Loaded;
    return result;
}

} // namespace osgrt
