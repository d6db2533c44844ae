#ifndef OSGRT_HEADLESS_OSMESAGRAPHICSCONTEXT_H
#define OSGRT_HEADLESS_OSMESAGRAPHICSCONTEXT_H

#include "headless/HeadlessGraphicsContext.h"

#include <string>
#include <vector>

// Forward declaration of OSMesa's opaque handle so users of this header need no osmesa.h.
typedef struct osmesa_context* OSMesaContext;

namespace osgrt
{

/** A pbuffer-like offscreen osg::GraphicsContext rendered by Mesa's OSMesa (llvmpipe) into
 * client memory, so a scene renders without an X server or GPU.
 *
 * The context is created in the constructor from the traits: width/height, depth, stencil,
 * and glContextVersion ("MAJOR.MINOR", as for GraphicsWindowX11), always in the compatibility
 * profile because OSG 3.6 is built with the fixed-function pipeline. valid() is false when
 * Mesa refused the request, and getError() then names the version that was asked for.
 *
 * The colour buffer holds 32-bit floats where Mesa allows it, so glReadPixels returns the
 * unclamped, unquantised values the shaders wrote; otherwise it falls back to 8 bits.*/
class OSMesaGraphicsContext : public HeadlessGraphicsContext
{
public:
    explicit OSMesaGraphicsContext(osg::GraphicsContext::Traits* traits);

    virtual bool isSameKindAs(const Object* object) const
    {
        return dynamic_cast<const OSMesaGraphicsContext*>(object) != 0;
    }
    virtual const char* libraryName() const { return "osgRaytrace"; }
    virtual const char* className() const { return "OSMesaGraphicsContext"; }

    virtual bool valid() const { return _context != 0; }

    /** The OpenGL version requested from Mesa, as parsed from the traits.*/
    int getRequestedMajorVersion() const { return _requestedMajor; }
    int getRequestedMinorVersion() const { return _requestedMinor; }

    virtual GLenum getColorBufferType() const { return _colorType; }
    virtual GLenum getRenderBuffer() const { return GL_FRONT; }
    virtual const char* getBackendName() const { return "osmesa"; }
    virtual std::string describeBackend() const;

    /** The OSMesa handle, e.g. to share objects with another OSMesaGraphicsContext.*/
    OSMesaContext getOSMesaContext() const { return _context; }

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
    virtual ~OSMesaGraphicsContext();

    bool createContext();
    bool bindBuffer();

    OSMesaContext _context;
    // Storage for width*height RGBA floats; an 8-bit fallback uses the first quarter of it.
    std::vector<float> _colorBuffer;
    int _bufferWidth;
    int _bufferHeight;
    GLenum _colorType;
    int _requestedMajor;
    int _requestedMinor;
    bool _realized;
};

} // namespace osgrt

#endif
