#include "headless/OSMesaGraphicsContext.h"

#include <osg/GL>
#include <osg/Notify>
#include <osg/State>

#include <GL/osmesa.h>

#include <new>
#include <sstream>

namespace osgrt
{

namespace
{

std::string describeRequest(int major, int minor, const osg::GraphicsContext::Traits& traits)
{
    std::ostringstream text;
    text << "an OpenGL " << major << "." << minor << " compatibility-profile context (RGBA, "
         << traits.depth << "-bit depth, " << traits.stencil << "-bit stencil)";
    return text.str();
}

} // namespace

OSMesaGraphicsContext::OSMesaGraphicsContext(osg::GraphicsContext::Traits* traits)
    : _context(0), _bufferWidth(0), _bufferHeight(0), _colorType(0), _requestedMajor(0),
      _requestedMinor(0), _realized(false)
{
    _traits = traits;

    if (!createContext())
    {
        OSG_WARN << "osgrt::OSMesaGraphicsContext: " << _error << std::endl;
        return;
    }

    attachNewState();
}

std::string OSMesaGraphicsContext::describeBackend() const
{
    return "libOSMesa, a colour buffer in client memory";
}

OSMesaGraphicsContext::~OSMesaGraphicsContext()
{
    close(true);
}

bool OSMesaGraphicsContext::createContext()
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
    const std::string request = describeRequest(_requestedMajor, _requestedMinor, *_traits);
    if (_traits->width <= 0 || _traits->height <= 0)
    {
        std::ostringstream text;
        text << "cannot create " << request << " of " << _traits->width << "x" << _traits->height
             << " pixels: width and height must be positive";
        _error = text.str();
        return false;
    }

    try
    {
        _colorBuffer.assign(size_t(_traits->width) * size_t(_traits->height) * 4, 0.0f);
    }
    catch (const std::bad_alloc&)
    {
        std::ostringstream text;
        text << "cannot allocate the " << _traits->width << "x" << _traits->height
             << " float colour buffer for " << request;
        _error = text.str();
        return false;
    }
    _bufferWidth = _traits->width;
    _bufferHeight = _traits->height;

    OSMesaContext shareWith = 0;
    if (const OSMesaGraphicsContext* shared =
            dynamic_cast<const OSMesaGraphicsContext*>(_traits->sharedContext.get()))
    {
        shareWith = shared->getOSMesaContext();
    }

    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              int(_traits->depth),
                              OSMESA_STENCIL_BITS,
                              int(_traits->stencil),
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              _requestedMajor,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              _requestedMinor,
                              0};
    _context = OSMesaCreateContextAttribs(attributes, shareWith);
    if (!_context)
    {
        _error = "OSMesaCreateContextAttribs could not create " + request +
                 "; Mesa offers no such version/profile here";
        _colorBuffer.clear();
        return false;
    }
    return true;
}

bool OSMesaGraphicsContext::bindBuffer()
{
    const bool firstBind = _colorType == 0;
    if (firstBind)
    {
        // Mesa decides per buffer type at bind time, so the float buffer can only be tried here.
        _colorType = GL_FLOAT;
        if (!OSMesaMakeCurrent(_context, _colorBuffer.data(), GL_FLOAT, _bufferWidth,
                               _bufferHeight))
        {
            OSG_NOTICE << "osgrt::OSMesaGraphicsContext: OSMesa refused a float colour buffer, "
                          "falling back to 8 bits per channel; read-backs are quantised"
                       << std::endl;
            _colorType = GL_UNSIGNED_BYTE;
        }
    }

    if ((!firstBind || _colorType == GL_UNSIGNED_BYTE) &&
        !OSMesaMakeCurrent(_context, _colorBuffer.data(), _colorType, _bufferWidth, _bufferHeight))
    {
        std::ostringstream text;
        text << "OSMesaMakeCurrent refused a " << _bufferWidth << "x" << _bufferHeight << " "
             << (_colorType == GL_FLOAT ? "float" : "8-bit")
             << " colour buffer (larger than Mesa's maximum size?)";
        _error = text.str();
        OSG_WARN << "osgrt::OSMesaGraphicsContext: " << _error << std::endl;
        return false;
    }

    // The gl* symbols this process resolved may belong to GLVND's libGL rather than libOSMesa
    // (see headless/CMakeLists.txt); its stubs ignore an OSMesa context and every frame would
    // silently come out black. A current context always has a version string, a stub none.
    if (firstBind && !glGetString(GL_VERSION))
    {
        _error = "OSMesa's context is current but GL calls do not reach it: another libGL "
                 "precedes libOSMesa in the symbol lookup order (link osgRaytrace::headless "
                 "before the OSG libraries; no LD_PRELOAD of libGL)";
        OSG_WARN << "osgrt::OSMesaGraphicsContext: " << _error << std::endl;
        OSMesaMakeCurrent(0, 0, 0, 0, 0);
        _colorType = 0;
        return false;
    }
    return true;
}

bool OSMesaGraphicsContext::realizeImplementation()
{
    if (!_context)
    {
        OSG_WARN << "osgrt::OSMesaGraphicsContext: cannot realize: " << _error << std::endl;
        return false;
    }
    _realized = true;
    return true;
}

void OSMesaGraphicsContext::closeImplementation()
{
    if (_context)
    {
        if (OSMesaGetCurrentContext() == _context) OSMesaMakeCurrent(0, 0, 0, 0, 0);
        OSMesaDestroyContext(_context);
        _context = 0;
    }
    std::vector<float>().swap(_colorBuffer);
    _realized = false;
}

bool OSMesaGraphicsContext::makeCurrentImplementation()
{
    if (!_context) return false;
    return bindBuffer();
}

bool OSMesaGraphicsContext::makeContextCurrentImplementation(osg::GraphicsContext* /*readContext*/)
{
    // OSMesa reads from the buffer it draws to; there is no separate read drawable.
    return makeCurrentImplementation();
}

bool OSMesaGraphicsContext::releaseContextImplementation()
{
    return OSMesaMakeCurrent(0, 0, 0, 0, 0) == GL_TRUE;
}

void OSMesaGraphicsContext::swapBuffersImplementation()
{
    // Single-buffered client memory: "presenting" means the frame has finished rendering.
    glFinish();
}

void OSMesaGraphicsContext::resizedImplementation(int x, int y, int width, int height)
{
    // The base class rescales viewports and projections using the old traits, then stores the
    // new size in them.
    osg::GraphicsContext::resizedImplementation(x, y, width, height);

    if (!_context || width <= 0 || height <= 0) return;
    if (width == _bufferWidth && height == _bufferHeight) return;

    std::vector<float> resized;
    try
    {
        resized.assign(size_t(width) * size_t(height) * 4, 0.0f);
    }
    catch (const std::bad_alloc&)
    {
        std::ostringstream text;
        text << "cannot allocate a " << width << "x" << height
             << " colour buffer on resize; keeping " << _bufferWidth << "x" << _bufferHeight;
        _error = text.str();
        OSG_WARN << "osgrt::OSMesaGraphicsContext: " << _error << std::endl;
        return;
    }
    _colorBuffer.swap(resized);
    _bufferWidth = width;
    _bufferHeight = height;

    // A current context would otherwise keep drawing into the freed buffer.
    if (OSMesaGetCurrentContext() == _context) bindBuffer();
}

} // namespace osgrt

namespace osgrt
{

osg::ref_ptr<HeadlessGraphicsContext>
createHeadlessGraphicsContext(osg::GraphicsContext::Traits* traits)
{
    return new OSMesaGraphicsContext(traits);
}

} // namespace osgrt
