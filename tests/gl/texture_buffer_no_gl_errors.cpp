// Renders one headless frame of a quad whose fragment shader reads an osg::TextureBuffer bound
// with StateSet::setTextureAttributeAndModes(), with GL errors checked once per attribute.
//
// It proves two things: the pixels equal the buffer's texels (so the buffer really binds), and
// the GL error count is what --expect says. Stock OSG 3.6.5 files GL_TEXTURE_BUFFER as a texture
// mode and calls glEnable(GL_TEXTURE_BUFFER), GL_INVALID_ENUM ("--expect stock-bug": at least one
// error); the fork's TextureBuffer declares no mode ("--expect fixed": none). This is the test
// that proves osg-patches/0001-TextureBuffer-declare-no-mode-usage.patch.
//
// --expect-osg-library PATH: the libosg this run must have loaded (e.g. Debian's, forced with
// LD_LIBRARY_PATH); exits 77 (skipped) when PATH does not exist.

#include "FullViewportViewer.h"
#include "headless/FramebufferCapture.h"
#include "headless/GLErrorCounter.h"
#include "headless/GLInfo.h"

#include <osg/Geometry>
#include <osg/Program>
#include <osg/TextureBuffer>
#include <osg/Version>
#include <osg/io_utils>
#include <osgViewer/Viewer>

#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <string>

namespace
{

const int texelCount = 8;
const int imageWidth = 4 * texelCount;
const int imageHeight = 4;
const unsigned int bufferUnit = 1;
const int skipped = 77;

std::string realPath(const std::string& path)
{
    char resolved[PATH_MAX];
    return realpath(path.c_str(), resolved) ? std::string(resolved) : path;
}

// Looked up by name rather than by &osgGetVersion, which a non-PIE build could resolve to a PLT
// entry inside this executable.
std::string loadedOsgLibrary()
{
    void* symbol = dlsym(RTLD_DEFAULT, "osgGetVersion");
    Dl_info info;
    if (!symbol || !dladdr(symbol, &info) || !info.dli_fname) return "(unknown)";
    return realPath(info.dli_fname);
}

osg::Vec4f texelValue(int i)
{
    return osg::Vec4f(0.0625f + i / 8.0f, 0.1f + 0.1f * i, 1.0f - i / 8.0f, 0.25f + i / 16.0f);
}

osg::ref_ptr<osg::Node> createTexelFetchQuad()
{
    osg::ref_ptr<osg::Image> texels = new osg::Image;
    texels->allocateImage(texelCount, 1, 1, GL_RGBA, GL_FLOAT);
    texels->setInternalTextureFormat(GL_RGBA32F_ARB);
    for (int i = 0; i < texelCount; ++i)
        *reinterpret_cast<osg::Vec4f*>(texels->data(i)) = texelValue(i);

    osg::ref_ptr<osg::TextureBuffer> buffer = new osg::TextureBuffer;
    buffer->setImage(texels.get());
    buffer->setInternalFormat(GL_RGBA32F_ARB);

    osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(
        osg::Vec3(-1.0f, -1.0f, 0.0f), osg::Vec3(2.0f, 0.0f, 0.0f), osg::Vec3(0.0f, 2.0f, 0.0f));

    const std::string vertexSource = "#version 150 compatibility\n"
                                     "void main() { gl_Position = ftransform(); }\n";
    const std::string fragmentSource =
        "#version 150 compatibility\n"
        "uniform samplerBuffer texels;\n"
        "void main() { gl_FragColor = texelFetch(texels, int(gl_FragCoord.x) % " +
        std::to_string(texelCount) + "); }\n";
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(new osg::Shader(osg::Shader::VERTEX, vertexSource));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, fragmentSource));

    osg::StateSet* stateSet = quad->getOrCreateStateSet();
    stateSet->setAttributeAndModes(program.get());
    stateSet->setTextureAttributeAndModes(bufferUnit, buffer.get(), osg::StateAttribute::ON);
    stateSet->addUniform(new osg::Uniform("texels", int(bufferUnit)));
    return quad;
}

/** Returns the number of pixels that differ from the texel they fetch by more than tolerance.*/
int countMismatches(const osg::Image& image, float tolerance)
{
    int mismatches = 0;
    for (int y = 0; y < image.t(); ++y)
        for (int x = 0; x < image.s(); ++x)
        {
            const osg::Vec4f* pixel = reinterpret_cast<const osg::Vec4f*>(image.data(x, y));
            const osg::Vec4f expected = texelValue(x % texelCount);
            bool equal = true;
            for (int c = 0; c < 4; ++c)
                equal = equal && std::fabs((*pixel)[c] - expected[c]) <= tolerance;
            if (!equal && ++mismatches <= 4)
                std::cout << "  pixel (" << x << "," << y << ") = " << *pixel << ", expected texel "
                          << x % texelCount << " = " << expected << std::endl;
        }
    return mismatches;
}

} // namespace

int main(int argc, char** argv)
{
    std::string expect, expectedLibrary;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        if (std::strcmp(argv[i], "--expect") == 0)
            expect = argv[i + 1];
        else if (std::strcmp(argv[i], "--expect-osg-library") == 0)
            expectedLibrary = argv[i + 1];
    }
    if (expect != "fixed" && expect != "stock-bug")
    {
        std::cerr << "usage: " << argv[0] << " --expect fixed|stock-bug [--expect-osg-library PATH]"
                  << std::endl;
        return 2;
    }

    const std::string loaded = loadedOsgLibrary();
    std::cout << "libosg loaded: " << loaded << " (OpenSceneGraph " << osgGetVersion() << ")"
              << std::endl;
    if (!expectedLibrary.empty())
    {
        if (access(expectedLibrary.c_str(), F_OK) != 0)
        {
            std::cout << "skipped: " << expectedLibrary << " is not installed" << std::endl;
            return skipped;
        }
        if (loaded != realPath(expectedLibrary))
        {
            std::cout << "FAIL: expected to run on " << realPath(expectedLibrary) << std::endl;
            return 1;
        }
    }

    osg::ref_ptr<osgrt::GLErrorCounter> glErrors = osgrt::installGLErrorCounter();

    osgViewer::Viewer viewer;
    viewer.setSceneData(createTexelFetchQuad().get());
    // One fragment per pixel over the whole viewport, so gl_FragCoord.x picks the texel.
    std::string error;
    osg::ref_ptr<osgrt::HeadlessGraphicsContext> context =
        osgrt::test::setUpFullViewportViewer(viewer, imageWidth, imageHeight, error);
    if (!context)
    {
        std::cout << "FAIL: " << error << std::endl;
        return 1;
    }
    osg::Camera* camera = viewer.getCamera();

    viewer.realize();
    if (!viewer.isRealized() || !context->makeCurrent())
    {
        std::cout << "FAIL: cannot realize the OSMesa context: " << context->getError()
                  << std::endl;
        return 1;
    }
    osgrt::printGLInfo(std::cout, "texture_buffer_no_gl_errors", osgrt::queryCurrentGLInfo());
    context->releaseContext();

    viewer.frame();

    osg::ref_ptr<osg::Image> image = osgrt::captureFramebuffer(*camera, error);
    if (!image)
    {
        std::cout << "FAIL: " << error << std::endl;
        return 1;
    }
    // A float colour buffer returns the texels bit for bit; an 8-bit one quantises them.
    const float tolerance =
        context->getColorBufferType() == GL_FLOAT ? 0.0f : 0.5f / 255.0f + 1e-4f;
    const int mismatches = countMismatches(*image, tolerance);
    const unsigned int errorCount = glErrors->getCount();
    glErrors->uninstall();

    std::cout << "pixels differing from their texel by more than " << tolerance << ": "
              << mismatches << " of " << image->s() * image->t() << std::endl;
    std::cout << "GL errors detected: " << errorCount << " (expecting "
              << (expect == "fixed" ? "none" : "at least one") << ")" << std::endl;

    bool pass = mismatches == 0;
    if (expect == "fixed" && errorCount != 0) pass = false;
    if (expect == "stock-bug" && errorCount == 0) pass = false;
    std::cout << (pass ? "PASS" : "FAIL") << std::endl;
    return pass ? 0 : 1;
}
