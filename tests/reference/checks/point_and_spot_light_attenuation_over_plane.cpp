// A diffuse plane z = 0 under a positional light 2 units above its origin, seen from straight
// above: at a point P at distance d from the light, with nothing but the diffuse term left
// (no ambient anywhere, no specular), GL 2.1 spec 2.14.1 gives
//   c = att * spot * (n . L) * d_cm * d_cl,  att = 1 / (k0 + k1 d + k2 d^2),  n . L = 2 / d,
// and for a spot light along -z with cutoff 20 degrees and exponent 4
//   spot = (cos theta)^4 with cos theta = 2 / d inside the cone, 0 outside.
// Checked at pixels whose points lie at known, different distances.

#include "ReferenceChecks.h"
#include "SceneBuilding.h"
#include "TestScenes.h"

#include <osg/LightModel>

#include <cmath>

namespace
{

const double k0 = 0.5, k1 = 0.25, k2 = 0.125;
const double materialDiffuse = 0.8;
const osg::Vec3d lightPosition(0.0, 0.0, 2.0);
const double cutoffDegrees = 20.0, spotExponent = 4.0;

osg::ref_ptr<osg::Group> makeScene(bool spot)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
    material->setDiffuse(osg::Material::FRONT_AND_BACK,
                         osg::Vec4(materialDiffuse, materialDiffuse, materialDiffuse, 1));
    osg::ref_ptr<osg::Geode> plane = osgrt::scenes::makeObject(
        "plane",
        osgrt::scenes::makeQuad(osg::Vec3(-20, -20, 0), osg::Vec3(40, 0, 0), osg::Vec3(0, 40, 0))
            .get(),
        material.get());
    osg::ref_ptr<osg::LightModel> lightModel = new osg::LightModel;
    lightModel->setAmbientIntensity(osg::Vec4(0, 0, 0, 1));
    plane->getOrCreateStateSet()->setAttributeAndModes(lightModel.get());
    root->addChild(plane);

    osg::ref_ptr<osg::Light> light = new osg::Light(0);
    light->setPosition(osg::Vec4(lightPosition, 1.0f));
    light->setAmbient(osg::Vec4(0, 0, 0, 1));
    light->setDiffuse(osg::Vec4(1, 1, 1, 1));
    light->setSpecular(osg::Vec4(0, 0, 0, 1));
    light->setConstantAttenuation(k0);
    light->setLinearAttenuation(k1);
    light->setQuadraticAttenuation(k2);
    if (spot)
    {
        light->setDirection(osg::Vec3(0, 0, -1));
        light->setSpotCutoff(cutoffDegrees);
        light->setSpotExponent(spotExponent);
    }
    root->addChild(osgrt_test::makeLightSource(light.get()));
    return root;
}

double expectedGrey(const osg::Vec3d& point, bool spot)
{
    const double distance = (lightPosition - point).length();
    const double cosine = 2.0 / distance; // n . L and also the spot cosine: both are L_z
    double factor = 1.0;
    if (spot)
        factor = cosine >= std::cos(osg::DegreesToRadians(cutoffDegrees))
                     ? std::pow(cosine, spotExponent)
                     : 0.0;
    return factor * cosine * materialDiffuse / (k0 + k1 * distance + k2 * distance * distance);
}

} // namespace

int main()
{
    const osgrt::reference::CameraRequest request =
        osgrt_test::lookAt(osg::Vec3d(0, 0, 10), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 1, 0), 41, 41);
    // Pixel 20 is the centre column/row (41 is odd): its point is the origin, d = 2 exactly.
    const int pixels[][2] = {{20, 20}, {22, 20}, {20, 25}, {30, 20}, {5, 36}, {0, 0}};

    for (bool spot : {false, true})
    {
        osg::ref_ptr<osg::Group> scene = makeScene(spot);
        const osgrt_test::InProcessRender render = osgrt_test::renderInProcess(*scene, request, 0);
        for (const auto& p : pixels)
        {
            const double grey =
                expectedGrey(osgrt_test::handHitOnPlaneZ(request, p[0], p[1], 0.0), spot);
            CHECK_COLOUR(osgrt_test::pixel(render.images.colour, p[0], p[1]),
                         osg::Vec4d(grey, grey, grey, 1.0), 2e-6);
        }
        // The centre: d = 2, n.L = 1, att = 1 / (0.5 + 0.5 + 0.5), spot = 1^4.
        CHECK_NEAR(double(render.images.colour.at(20, 20, 0)), 0.8 / 1.5, 1e-6);
    }

    // The spot cone must actually cut: pixel (30,20) lies outside it (1.27 units off-axis at
    // height 2: 32 degrees), pixel (22,20) inside (0.25 units: 7 degrees).
    CHECK(expectedGrey(osgrt_test::handHitOnPlaneZ(request, 30, 20, 0.0), true) == 0.0);
    CHECK(expectedGrey(osgrt_test::handHitOnPlaneZ(request, 22, 20, 0.0), true) > 0.1);
    return osgrt_test::finishChecks("point_and_spot_light_attenuation_over_plane");
}
