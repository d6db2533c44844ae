#ifndef OSGRT_HEADLESS_HEADLESSGRAPHICSCONTEXT_H
#define OSGRT_HEADLESS_HEADLESSGRAPHICSCONTEXT_H

#include <osg/GraphicsContext>

#include <osg/ref_ptr>

#include <iosfwd>
#include <string>

namespace osgrt
{

/** What every offscreen context of headless/ offers beside osg::GraphicsContext, whichever
 * library renders it (OSMesaGraphicsContext, EGLGraphicsContext). An executable links exactly
 * one of them (see headless/CMakeLists.txt for why never both).*/
class HeadlessGraphicsContext : public osg::GraphicsContext
{
public:
    /** Why the context could not be created or made current; empty when all went well.*/
    const std::string& getError() const { return _error; }

    /** GL_FLOAT when the colour buffer holds floats, GL_UNSIGNED_BYTE after a fallback, 0 before
     * the first makeCurrent().*/
    virtual GLenum getColorBufferType() const = 0;

    /** The buffer cameras draw into and read from: GL_FRONT of OSMesa's single-buffered client
     * memory, or the colour attachment of the framebuffer object an EGL context renders into.*/
    virtual GLenum getRenderBuffer() const = 0;

    /** "osmesa" or "egl", as --backend names it.*/
    virtual const char* getBackendName() const = 0;

    /** One line on how the context was made, e.g. "EGL 1.5, platform surfaceless".*/
    virtual std::string describeBackend() const = 0;

protected:
    /** Gives the context a new osg::State, with the shared context's ID when the traits name
     * one, as osgViewer's own windows do; for the backends' constructors.*/
    void attachNewState();

    /** Reads the traits' glContextVersion ("MAJOR.MINOR", nothing after it).*/
    static bool parseGLVersion(const std::string& text, int& major, int& minor);

    std::string _error;
};

/** A new context of the backend this executable links: OSMesaGraphicsContext.cpp defines it in
 * osgRaytrace::headless, EGLGraphicsContext.cpp in osgRaytrace::headless_egl.*/
osg::ref_ptr<HeadlessGraphicsContext>
createHeadlessGraphicsContext(osg::GraphicsContext::Traits* traits);

/** Writes "prefix: backend: NAME (HOW CHOSEN): DESCRIPTION", where HOW CHOSEN is what the
 * backend front (headless/BackendFront.h) put in OSGRT_BACKEND_CHOSEN_BY, or "direct" for an
 * executable started without one.*/
void printBackend(std::ostream& out, const std::string& prefix,
                  const HeadlessGraphicsContext& context);

} // namespace osgrt

#endif
