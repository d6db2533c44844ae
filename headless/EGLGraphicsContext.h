#ifndef OSGRT_HEADLESS_EGLGRAPHICSCONTEXT_H
#define OSGRT_HEADLESS_EGLGRAPHICSCONTEXT_H

#include "headless/HeadlessGraphicsContext.h"

#include <string>

namespace osgrt
{

/** An offscreen osg::GraphicsContext on EGL without a window system: a desktop OpenGL
 * (eglBindAPI(EGL_OPENGL_API)) compatibility-profile context on the display chooseEGLDisplay()
 * picks (a GPU through EGL_EXT_platform_device, or Mesa's surfaceless platform), made current
 * without a surface (EGL_KHR_surfaceless_context).
 *
 * Such a context has no default framebuffer, so the first makeCurrent() creates a framebuffer
 * object with a 32-bit float RGBA colour renderbuffer and a depth/stencil renderbuffer of the
 * traits' size, binds it at every makeCurrent() and registers it with setDefaultFboId():
 * osgUtil::RenderStage binds that id, not 0, after each render-to-texture camera. Cameras draw
 * into and read from GL_COLOR_ATTACHMENT0 (getRenderBuffer()).
 *
 * The context is created in the constructor from the traits' glContextVersion ("MAJOR.MINOR");
 * valid() is false when EGL refused it, and getError() then names the version, the profile and
 * whether a core-profile context of that version would have been possible.*/
class EGLGraphicsContext : public HeadlessGraphicsContext
{
public:
    explicit EGLGraphicsContext(osg::GraphicsContext::Traits* traits);

    virtual bool isSameKindAs(const Object* object) const
    {
        return dynamic_cast<const EGLGraphicsContext*>(object) != 0;
    }
    virtual const char* libraryName() const { return "osgRaytrace"; }
    virtual const char* className() const { return "EGLGraphicsContext"; }

    virtual bool valid() const { return _context != 0; }

    virtual GLenum getColorBufferType() const { return _framebuffer ? GL_FLOAT : 0; }
    virtual GLenum getRenderBuffer() const;
    virtual const char* getBackendName() const { return "egl"; }
    virtual std::string describeBackend() const;

    /** The EGLContext (EGL's handle is a pointer), e.g. to share objects with another context.*/
    void* getEGLContext() const { return _context; }

    virtual bool realizeImplementation();
    virtual bool isRealizedImplementation() const { return _realized; }
    virtual void closeImplementation();
    virtual bool makeCurrentImplementation();
    virtual bool makeContextCurrentImplementation(osg::GraphicsContext* readContext);
    virtual bool releaseContextImplementation();
    virtual void bindPBufferToTextureImplementation(GLenum /*buffer*/) {}
    virtual void swapBuffersImplementation();
    virtual void resizedImplementation(int x, int y, int width, int height);

protected:
    virtual ~EGLGraphicsContext();

    bool createContext();
    bool createFramebuffer();
    bool sizeFramebuffer();
    void deleteFramebuffer();

    void* _display; // EGLDisplay
    void* _context; // EGLContext
    unsigned int _framebuffer;
    unsigned int _colorRenderbuffer;
    unsigned int _depthRenderbuffer;
    int _bufferWidth;
    int _bufferHeight;
    bool _framebufferSized;
    int _requestedMajor;
    int _requestedMinor;
    bool _realized;
};

} // namespace osgrt

#endif
