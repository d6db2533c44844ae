#ifndef OSGRT_HEADLESS_FRAMEBUFFERCAPTURE_H
#define OSGRT_HEADLESS_FRAMEBUFFERCAPTURE_H

#include <osg/Camera>
#include <osg/Image>
#include <osg/ref_ptr>

#include <string>

namespace osgrt
{

/** Reads back what the camera rendered in its last frame: its viewport of the context's own
 * framebuffer (GraphicsContext::getDefaultFboId()), from the camera's read buffer, as a GL_RGBA /
 * GL_FLOAT image (rows bottom to top, as osg::Image stores them). Makes the camera's context
 * current for the read and releases it afterwards, so call it between frames from the thread that
 * renders. Returns null and sets error when there is no realized context or GL reports an error.*/
osg::ref_ptr<osg::Image> captureFramebuffer(osg::Camera& camera, std::string& error);

} // namespace osgrt

#endif
