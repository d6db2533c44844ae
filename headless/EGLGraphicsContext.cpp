#include "headless/EGLGraphicsContext.h"

#include "headless/EGLDisplayChoice.h"

#include <osg/FrameBufferObject>
#include <osg/GLExtensions>
#include <osg/Notify>
#include <osg/State>
#include <osg/Texture>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <sstream>

#ifndef GL_CONTEXT_PROFILE_MASK
#define GL_CONTEXT_PROFILE_MASK 0x9126
#endif
#ifndef GL_CONTEXT_COMPATIBILITY_PROFILE_BIT
#define GL_CONTEXT_COMPATIBILITY_PROFILE_BIT 0x00000002
#endif

namespace osgrt
{

namespace
{

std::string eglErrorName(EGLint error)
{
    switch (error)
    {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    }
    char text[32];
    std::snprintf(text, sizeof(text), "EGL error 0x%x", unsigned(error));
    return text;
}

/** Compatibility profile, or a core profile where probing what the driver would offer instead.
 * Profiles exist from OpenGL 3.2; EGL ignores the mask below it.*/
EGLContext createGLContext(EGLDisplay display, EGLConfig config, EGLContext shareWith, int major,
                           int minor, EGLint profile)
{
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION_KHR,
                                 major,
                                 EGL_CONTEXT_MINOR_VERSION_KHR,
                                 minor,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
                                 profile,
                                 EGL_NONE};
    return eglCreateContext(display, config, shareWith, attributes);
}

} // namespace

EGLGraphicsContext::EGLGraphicsContext(osg::GraphicsContext::Traits* traits)
    : _display(0), _context(0), _framebuffer(0), _colorRenderbuffer(0), _depthRenderbuffer(0),
      _bufferWidth(0), _bufferHeight(0), _framebufferSized(false), _requestedMajor(0),
      _requestedMinor(0), _realized(false)
{
    _traits = traits;

    if (!createContext())
    {
        OSG_WARN << "osgrt::EGLGraphicsContext: " << _error << std::endl;
        return;
    }

    attachNewState();
}

EGLGraphicsContext::~EGLGraphicsContext()
{
    close(true);
}

GLenum EGLGraphicsContext::getRenderBuffer() const
{
    return GL_COLOR_ATTACHMENT0_EXT;
}

std::string EGLGraphicsContext::describeBackend() const
{
    const EGLDisplayChoice& choice = chooseEGLDisplay();
    std::ostringstream text;
    text << "EGL " << choice.eglMajor << "." << choice.eglMinor;
    if (const char* vendor = _display ? eglQueryString(_display, EGL_VENDOR) : 0)
        text << " (" << vendor << ")";
    text << ", platform " << choice.platform << ", float framebuffer object";
    return text.str();
}

bool EGLGraphicsContext::createContext()
{
    if (!_traits)
    {
        _error = "no GraphicsContext::Traits given";
        return false;
    }
    if (!parseGLVersion(_traits->glContextVersion, _requestedMajor, _requestedMinor))
    {
        _error = "cannot parse the requested OpenGL version '" + _traits->glContextVersion +
                 "' (expected MAJOR.MINOR, e.g. 4.5)";
        return false;
    }
    std::ostringstream request;
    request << "an OpenGL " << _requestedMajor << "." << _requestedMinor
            << " compatibility-profile context";
    if (_traits->width <= 0 || _traits->height <= 0)
    {
        std::ostringstream text;
        text << "cannot create " << request.str() << " of " << _traits->width << "x"
             << _traits->height << " pixels: width and height must be positive";
        _error = text.str();
        return false;
    }
    _bufferWidth = _traits->width;
    _bufferHeight = _traits->height;

    const EGLDisplayChoice& choice = chooseEGLDisplay();
    if (!choice.display)
    {
        _error = "cannot create " + request.str() + ": " + choice.error;
        return false;
    }
    _display = choice.display;

    const char* extensions = eglQueryString(_display, EGL_EXTENSIONS);
    const std::string displayExtensions = extensions ? extensions : "";
    if (displayExtensions.find("EGL_KHR_surfaceless_context") == std::string::npos)
    {
        _error = "cannot create " + request.str() + " on EGL " + choice.platform +
                 ": the display lacks EGL_KHR_surfaceless_context";
        return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API))
    {
        _error = "cannot create " + request.str() + " on EGL " + choice.platform +
                 ": eglBindAPI(EGL_OPENGL_API) failed, this EGL offers no desktop OpenGL";
        return false;
    }

    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                       EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = 0;
    EGLint configCount = 0;
    if (!eglChooseConfig(_display, configAttributes, &config, 1, &configCount) || configCount < 1)
    {
        _error = "cannot create " + request.str() + " on EGL " + choice.platform +
                 ": no EGLConfig renders desktop OpenGL (EGL_OPENGL_BIT)";
        return false;
    }

    EGLContext shareWith = EGL_NO_CONTEXT;
    if (const EGLGraphicsContext* shared =
            dynamic_cast<const EGLGraphicsContext*>(_traits->sharedContext.get()))
        shareWith = shared->getEGLContext();

    _context = createGLContext(_display, config, shareWith, _requestedMajor, _requestedMinor,
                               EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT_KHR);
    if (_context == EGL_NO_CONTEXT)
    {
        const std::string reason = eglErrorName(eglGetError());
        // Say whether the driver only lacks the profile (a core-only driver) or the version.
        std::string instead = "no core-profile context of that version either";
        if (_requestedMajor * 10 + _requestedMinor >= 32)
        {
            EGLContext core =
                createGLContext(_display, config, EGL_NO_CONTEXT, _requestedMajor, _requestedMinor,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR);
            if (core != EGL_NO_CONTEXT)
            {
                eglDestroyContext(_display, core);
                instead = "it offers only the core profile, and OSG 3.6 as built here draws "
                          "with the fixed-function pipeline, which needs the compatibility "
                          "profile";
            }
        }
        _error = "eglCreateContext could not create " + request.str() + " on EGL " +
                 choice.platform + " (" + reason + "): " + instead;
        _context = 0;
        return false;
    }
    return true;
}

bool EGLGraphicsContext::createFramebuffer()
{
    // The GL calls below would reach another library's stubs if libOSMesa came first in the
    // lookup order (headless/CMakeLists.txt); a current context always has a version string.
    if (!glGetString(GL_VERSION))
    {
        _error = "EGL's context is current but GL calls do not reach it: another GL library "
                 "(libOSMesa?) precedes GLVND's libGL in the symbol lookup order";
        return false;
    }
    if (_requestedMajor * 10 + _requestedMinor >= 32)
    {
        GLint profile = 0;
        glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
        if (!(profile & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT))
        {
            _error = "EGL gave a context without the compatibility profile (GL_VERSION " +
                     std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) +
                     "), and OSG 3.6 as built here draws with the fixed-function pipeline, "
                     "which needs it";
            return false;
        }
    }

    osg::GLExtensions* extensions = osg::GLExtensions::Get(getState()->getContextID(), true);
    if (!extensions || !extensions->isFrameBufferObjectSupported ||
        !extensions->glGenRenderbuffers || !extensions->glFramebufferRenderbuffer)
    {
        _error = "the EGL context has no framebuffer objects (GL_ARB_framebuffer_object or "
                 "GL_EXT_framebuffer_object), and a context without a surface can render "
                 "nowhere else";
        return false;
    }
    extensions->glGenFramebuffers(1, &_framebuffer);
    extensions->glGenRenderbuffers(1, &_colorRenderbuffer);
    extensions->glGenRenderbuffers(1, &_depthRenderbuffer);
    extensions->glBindFramebuffer(GL_FRAMEBUFFER_EXT, _framebuffer);
    if (!sizeFramebuffer()) return false;
    setDefaultFboId(_framebuffer);
    return true;
}

bool EGLGraphicsContext::sizeFramebuffer()
{
    osg::GLExtensions* extensions = osg::GLExtensions::Get(getState()->getContextID(), true);
    extensions->glBindRenderbuffer(GL_RENDERBUFFER_EXT, _colorRenderbuffer);
    extensions->glRenderbufferStorage(GL_RENDERBUFFER_EXT, GL_RGBA32F_ARB, _bufferWidth,
                                      _bufferHeight);
    extensions->glBindRenderbuffer(GL_RENDERBUFFER_EXT, _depthRenderbuffer);
    extensions->glRenderbufferStorage(GL_RENDERBUFFER_EXT, GL_DEPTH24_STENCIL8_EXT, _bufferWidth,
                                      _bufferHeight);
    extensions->glBindRenderbuffer(GL_RENDERBUFFER_EXT, 0);
    extensions->glFramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                          GL_RENDERBUFFER_EXT, _colorRenderbuffer);
    // Depth and stencil from one packed buffer, attached twice: GL 2.1 has no combined point.
    extensions->glFramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT,
                                          GL_RENDERBUFFER_EXT, _depthRenderbuffer);
    extensions->glFramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT,
                                          GL_RENDERBUFFER_EXT, _depthRenderbuffer);
    const GLenum status = extensions->glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT);
    // Storage errors (a size over GL_MAX_RENDERBUFFER_SIZE) must not reach OSG's error count.
    const GLenum glError = glGetError();
    if (status != GL_FRAMEBUFFER_COMPLETE_EXT || glError != GL_NO_ERROR)
    {
        std::ostringstream text;
        text << "the " << _bufferWidth << "x" << _bufferHeight
             << " GL_RGBA32F framebuffer object is incomplete (status 0x" << std::hex << status
             << ", GL error 0x" << glError << ")";
        _error = text.str();
        return false;
    }
    _framebufferSized = true;
    return true;
}

void EGLGraphicsContext::deleteFramebuffer()
{
    if (!_framebuffer) return;
    osg::GLExtensions* extensions = osg::GLExtensions::Get(getState()->getContextID(), false);
    if (extensions && eglGetCurrentContext() == _context)
    {
        extensions->glBindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
        extensions->glDeleteFramebuffers(1, &_framebuffer);
        extensions->glDeleteRenderbuffers(1, &_colorRenderbuffer);
        extensions->glDeleteRenderbuffers(1, &_depthRenderbuffer);
    }
    _framebuffer = _colorRenderbuffer = _depthRenderbuffer = 0;
    setDefaultFboId(0);
}

bool EGLGraphicsContext::realizeImplementation()
{
    if (!_context)
    {
        OSG_WARN << "osgrt::EGLGraphicsContext: cannot realize: " << _error << std::endl;
        return false;
    }
    _realized = true;
    return true;
}

void EGLGraphicsContext::closeImplementation()
{
    if (_context)
    {
        eglBindAPI(EGL_OPENGL_API);
        if (eglGetCurrentContext() == _context)
        {
            deleteFramebuffer();
            eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        // Destroying the context frees the framebuffer objects it still owns.
        eglDestroyContext(_display, _context);
        _context = 0;
    }
    _framebuffer = _colorRenderbuffer = _depthRenderbuffer = 0;
    _realized = false;
}

bool EGLGraphicsContext::makeCurrentImplementation()
{
    if (!_context) return false;
    // The bound API is per thread, and osgViewer's draw threads are not the one that created it.
    eglBindAPI(EGL_OPENGL_API);
    if (!eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, _context))
    {
        _error = "eglMakeCurrent failed (" + eglErrorName(eglGetError()) + ")";
        OSG_WARN << "osgrt::EGLGraphicsContext: " << _error << std::endl;
        return false;
    }
    if (!_framebuffer)
    {
        if (!createFramebuffer())
        {
            OSG_WARN << "osgrt::EGLGraphicsContext: " << _error << std::endl;
            eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            return false;
        }
        return true;
    }
    osg::GLExtensions::Get(getState()->getContextID(), true)
        ->glBindFramebuffer(GL_FRAMEBUFFER_EXT, _framebuffer);
    if (!_framebufferSized && !sizeFramebuffer())
    {
        OSG_WARN << "osgrt::EGLGraphicsContext: " << _error << std::endl;
        return false;
    }
    return true;
}

bool EGLGraphicsContext::makeContextCurrentImplementation(osg::GraphicsContext* /*readContext*/)
{
    // The context reads from the framebuffer object it draws to.
    return makeCurrentImplementation();
}

bool EGLGraphicsContext::releaseContextImplementation()
{
    eglBindAPI(EGL_OPENGL_API);
    return eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT) == EGL_TRUE;
}

void EGLGraphicsContext::swapBuffersImplementation()
{
    // Nothing to present: "swapping" means the frame has finished rendering.
    glFinish();
}

void EGLGraphicsContext::resizedImplementation(int x, int y, int width, int height)
{
    // The base class rescales viewports and projections using the old traits, then stores the
    // new size in them.
    osg::GraphicsContext::resizedImplementation(x, y, width, height);

    if (!_context || width <= 0 || height <= 0) return;
    if (width == _bufferWidth && height == _bufferHeight) return;
    _bufferWidth = width;
    _bufferHeight = height;
    _framebufferSized = false;
    // Resized now when current, else at the next makeCurrent().
    if (_framebuffer && eglGetCurrentContext() == _context && !sizeFramebuffer())
        OSG_WARN << "osgrt::EGLGraphicsContext: " << _error << std::endl;
}

} // namespace osgrt

namespace osgrt
{

osg::ref_ptr<HeadlessGraphicsContext>
createHeadlessGraphicsContext(osg::GraphicsContext::Traits* traits)
{
    return new EGLGraphicsContext(traits);
}

} // namespace osgrt
