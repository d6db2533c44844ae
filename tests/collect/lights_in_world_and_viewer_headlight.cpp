// LightSources end up in world space (position as a homogeneous point, spot direction by the
// upper 3x3, not the normal matrix); ABSOLUTE_RF ones stay eye-relative; osgviewer's headlight
// is light 0 unless a scene light takes that number.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/LightSource>
#include <osg/MatrixTransform>

namespace
{

const osgrt::CollectedLight* lightNumber(const osgrt::CollectedScene& scene, unsigned int num)
{
    for (const osgrt::CollectedLight& light : scene.lights)
        if (light.lightNum == num) return &light;
    return nullptr;
}

osg::ref_ptr<osg::LightSource> lightSource(unsigned int num, const osg::Vec4& position,
                                           const std::string& name)
{
    osg::ref_ptr<osg::Light> light = new osg::Light(num);
    light->setPosition(position);
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->setName(name);
    source->setLight(light.get());
    return source;
}

const double tol = 1e-6;

} // namespace

int main()
{
    // Row vectors: world = v * scale(2,1,1) * rotate(90 deg about z) * translate(1,2,3).
    osg::ref_ptr<osg::MatrixTransform> transform =
        new osg::MatrixTransform(osg::Matrixd::scale(2.0, 1.0, 1.0) *
                                 osg::Matrixd::rotate(osg::PI_2, osg::Vec3d(0.0, 0.0, 1.0)) *
                                 osg::Matrixd::translate(1.0, 2.0, 3.0));

    // Spot light 1 at local (1,0,0), given with w = 2 as (2,0,0,2) to exercise the divide.
    osg::ref_ptr<osg::LightSource> spot = lightSource(1, osg::Vec4(2, 0, 0, 2), "spot");
    osg::Light* spotLight = spot->getLight();
    spotLight->setDirection(osg::Vec3(1, 1, 0));
    spotLight->setSpotExponent(8.0f);
    spotLight->setSpotCutoff(30.0f);
    spotLight->setConstantAttenuation(1.0f);
    spotLight->setLinearAttenuation(0.5f);
    spotLight->setQuadraticAttenuation(0.25f);
    spotLight->setAmbient(osg::Vec4(0.1f, 0.2f, 0.3f, 1.0f));
    spotLight->setDiffuse(osg::Vec4(0.4f, 0.5f, 0.6f, 1.0f));
    spotLight->setSpecular(osg::Vec4(0.7f, 0.8f, 0.9f, 1.0f));
    transform->addChild(spot.get());

    // Directional light 2 along local +x.
    transform->addChild(lightSource(2, osg::Vec4(3, 0, 0, 0), "sun").get());

    // ABSOLUTE_RF light 3: CullVisitor applies it with an identity modelview: eye space.
    osg::ref_ptr<osg::LightSource> eyeLight = lightSource(3, osg::Vec4(0, 1, 0, 1), "eye");
    eyeLight->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
    transform->addChild(eyeLight.get());

    {
        const osgrt::CollectedScene scene = osgrt::collectScene(*transform);
        CHECK_EQ(scene.lights.size(), 4u);

        if (const osgrt::CollectedLight* l = lightNumber(scene, 1))
        {
            // (1,0,0) -> scale (2,0,0) -> rotate (0,2,0) -> translate (1,4,3).
            CHECK_NEAR(l->position, osg::Vec4d(1, 4, 3, 1), tol);
            // (1,1,0) -> scale (2,1,0) -> rotate (-1,2,0) -> /sqrt5. The normal matrix would
            // give (0.5,1,0) -> (-1,0.5,0) instead.
            CHECK_NEAR(l->spotDirection,
                       osg::Vec3d(-1.0 / std::sqrt(5.0), 2.0 / std::sqrt(5.0), 0.0), tol);
            CHECK_EQ(l->spotExponent, 8.0f);
            CHECK_EQ(l->spotCutoff, 30.0f);
            CHECK_EQ(l->constantAttenuation, 1.0f);
            CHECK_EQ(l->linearAttenuation, 0.5f);
            CHECK_EQ(l->quadraticAttenuation, 0.25f);
            CHECK_NEAR(l->ambient, osg::Vec4(0.1f, 0.2f, 0.3f, 1.0f), 0.0);
            CHECK_NEAR(l->diffuse, osg::Vec4(0.4f, 0.5f, 0.6f, 1.0f), 0.0);
            CHECK_NEAR(l->specular, osg::Vec4(0.7f, 0.8f, 0.9f, 1.0f), 0.0);
            CHECK(!l->eyeRelative);
            CHECK(l->source == osgrt::CollectedLight::Source::Scene);
            CHECK_EQ(l->name, std::string("spot"));
            CHECK(!l->isDirectional());
        }
        else
            FAIL("light 1 not collected");

        if (const osgrt::CollectedLight* l = lightNumber(scene, 2))
        {
            // (3,0,0,0) -> scale (6,0,0,0) -> rotate (0,6,0,0); no translation for w = 0;
            // normalised to (0,1,0).
            CHECK_NEAR(l->position, osg::Vec4d(0, 1, 0, 0), tol);
            CHECK(l->isDirectional());
        }
        else
            FAIL("light 2 not collected");

        if (const osgrt::CollectedLight* l = lightNumber(scene, 3))
        {
            CHECK(l->eyeRelative);
            CHECK_NEAR(l->position, osg::Vec4d(0, 1, 0, 1), tol);
        }
        else
            FAIL("light 3 not collected");

        // No scene light took number 0: the headlight is there, with osgviewer's values.
        if (const osgrt::CollectedLight* l = lightNumber(scene, 0))
        {
            CHECK(l->source == osgrt::CollectedLight::Source::Headlight);
            CHECK(l->eyeRelative);
            CHECK_NEAR(l->position, osg::Vec4d(0, 0, 1, 0), 0.0);
            CHECK_NEAR(l->spotDirection, osg::Vec3d(0, 0, -1), 0.0);
            CHECK_NEAR(l->ambient, osg::Vec4(0, 0, 0, 1), 0.0);
            CHECK_NEAR(l->diffuse, osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f), 0.0);
            CHECK_NEAR(l->specular, osg::Vec4(1, 1, 1, 1), 0.0);
            CHECK_EQ(l->constantAttenuation, 1.0f);
            CHECK_EQ(l->linearAttenuation, 0.0f);
            CHECK_EQ(l->quadraticAttenuation, 0.0f);
            CHECK_EQ(l->spotCutoff, 180.0f);
        }
        else
            FAIL("headlight not added");
    }

    // A scene light 0 overwrites GL_LIGHT0, so there is no headlight.
    {
        osg::ref_ptr<osg::Group> root = new osg::Group;
        root->addChild(lightSource(0, osg::Vec4(0, 0, 10, 1), "lamp").get());
        const osgrt::CollectedScene scene = osgrt::collectScene(*root);
        CHECK_EQ(scene.lights.size(), 1u);
        if (scene.lights.size() == 1)
        {
            CHECK(scene.lights[0].source == osgrt::CollectedLight::Source::Scene);
            CHECK_NEAR(scene.lights[0].position, osg::Vec4d(0, 0, 10, 1), 0.0);
        }
    }

    // No light at all: only the headlight; and none when the option turns it off.
    {
        osg::ref_ptr<osg::Group> empty = new osg::Group;
        const osgrt::CollectedScene scene = osgrt::collectScene(*empty);
        CHECK_EQ(scene.lights.size(), 1u);
        if (!scene.lights.empty())
            CHECK(scene.lights[0].source == osgrt::CollectedLight::Source::Headlight);

        osgrt::CollectOptions noHeadlight;
        noHeadlight.viewerHeadlight = false;
        CHECK(osgrt::collectScene(*empty, noHeadlight).lights.empty());
    }

    // Two LightSources with the same number: the later one wins.
    {
        osg::ref_ptr<osg::Group> root = new osg::Group;
        root->addChild(lightSource(4, osg::Vec4(1, 0, 0, 1), "first").get());
        root->addChild(lightSource(4, osg::Vec4(2, 0, 0, 1), "second").get());
        const osgrt::CollectedScene scene = osgrt::collectScene(*root);
        CHECK_EQ(scene.stats.lightsReplaced, 1u);
        if (const osgrt::CollectedLight* l = lightNumber(scene, 4))
            CHECK_EQ(l->name, std::string("second"));
        else
            FAIL("light 4 not collected");
    }

    return osgrt_test::finishChecks("lights_in_world_and_viewer_headlight");
}
