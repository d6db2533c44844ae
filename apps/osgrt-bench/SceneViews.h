#ifndef OSGRT_BENCH_SCENEVIEWS_H
#define OSGRT_BENCH_SCENEVIEWS_H

#include <osg/Vec3d>

#include <map>
#include <string>

namespace osgrt::bench
{

/// A look-at camera, as osgrt-render's --camera gives one.
struct SceneView
{
    osg::Vec3d eye, center, up;
    std::string text; ///< as written in the file, for the report
};

/// Reads lines `SCENE ex,ey,ez,cx,cy,cz,ux,uy,uz` (SCENE: a file name without folder; '#'
/// starts a comment line) into views. On a malformed line returns false with `error` naming the
/// file, the line and the problem.
bool readSceneViews(const std::string& file, std::map<std::string, SceneView>& views,
                    std::string& error);

} // namespace osgrt::bench

#endif
