#ifndef OSGRT_VIEW_EMBEDDEDVIEWER_H
#define OSGRT_VIEW_EMBEDDEDVIEWER_H

#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

namespace osgrt
{

/** Gives viewer an osgViewer::GraphicsWindowEmbedded of width x height framebuffer pixels for
 * a context the caller keeps current (OSG neither creates nor swaps it), single-threaded, with
 * osg::State checking for GL errors once per attribute, and the camera set up as osgViewer's
 * SingleWindow configures it (viewport, projection aspect, double-buffered draw and read).*/
osg::ref_ptr<osgViewer::GraphicsWindowEmbedded>
setUpEmbeddedViewer(osgViewer::Viewer& viewer, int width, int height, int samples);

/** The camera manipulators and event handlers osgviewer installs, except the ones that act on
 * a window OSG owns (WindowSizeHandler, ThreadingHandler): osgrt-view does full screen itself.*/
void addOsgviewerHandlers(osgViewer::Viewer& viewer);

} // namespace osgrt

#endif
