// A lit quad under one directional light: every reference pixel must equal the GL lighting
// equation (GL 2.1 spec, 2.14.1) worked out term by term here, for osgviewer's non-local viewer
// (the same colour everywhere) and for a LightModel with a local viewer (the highlight moves
// with the point, so the pixels differ and are each checked at their own world point).

#include "ReferenceChecks.h"
#include "SceneBuilding.h"
#include "TestScenes.h"

#include <osg/LightModel>

#include <algorithm>
#include <cmath>

namespace
{

const osg::Vec4 ambient(0.2f, 0.1f, 0.3f, 1.0f);
const osg::Vec4 diffuse(0.6f, 0.5f, 0.4f, 1.0f);
const osg::Vec4 specular(0.5f, 0.5f, 0.5f, 1.0f);
const osg::Vec4 emission(0.05f, 0.0f, 0.0f, 1.0f);
const float shininess = 20.0f;
const osg::Vec4 lightAmbient(0.1f, 0.1f, 0.1f, 1.0f);
const osg::Vec4 lightDiffuse(0.9f, 0.8f, 0.7f, 1.0f);
const osg::Vec4 lightSpecular(1.0f, 0.9f, 0.8f, 1.0f);
const osg::Vec4 globalAmbient(0.1f, 0.1f, 0.1f, 1.0f); // osgviewer's LightModel
const osg::Vec3d towardsLight = osg::Vec3d(1.0, 0.0, 2.0) / std::sqrt(5.0);

osg::ref_ptr<osg::Group> makeScene(bool localViewer)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setAmbient(osg::Material::FRONT_AND_BACK, ambient);
    material->setDiffuse(osg::Material::FRONT_AND_BACK, diffuse);
    material->setSpecular(osg::Material::FRONT_AND_BACK, specular);
    material->setEmission(osg::Material::FRONT_AND_BACK, emission);
    material->setShininess(osg::Material::FRONT_AND_BACK, shininess);
    osg::ref_ptr<osg::Geode> quad = osgrt::scenes::makeObject(
        "quad",
        osgrt::scenes::makeQuad(osg::Vec3(-10, -10, 0), osg::Vec3(20, 0, 0), osg::Vec3(0, 20, 0))
            .get(),
        material.get());
    if (localViewer)
    {
        osg::ref_ptr<osg::LightModel> lightModel = new osg::LightModel;
        lightModel->setAmbientIntensity(globalAmbient);
        lightModel->setLocalViewer(true);
        quad->getOrCreateStateSet()->setAttributeAndModes(lightModel.get());
    }
    root->addChild(quad);

    // Light 0 replaces osgviewer's headlight (same GL light number).
    osg::ref_ptr<osg::Light> light = new osg::Light(0);
    light->setPosition(osg::Vec4(1.0f, 0.0f, 2.0f, 0.0f));
    light->setAmbient(lightAmbient);
    light->setDiffuse(lightDiffuse);
    light->setSpecular(lightSpecular);
    root->addChild(osgrt_test::makeLightSource(light.get()));
    return root;
}

/// c = e + a*a_cs + a*a_cl + (n.L) d*d_cl + (n.h)^s s*s_cl, with n = +z, clamped; alpha d.a.
osg::Vec4d expectedColour(const osg::Vec3d& toViewer)
{
    const osg::Vec3d normal(0.0, 0.0, 1.0);
    const double nDotL = normal * towardsLight; // 2 / sqrt(5) > 0, so f = 1
    osg::Vec3d halfway = towardsLight + toViewer;
    halfway.normalize();
    const double specularFactor = std::pow(std::max(0.0, normal * halfway), double(shininess));
    osg::Vec4d colour;
    for (int c = 0; c < 3; ++c)
        colour[c] = std::clamp(double(emission[c]) + double(ambient[c]) * globalAmbient[c] +
                                   double(ambient[c]) * lightAmbient[c] +
                                   nDotL * diffuse[c] * lightDiffuse[c] +
                                   specularFactor * specular[c] * lightSpecular[c],
                               0.0, 1.0);
    colour[3] = diffuse[3];
    return colour;
}

} // namespace

int main()
{
    const osg::Vec3d eye(0.0, -4.0, 6.0), center(0.0, 0.0, 0.0), up(0.0, 0.0, 1.0);
    const osgrt::reference::CameraRequest request = osgrt_test::lookAt(eye, center, up, 41, 31);
    const int pixels[][2] = {{20, 15}, {3, 3}, {37, 4}, {5, 27}, {35, 26}, {20, 0}};
    // The stored image is float: 2^-24 relative rounding, far below this.
    const double tolerance = 2e-6;

    // Non-local viewer: VP_e is eye-space +z, i.e. from the look-at centre towards the eye.
    osg::Vec3d infiniteViewer = eye - center;
    infiniteViewer.normalize();
    {
        osg::ref_ptr<osg::Group> scene = makeScene(false);
        const osgrt_test::InProcessRender render = osgrt_test::renderInProcess(*scene, request, 0);
        CHECK_EQ(render.collected.lights.size(), std::size_t(1));
        for (const auto& p : pixels)
            CHECK_COLOUR(osgrt_test::pixel(render.images.colour, p[0], p[1]),
                         expectedColour(infiniteViewer), tolerance);
    }

    // Local viewer: VP_e = normalize(eye - P) at the pixel's own point of the plane z = 0.
    {
        osg::ref_ptr<osg::Group> scene = makeScene(true);
        const osgrt_test::InProcessRender render = osgrt_test::renderInProcess(*scene, request, 0);
        for (const auto& p : pixels)
        {
            osg::Vec3d toEye = eye - osgrt_test::handHitOnPlaneZ(request, p[0], p[1], 0.0);
            toEye.normalize();
            CHECK_COLOUR(osgrt_test::pixel(render.images.colour, p[0], p[1]), expectedColour(toEye),
                         tolerance);
        }
        // The two viewers must give visibly different highlights at the corners, or the
        // local-viewer check above would prove nothing.
        osg::Vec3d cornerToEye = eye - osgrt_test::handHitOnPlaneZ(request, 3, 3, 0.0);
        cornerToEye.normalize();
        CHECK(!osgrt_test::nearColour(expectedColour(cornerToEye), expectedColour(infiniteViewer),
                                      0.01));
    }
    return osgrt_test::finishChecks("directional_light_lambert_phong_local_and_infinite_viewer");
}
