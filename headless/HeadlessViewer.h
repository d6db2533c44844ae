#ifndef OSGRT_HEADLESS_HEADLESSVIEWER_H
#define OSGRT_HEADLESS_HEADLESSVIEWER_H

#include "headless/HeadlessGraphicsContext.h"

#include <osg/ref_ptr>
#include <osgViewer/Viewer>

#include <string>

namespace osgrt
{

/** What a headless render asks for.*/
struct HeadlessSettings
{
    int width = 640;
    int height = 480;
    /** OpenGL version requested, "MAJOR.MINOR" (compatibility profile).*/
    std::string glVersion = "4.5";
};

/** Sets viewer up to render into an offscreen context of the given size, of the backend this
 * executable links (createHeadlessGraphicsContext()), exactly as
 * osgviewer renders into a window of that size: single-threaded, the master camera keeps the
 * osg::View default perspective (vertical field of view from osg::DisplaySettings, 29.1 degrees
 * by default), its clear colour (0.2, 0.2, 0.4, 1) and headlight, and gets osgViewer's
 * SingleWindow treatment: a viewport covering the context and the projection rescaled to its
 * aspect ratio. Draw and read buffer are the context's getRenderBuffer() (GL_FRONT of OSMesa's
 * single buffer, the colour attachment of EGL's framebuffer object). GL errors are
 * checked once per attribute (osg::State::ONCE_PER_ATTRIBUTE).
 *
 * Like osgviewer, set the camera manipulator and scene data before calling this, so a
 * manipulator's home position sees the projection osgviewer's does.
 *
 * Returns the context (not yet realized: viewer.realize() does that), or null with error
 * saying why, e.g. which OpenGL version the driver refused.*/
osg::ref_ptr<HeadlessGraphicsContext> setUpHeadlessViewer(osgViewer::Viewer& viewer,
                                                          const HeadlessSettings& settings,
                                                          std::string& error);

} // namespace osgrt

#endif
