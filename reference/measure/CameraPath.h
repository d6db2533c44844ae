#ifndef OSGRT_REFERENCE_CAMERAPATH_H
#define OSGRT_REFERENCE_CAMERAPATH_H

#include "tracer/ViewerCamera.h"

#include <osg/Vec3d>

#include <vector>

namespace osgrt::reference
{

/// One camera of a path, as osgrt-render's and osgrt-reference's --camera take it.
struct LookAt
{
    osg::Vec3d eye, center, up;
};

/// A pan from `start`: camera i turns about the eye's own up axis by the angle that moves what
/// the image centre shows by i * pixelsPerFrame pixels to the left, atan(2 i s / (W P00))
/// (P00: the projection's x scale after the aspect rescale, W: the image width), so the picture
/// slides by exactly that many pixels at its centre, and by nearly as many elsewhere (a
/// rotation, no parallax). Camera 0 is `start` itself, written as a look-at; `distance` places
/// each centre along the view direction (it changes nothing else).
std::vector<LookAt> panPath(const ViewerCamera& start, double distance, int frames,
                            double pixelsPerFrame);

} // namespace osgrt::reference

#endif
