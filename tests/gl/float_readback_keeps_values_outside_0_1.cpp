// A fragment shader writes colours outside [0,1] into the float OSMesa colour buffer; the
// read-back must return them exactly. Proves captureFramebuffer does not clamp (GL's default
// GL_CLAMP_READ_COLOR would turn 2.5 into 1 and -0.5 into 0), so EXR screenshots keep
// highlights brighter than white.

#include "FullViewportViewer.h"
#include "headless/FramebufferCapture.h"

#include <osg/Geometry>
#include <osg/Program>
#include <osgViewer/Viewer>

#include <iostream>

namespace
{

const osg::Vec4 unclampedColour(2.5f, -0.5f, 0.25f, 1.0f);

osg::ref_ptr<osg::Node> createQuadWritingUnclampedColour()
{
    osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(
        osg::Vec3(-1.0f, -1.0f, 0.0f), osg::Vec3(2.0f, 0.0f, 0.0f), osg::Vec3(0.0f, 2.0f, 0.0f));
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(new osg::Shader(osg::Shader::VERTEX, "#version 120\n"
                                                            "void main() { gl_Position = "
                                                            "ftransform(); }\n"));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT,
                                       "#version 120\n"
                                       "uniform vec4 colour;\n"
                                       "void main() { gl_FragColor = colour; }\n"));
    osg::StateSet* state = quad->getOrCreateStateSet();
    state->setAttributeAndModes(program.get());
    state->addUniform(new osg::Uniform("colour", unclampedColour));
    return quad;
}

} // namespace

int main()
{
    osgViewer::Viewer viewer;
    viewer.setSceneData(createQuadWritingUnclampedColour().get());
    std::string error;
    osg::ref_ptr<osgrt::HeadlessGraphicsContext> context =
        osgrt::test::setUpFullViewportViewer(viewer, 8, 8, error);
    if (!context)
    {
        std::cout << "FAIL: " << error << std::endl;
        return 1;
    }
    osg::Camera* camera = viewer.getCamera();
    viewer.realize();
    viewer.frame();

    osg::ref_ptr<osg::Image> image = osgrt::captureFramebuffer(*camera, error);
    if (!image)
    {
        std::cout << "FAIL: " << error << std::endl;
        return 1;
    }
    int wrong = 0;
    for (int t = 0; t < image->t(); ++t)
        for (int s = 0; s < image->s(); ++s)
            if (image->getColor(s, t) != unclampedColour) ++wrong;
    const osg::Vec4 centre = image->getColor(4, 4);
    std::cout << "centre pixel (" << centre[0] << ", " << centre[1] << ", " << centre[2] << ", "
              << centre[3] << "), expected (2.5, -0.5, 0.25, 1); " << wrong << " of "
              << image->s() * image->t() << " pixels differ" << std::endl;
    std::cout << (wrong == 0 ? "PASS" : "FAIL") << std::endl;
    return wrong == 0 ? 0 : 1;
}
