// lit_quad_check SCENE IMAGE EYE CENTER     (EYE, CENTER: x,y,z, the --camera given to
// osgrt-render)
//
// Checks a render of scenes/lit-quad.osgt against fixed-function lighting worked out by hand:
// the quad's centre must have the OpenGL lighting equation's colour for its Material under
// osgviewer's headlight, the corners osgviewer's clear colour.
//
// The expected values come from OSG's source, not from a render:
// - osg::View::setLightingMode(HEADLIGHT) (src/osg/View.cpp): light 0 with ambient (0,0,0,1),
//   diffuse (0.8,0.8,0.8,1), specular (1,1,1,1); osg::Light's constructor (src/osg/Light.cpp)
//   puts it at (0,0,1,0), a directional light along eye-space +z, i.e. from the camera.
// - osgUtil::SceneView::setDefaults(HEADLIGHT) (src/osgUtil/SceneView.cpp): a LightModel with
//   global ambient (0.1,0.1,0.1,1), local viewer off.
// - osg::View's constructor: clear colour (0.2,0.2,0.4,1).
// The program first confirms that the OSG it runs on still has these defaults.
//
// Fixed-function lighting (OpenGL 2.1 spec, 2.14.1), with L the unit direction to the light,
// N the unit normal, H = normalize(L + (0,0,1)) for a non-local viewer:
//   colour = Me + Ma*Ga + La*Ma + max(N.L,0)*Ld*Md + [N.L>0] * max(N.H,0)^shininess * Ls*Ms
//   alpha  = Md.a, every channel clamped to [0,1].
// For a headlight, L in world space is the unit vector from the look-at centre to the eye.

#include "ImagePixels.h"

#include <osg/Geometry>
#include <osg/LightModel>
#include <osg/Material>
#include <osg/NodeVisitor>
#include <osg/Transform>
#include <osgDB/ReadFile>
#include <osgUtil/SceneView>
#include <osgViewer/View>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <vector>

namespace
{

const osg::Vec4 headlightAmbient(0.0f, 0.0f, 0.0f, 1.0f);
const osg::Vec4 headlightDiffuse(0.8f, 0.8f, 0.8f, 1.0f);
const osg::Vec4 headlightSpecular(1.0f, 1.0f, 1.0f, 1.0f);
const osg::Vec4 headlightPosition(0.0f, 0.0f, 1.0f, 0.0f);
const osg::Vec4 lightModelAmbient(0.1f, 0.1f, 0.1f, 1.0f);
const osg::Vec4 clearColour(0.2f, 0.2f, 0.4f, 1.0f);

bool check(bool condition, const std::string& what)
{
    std::cout << (condition ? "ok:   " : "FAIL: ") << what << std::endl;
    return condition;
}

bool osgDefaultsAreAsDocumented()
{
    osg::ref_ptr<osgViewer::View> view = new osgViewer::View;
    const osg::Light* light = view->getLight();
    osg::ref_ptr<osgUtil::SceneView> sceneView = new osgUtil::SceneView;
    sceneView->setDefaults(osgUtil::SceneView::HEADLIGHT);
    const osg::LightModel* lightModel = dynamic_cast<const osg::LightModel*>(
        sceneView->getGlobalStateSet()->getAttribute(osg::StateAttribute::LIGHTMODEL));

    bool same = check(view->getLightingMode() == osg::View::HEADLIGHT && light,
                      "osgViewer::View lights the scene with a headlight");
    same &= light && check(light->getAmbient() == headlightAmbient &&
                               light->getDiffuse() == headlightDiffuse &&
                               light->getSpecular() == headlightSpecular &&
                               light->getPosition() == headlightPosition,
                           "the headlight has the documented colours and eye-space position");
    same &= check(lightModel && lightModel->getAmbientIntensity() == lightModelAmbient &&
                      !lightModel->getLocalViewer(),
                  "SceneView's LightModel has global ambient 0.1 and no local viewer");
    same &= check(view->getCamera()->getClearColor() == clearColour,
                  "osg::View clears to (0.2, 0.2, 0.4, 1)");
    return same;
}

/** Finds the scene's Material and the quad's overall normal in world space, so the quad may sit
 * under transforms, e.g. from the rot pseudo-loader.*/
class QuadFinder : public osg::NodeVisitor
{
public:
    QuadFinder() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}

    void apply(osg::Node& node) override
    {
        collect(node.getStateSet());
        traverse(node);
    }
    void apply(osg::Drawable& drawable) override
    {
        collect(drawable.getStateSet());
        const osg::Geometry* geometry = drawable.asGeometry();
        const osg::Vec3Array* normals =
            geometry ? dynamic_cast<const osg::Vec3Array*>(geometry->getNormalArray()) : nullptr;
        if (normals && normals->getBinding() == osg::Array::BIND_OVERALL && normals->size() == 1)
        {
            // Normals transform by the inverse transpose: n * (M^-1)^T = M^-1 * n for row vectors.
            const osg::Matrix localToWorld = osg::computeLocalToWorld(getNodePath());
            osg::Vec3 normal =
                osg::Matrix::transform3x3(osg::Matrix::inverse(localToWorld), (*normals)[0]);
            normal.normalize();
            overallNormals.push_back(normal);
        }
        else
            ++otherDrawables;
    }

    std::vector<const osg::Material*> materials;
    std::vector<osg::Vec3> overallNormals;
    int otherDrawables = 0;

private:
    void collect(const osg::StateSet* stateSet)
    {
        if (!stateSet) return;
        if (const osg::Material* material = dynamic_cast<const osg::Material*>(
                stateSet->getAttribute(osg::StateAttribute::MATERIAL)))
            materials.push_back(material);
    }
};

osg::Vec4 multiply(const osg::Vec4& a, const osg::Vec4& b)
{
    return osg::Vec4(a.r() * b.r(), a.g() * b.g(), a.b() * b.b(), a.a() * b.a());
}

osg::Vec4 expectedColour(const osg::Material& material, const osg::Vec3& normal,
                         const osg::Vec3& toLight)
{
    const osg::Material::Face front = osg::Material::FRONT;
    const float nDotL = std::max(0.0f, normal * toLight);
    // Headlight and non-local viewer: H = normalize(L + eye-space +z) = L, so N.H = N.L.
    const float nDotH = nDotL;
    osg::Vec4 colour = material.getEmission(front) +
                       multiply(material.getAmbient(front), lightModelAmbient) +
                       multiply(material.getAmbient(front), headlightAmbient) +
                       multiply(material.getDiffuse(front), headlightDiffuse) * nDotL;
    if (nDotL > 0.0f)
        colour += multiply(material.getSpecular(front), headlightSpecular) *
                  std::pow(nDotH, material.getShininess(front));
    for (int c = 0; c < 3; ++c)
        colour[c] = osg::clampBetween(colour[c], 0.0f, 1.0f);
    colour.a() = material.getDiffuse(front).a();
    return colour;
}

/** Compares every pixel of a size x size block at (s0, t0) with expected; prints the worst.*/
bool blockMatches(const osg::Image& image, int s0, int t0, int size, const osg::Vec4& expected,
                  float tolerance, const std::string& name)
{
    float worst = 0.0f;
    osg::Vec4 worstPixel = osgrt::test::readPixel(image, s0, t0);
    for (int t = t0; t < t0 + size; ++t)
        for (int s = s0; s < s0 + size; ++s)
        {
            const osg::Vec4 pixel = osgrt::test::readPixel(image, s, t);
            for (int c = 0; c < 4; ++c)
            {
                const float difference = std::fabs(pixel[c] - expected[c]);
                if (!(difference <= worst)) // also catches NaN
                {
                    worst = std::isnan(difference) ? INFINITY : difference;
                    worstPixel = pixel;
                }
            }
        }
    char line[256];
    std::snprintf(line, sizeof(line),
                  "%s: measured (%.5f, %.5f, %.5f, %.5f), expected (%.5f, %.5f, %.5f, %.5f), "
                  "worst difference %.5f of %dx%d pixels, tolerance %.5f",
                  name.c_str(), worstPixel.r(), worstPixel.g(), worstPixel.b(), worstPixel.a(),
                  expected.r(), expected.g(), expected.b(), expected.a(), worst, size, size,
                  tolerance);
    return check(worst <= tolerance, line);
}

bool parseVec3(const char* text, osg::Vec3& value)
{
    char trailing = 0;
    return std::sscanf(text, "%f,%f,%f%c", &value.x(), &value.y(), &value.z(), &trailing) == 3;
}

} // namespace

int main(int argc, char** argv)
{
    osg::Vec3 eye, center;
    if (argc != 5 || !parseVec3(argv[3], eye) || !parseVec3(argv[4], center))
    {
        std::cerr << "usage: " << argv[0] << " SCENE IMAGE EYE(x,y,z) CENTER(x,y,z)" << std::endl;
        return 2;
    }

    bool pass = osgDefaultsAreAsDocumented();

    osg::ref_ptr<osg::Node> scene = osgDB::readRefNodeFile(argv[1]);
    QuadFinder quad;
    if (scene) scene->accept(quad);
    if (!check(scene && quad.materials.size() == 1 && quad.overallNormals.size() == 1 &&
                   quad.otherDrawables == 0,
               std::string("'") + argv[1] +
                   "' is one quad with one overall normal and one Material"))
        return 1;

    const osg::Vec3 normal = quad.overallNormals[0];
    osg::Vec3 toLight = eye - center;
    toLight.normalize();
    const osg::Vec4 expected = expectedColour(*quad.materials[0], normal, toLight);
    std::cout << "world normal (" << normal.x() << ", " << normal.y() << ", " << normal.z()
              << "), N.L = " << normal * toLight << std::endl;

    osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(argv[2]);
    if (!check(image && image->s() >= 16 && image->t() >= 16,
               std::string("'") + argv[2] + "' reads back as an image of at least 16x16"))
        return 1;

    // Half floats (EXR) keep about 3 decimal digits: 0.5 ulp at 1.0 is 4.9e-4. An 8-bit image
    // adds half a step of quantisation. The rest covers llvmpipe's float rounding.
    const GLenum dataType = image->getDataType();
    const bool floating = dataType == GL_FLOAT || dataType == GL_HALF_FLOAT;
    const float tolerance = floating ? 2e-3f : 0.5f / 255.0f + 2e-3f;
    std::cout << "image " << image->s() << "x" << image->t() << ", "
              << osgrt::test::dataTypeName(dataType) << std::endl;

    const int s = image->s(), t = image->t();
    pass &= blockMatches(*image, s / 2 - 2, t / 2 - 2, 5, expected, tolerance, "quad centre");
    pass &= blockMatches(*image, 0, 0, 3, clearColour, tolerance, "corner (0,0)");
    pass &= blockMatches(*image, s - 3, 0, 3, clearColour, tolerance, "corner (w,0)");
    pass &= blockMatches(*image, 0, t - 3, 3, clearColour, tolerance, "corner (0,h)");
    pass &= blockMatches(*image, s - 3, t - 3, 3, clearColour, tolerance, "corner (w,h)");

    std::cout << (pass ? "PASS" : "FAIL") << std::endl;
    return pass ? 0 : 1;
}
