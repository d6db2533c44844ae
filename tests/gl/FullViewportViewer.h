#ifndef OSGRT_TESTS_GL_FULLVIEWPORTVIEWER_H
#define OSGRT_TESTS_GL_FULLVIEWPORTVIEWER_H

#include "headless/HeadlessViewer.h"

#include <osgViewer/Viewer>

#include <string>

namespace osgrt::test
{

/** Sets `viewer` up headless at width x height with a camera that maps x, y in [-1,1] onto the
 * whole viewport (orthographic, identity view, fixed near/far), so a quad from (-1,-1) to (1,1)
 * puts exactly one fragment on every pixel. Returns null and sets error on failure; the viewer
 * is not yet realized.*/
osg::ref_ptr<HeadlessGraphicsContext> setUpFullViewportViewer(osgViewer::Viewer& viewer, int width,
                                                              int height, std::string& error);

} // namespace osgrt::test

#endif
