// The effective state down a path follows osg::State: a plain child beats a plain parent, a
// parent's OVERRIDE beats a plain child, a child's PROTECTED beats the parent's OVERRIDE; the
// same for unit-0 textures and GL_LIGHTING; with nothing set, osgviewer's global defaults.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightModel>
#include <osg/Material>
#include <osg/Texture2D>

namespace
{

const osg::StateAttribute::OverrideValue ON = osg::StateAttribute::ON;
const osg::StateAttribute::OverrideValue OFF = osg::StateAttribute::OFF;
const osg::StateAttribute::OverrideValue OVERRIDE = osg::StateAttribute::OVERRIDE;
const osg::StateAttribute::OverrideValue PROTECTED = osg::StateAttribute::PROTECTED;

osg::ref_ptr<osg::Material> material(const osg::Vec4& diffuse)
{
    osg::ref_ptr<osg::Material> m = new osg::Material;
    m->setDiffuse(osg::Material::FRONT_AND_BACK, diffuse);
    return m;
}

osg::ref_ptr<osg::Geometry> triangle()
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(
        osgrt_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).get());
    geometry->setTexCoordArray(
        0, osgrt_test::makeArray<osg::Vec2Array>({{0, 0}, {1, 0}, {0, 1}}).get());
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    return geometry;
}

// parent Group (parentState) -> Geode (childState) -> triangle; returns the one drawable.
osgrt::CollectedDrawable collectUnder(osg::StateSet* parentState, osg::StateSet* childState,
                                      const osgrt::CollectOptions& options = {})
{
    osg::ref_ptr<osg::Group> parent = new osg::Group;
    parent->setStateSet(parentState);
    osg::ref_ptr<osg::Geode> child = new osg::Geode;
    child->setStateSet(childState);
    child->addDrawable(triangle().get());
    parent->addChild(child.get());
    const osgrt::CollectedScene scene = osgrt::collectScene(*parent, options);
    if (scene.drawables.size() == 1) return scene.drawables[0];
    FAIL("the test triangle was not collected");
    return osgrt::CollectedDrawable();
}

const osg::Vec4 red(1, 0, 0, 1), green(0, 1, 0, 1), blue(0, 0, 1, 1);

osg::ref_ptr<osg::StateSet> withMaterial(const osg::Vec4& diffuse, unsigned int flags)
{
    osg::ref_ptr<osg::StateSet> stateSet = new osg::StateSet;
    stateSet->setAttributeAndModes(material(diffuse).get(), ON | flags);
    return stateSet;
}

osg::ref_ptr<osg::StateSet> withTexture(osg::Texture2D* texture, unsigned int flags)
{
    osg::ref_ptr<osg::StateSet> stateSet = new osg::StateSet;
    stateSet->setTextureAttributeAndModes(0, texture, ON | flags);
    return stateSet;
}

} // namespace

int main()
{
    const double tol = 0.0;

    // Materials.
    CHECK_NEAR(
        collectUnder(withMaterial(red, 0).get(), withMaterial(green, 0).get()).material.diffuse,
        green, tol);
    CHECK_NEAR(collectUnder(withMaterial(red, OVERRIDE).get(), withMaterial(green, 0).get())
                   .material.diffuse,
               red, tol);
    CHECK_NEAR(collectUnder(withMaterial(red, OVERRIDE).get(), withMaterial(green, PROTECTED).get())
                   .material.diffuse,
               green, tol);
    // A child's own OVERRIDE does not beat the parent's OVERRIDE: only PROTECTED does.
    CHECK_NEAR(collectUnder(withMaterial(red, OVERRIDE).get(), withMaterial(green, OVERRIDE).get())
                   .material.diffuse,
               red, tol);

    // Three levels: grandparent OVERRIDE red keeps winning over a plain green parent, and a
    // PROTECTED blue on the drawable itself still wins over it.
    {
        osg::ref_ptr<osg::Group> grandparent = new osg::Group;
        grandparent->setStateSet(withMaterial(red, OVERRIDE).get());
        osg::ref_ptr<osg::Geode> parent = new osg::Geode;
        parent->setStateSet(withMaterial(green, 0).get());
        osg::ref_ptr<osg::Geometry> plain = triangle();
        plain->setName("plain");
        osg::ref_ptr<osg::Geometry> protectedBlue = triangle();
        protectedBlue->setName("protected");
        protectedBlue->setStateSet(withMaterial(blue, PROTECTED).get());
        parent->addDrawable(plain.get());
        parent->addDrawable(protectedBlue.get());
        grandparent->addChild(parent.get());
        const osgrt::CollectedScene scene = osgrt::collectScene(*grandparent);
        CHECK_EQ(scene.drawables.size(), 2u);
        for (const osgrt::CollectedDrawable& d : scene.drawables)
            CHECK_NEAR(d.material.diffuse, d.name == "plain" ? red : blue, tol);
    }

    // Textures on unit 0.
    osg::ref_ptr<osg::Texture2D> parentTexture = new osg::Texture2D;
    osg::ref_ptr<osg::Texture2D> childTexture = new osg::Texture2D;
    CHECK(collectUnder(withTexture(parentTexture.get(), 0).get(),
                       withTexture(childTexture.get(), 0).get())
              .texture.get() == childTexture.get());
    CHECK(collectUnder(withTexture(parentTexture.get(), OVERRIDE).get(),
                       withTexture(childTexture.get(), 0).get())
              .texture.get() == parentTexture.get());
    CHECK(collectUnder(withTexture(parentTexture.get(), OVERRIDE).get(),
                       withTexture(childTexture.get(), PROTECTED).get())
              .texture.get() == childTexture.get());
    // The texture mode is inherited separately: a child switching GL_TEXTURE_2D off untextures.
    {
        osg::ref_ptr<osg::StateSet> off = new osg::StateSet;
        off->setTextureMode(0, GL_TEXTURE_2D, OFF);
        const osgrt::CollectedDrawable d =
            collectUnder(withTexture(parentTexture.get(), 0).get(), off.get());
        CHECK(!d.texture.valid());
        CHECK(d.texCoords.empty());
    }
    // Textured drawables get texcoords, the untextured ones above got none.
    CHECK_EQ(collectUnder(withTexture(parentTexture.get(), 0).get(), nullptr).texCoords.size(), 3u);

    // GL_LIGHTING.
    {
        osg::ref_ptr<osg::StateSet> offOverride = new osg::StateSet;
        offOverride->setMode(GL_LIGHTING, OFF | OVERRIDE);
        osg::ref_ptr<osg::StateSet> on = new osg::StateSet;
        on->setMode(GL_LIGHTING, ON);
        osg::ref_ptr<osg::StateSet> onProtected = new osg::StateSet;
        onProtected->setMode(GL_LIGHTING, ON | PROTECTED);
        osg::ref_ptr<osg::StateSet> off = new osg::StateSet;
        off->setMode(GL_LIGHTING, OFF);
        CHECK(!collectUnder(offOverride.get(), on.get()).lightingEnabled);
        CHECK(collectUnder(offOverride.get(), onProtected.get()).lightingEnabled);
        CHECK(!collectUnder(nullptr, off.get()).lightingEnabled);
    }

    // Nothing set: osgviewer's camera state (StateSet::setGlobalDefaults + SceneView HEADLIGHT).
    {
        const osgrt::CollectedDrawable d = collectUnder(nullptr, nullptr);
        CHECK(d.lightingEnabled);
        CHECK_EQ(int(d.material.colorMode), int(osg::Material::AMBIENT_AND_DIFFUSE));
        CHECK_NEAR(d.material.ambient, osg::Vec4(0.2f, 0.2f, 0.2f, 1.0f), tol);
        CHECK_NEAR(d.material.diffuse, osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f), tol);
        CHECK_NEAR(d.material.specular, osg::Vec4(0, 0, 0, 1), tol);
        CHECK_NEAR(d.material.emission, osg::Vec4(0, 0, 0, 1), tol);
        CHECK_EQ(d.material.shininess, 0.0f);
        CHECK_NEAR(d.lightModelAmbient, osg::Vec4(0.1f, 0.1f, 0.1f, 1.0f), tol);
        CHECK(!d.texture.valid());
    }

    // The viewer's global Material is a plain ON attribute, so a scene Material replaces it.
    {
        const osgrt::CollectedDrawable d = collectUnder(withMaterial(blue, 0).get(), nullptr);
        CHECK_EQ(int(d.material.colorMode), int(osg::Material::OFF));
        CHECK_NEAR(d.material.diffuse, blue, tol);
    }

    // Without a base state: GL's defaults (lighting off, osg::Material(), LightModel 0.2).
    {
        osgrt::CollectOptions bare;
        bare.baseStateSet = nullptr;
        const osgrt::CollectedDrawable d = collectUnder(nullptr, nullptr, bare);
        CHECK(!d.lightingEnabled);
        CHECK_EQ(int(d.material.colorMode), int(osg::Material::OFF));
        CHECK_NEAR(d.lightModelAmbient, osg::Vec4(0.2f, 0.2f, 0.2f, 1.0f), tol);
    }

    // Collecting does not touch the user's attributes (StateSet::merge would add parents).
    {
        osg::ref_ptr<osg::Material> shared = material(red);
        osg::ref_ptr<osg::StateSet> stateSet = new osg::StateSet;
        stateSet->setAttributeAndModes(shared.get(), ON | OVERRIDE);
        const unsigned int parentsBefore = shared->getNumParents();
        collectUnder(stateSet.get(), withMaterial(green, 0).get());
        CHECK_EQ(shared->getNumParents(), parentsBefore);
    }

    return osgrt_test::finishChecks("stateset_override_and_protected_rules");
}
