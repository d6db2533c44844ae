#ifndef OSGRT_VIEW_DROPHANDLER_H
#define OSGRT_VIEW_DROPHANDLER_H

#include <osg/Node>
#include <osg/ref_ptr>

#include <functional>
#include <string>
#include <vector>

namespace osgrt
{

/** The name to load for a file dropped on the window: the dropped path, with ".raytrace"
 * appended when the scene shown was loaded through the raytrace pseudo-loader (and the path
 * does not already end in it), so the dropped model gets mirrors too.*/
std::string dropTargetName(const std::string& droppedPath, bool currentSceneRaytraced);

/** Whether a scene file name goes through the raytrace pseudo-loader (ends in ".raytrace").*/
bool isRaytraceName(const std::string& sceneName);

/** What happens when files are dropped on the window, without the window: the last dropped
 * path is loaded (a drop of several files shows the last, as a viewer shows one scene) and, if
 * it loads, replaces the scene; otherwise the scene stays and the reason is reported.*/
class DropHandler
{
public:
    using Loader =
        std::function<osg::ref_ptr<osg::Node>(const std::string& name, std::string& error)>;
    using Show = std::function<void(osg::Node& scene)>;

    DropHandler(bool currentSceneRaytraced, Loader load, Show show);

    /** Returns false (error says why, naming the file) when nothing new is shown.*/
    bool drop(const std::vector<std::string>& paths, std::string& error);

    bool currentSceneRaytraced() const { return _raytraced; }
    const std::string& currentSceneName() const { return _current; }

private:
    bool _raytraced;
    std::string _current;
    Loader _load;
    Show _show;
};

} // namespace osgrt

#endif
