// Renders a flat-coloured full-viewport quad into an OSMesaGraphicsContext, resizes the context
// with GraphicsContext::resized() as a window system would, and renders again. Passes when each
// read-back has the context's current size and every pixel the quad's colour: the colour buffer
// was reallocated and rebound, and OSG's resize logic moved the viewport along.

#include "FullViewportViewer.h"
#include "headless/FramebufferCapture.h"

#include <osg/Geometry>
#include <osgViewer/Viewer>

#include <cmath>
#include <iostream>

namespace
{

const osg::Vec4 quadColour(0.25f, 0.5f, 0.75f, 1.0f);

osg::ref_ptr<osg::Node> createFlatQuad()
{
    osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(
        osg::Vec3(-1.0f, -1.0f, 0.0f), osg::Vec3(2.0f, 0.0f, 0.0f), osg::Vec3(0.0f, 2.0f, 0.0f));
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array(osg::Array::BIND_OVERALL);
    colours->push_back(quadColour);
    quad->setColorArray(colours.get());
    quad->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    return quad;
}

bool frameMatches(osgViewer::Viewer& viewer, int width, int height)
{
    viewer.frame();
    std::string error;
    osg::ref_ptr<osg::Image> image = osgrt::captureFramebuffer(*viewer.getCamera(), error);
    if (!image)
    {
        std::cout << "FAIL: " << error << std::endl;
        return false;
    }
    int wrong = 0;
    for (int t = 0; t < image->t(); ++t)
        for (int s = 0; s < image->s(); ++s)
        {
            const osg::Vec4 pixel = image->getColor(s, t);
            for (int c = 0; c < 4; ++c)
                if (!(std::fabs(pixel[c] - quadColour[c]) <= 1e-6f))
                {
                    ++wrong;
                    break;
                }
        }
    const bool pass = image->s() == width && image->t() == height && wrong == 0;
    std::cout << (pass ? "ok:   " : "FAIL: ") << "expected " << width << "x" << height
              << ", read back " << image->s() << "x" << image->t() << " with " << wrong
              << " pixels not the quad's colour" << std::endl;
    return pass;
}

} // namespace

int main()
{
    osgViewer::Viewer viewer;
    viewer.setSceneData(createFlatQuad().get());
    std::string error;
    osg::ref_ptr<osgrt::HeadlessGraphicsContext> context =
        osgrt::test::setUpFullViewportViewer(viewer, 32, 8, error);
    if (!context)
    {
        std::cout << "FAIL: " << error << std::endl;
        return 1;
    }
    viewer.realize();

    bool pass = frameMatches(viewer, 32, 8);
    context->resized(0, 0, 16, 24);
    pass &= frameMatches(viewer, 16, 24);
    context->resized(0, 0, 48, 40);
    pass &= frameMatches(viewer, 48, 40);

    std::cout << (pass ? "PASS" : "FAIL") << std::endl;
    return pass ? 0 : 1;
}
