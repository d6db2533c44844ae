#include "DropHandler.h"

#include <utility>

namespace osgrt
{

namespace
{

const std::string raytraceSuffix = ".raytrace";

bool endsWith(const std::string& text, const std::string& suffix)
{
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace

bool isRaytraceName(const std::string& sceneName)
{
    return endsWith(sceneName, raytraceSuffix);
}

std::string dropTargetName(const std::string& droppedPath, bool currentSceneRaytraced)
{
    if (currentSceneRaytraced && !isRaytraceName(droppedPath)) return droppedPath + raytraceSuffix;
    return droppedPath;
}

DropHandler::DropHandler(bool currentSceneRaytraced, Loader load, Show show)
    : _raytraced(currentSceneRaytraced), _load(std::move(load)), _show(std::move(show))
{
}

bool DropHandler::drop(const std::vector<std::string>& paths, std::string& error)
{
    if (paths.empty())
    {
        error = "nothing was dropped";
        return false;
    }
    const std::string name = dropTargetName(paths.back(), _raytraced);
    osg::ref_ptr<osg::Node> scene = _load(name, error);
    if (!scene) return false;
    _current = name;
    _show(*scene);
    return true;
}

} // namespace osgrt
