#include "headless/FramebufferCapture.h"

#include <osg/ClampColor>
#include <osg/FrameBufferObject>
#include <osg/GLExtensions>
#include <osg/GraphicsContext>
#include <osg/Notify>
#include <osg/State>

#include <sstream>

namespace osgrt
{

osg::ref_ptr<osg::Image> captureFramebuffer(osg::Camera& camera, std::string& error)
{
    osg::GraphicsContext* context = camera.getGraphicsContext();
    const osg::Viewport* viewport = camera.getViewport();
    if (!context || !context->isRealized() || !viewport)
    {
        error = "the camera has no realized graphics context or no viewport to read back";
        return nullptr;
    }
    if (!context->makeCurrent())
    {
        error = "cannot make the camera's graphics context current to read it back";
        return nullptr;
    }

    const int x = int(viewport->x()), y = int(viewport->y());
    const int width = int(viewport->width()), height = int(viewport->height());

    osg::ref_ptr<osg::Image> image = new osg::Image;
    // Packing 1: rows are tightly packed whatever the width, and osg::Image agrees.
    image->allocateImage(width, height, 1, GL_RGBA, GL_FLOAT, 1);
    image->setInternalTextureFormat(GL_RGBA32F_ARB);

    // Errors raised after OSG's last check of the frame would otherwise be blamed on the read;
    // the wording matches osg::State's so that GLErrorCounter counts them.
    for (int pending = 0; pending < 16; ++pending)
    {
        const GLenum earlier = glGetError();
        if (earlier == GL_NO_ERROR) break;
        OSG_WARN << "Warning: detected OpenGL error number 0x" << std::hex << earlier << std::dec
                 << " pending before the framebuffer read-back" << std::endl;
    }

    // A camera rendering to an FBO may have left it bound; the context's own framebuffer is
    // wanted: the window-system one (0), or the FBO a surfaceless context registered instead.
    const osg::GLExtensions* extensions = context->getState()->get<osg::GLExtensions>();
    if (extensions && extensions->glBindFramebuffer)
        extensions->glBindFramebuffer(GL_READ_FRAMEBUFFER_EXT, context->getDefaultFboId());
    glReadBuffer(camera.getReadBuffer() != GL_NONE ? camera.getReadBuffer() : GL_FRONT);

    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    // GL_CLAMP_READ_COLOR defaults to GL_FIXED_ONLY, which Mesa applies to its float OSMesa
    // buffer as if it were fixed point: without this, highlights above 1 would come back as 1.
    const bool canUnclamp = extensions && extensions->glClampColor;
    if (canUnclamp) extensions->glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
    glReadPixels(x, y, width, height, GL_RGBA, GL_FLOAT, image->data());
    if (canUnclamp) extensions->glClampColor(GL_CLAMP_READ_COLOR, GL_FIXED_ONLY);

    const GLenum glError = glGetError();
    context->releaseContext();
    if (glError != GL_NO_ERROR)
    {
        std::ostringstream text;
        text << "glReadPixels of " << width << "x" << height
             << " GL_RGBA/GL_FLOAT failed with GL error 0x" << std::hex << glError;
        error = text.str();
        return nullptr;
    }
    return image;
}

} // namespace osgrt
