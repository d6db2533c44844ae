#include "Scenes.h"

#include "SceneBuilding.h"

namespace osgrt::scenes
{

namespace
{

// A lit, textured 16x16-subdivided quad: white material so MODULATE shows the texture under the
// lighting.
osg::ref_ptr<osg::Geode> makeTexturedPanel(const std::string& name, const osg::Vec3& corner,
                                           const osg::Vec3& u, const osg::Vec3& v,
                                           osg::Texture2D* texture)
{
    osg::ref_ptr<osg::Geode> panel =
        makeObject(name, makeQuad(corner, u, v, true, 16),
                   makeMaterial(osg::Vec4(1, 1, 1, 1), osg::Vec4(0, 0, 0, 1), 0));
    panel->getOrCreateStateSet()->setTextureAttributeAndModes(0, texture);
    return panel;
}

} // namespace

// A chrome sphere in a room of checkered and striped surfaces: the curved mirror bends and
// minifies the textures, so reflection rays sample them at steep angles and at many texels
// per pixel, where a texturing error in the reflection shader shows at once.
osg::ref_ptr<osg::Node> makeCurvedMirrorTexturesScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("curved-mirror-textures");
    root->addDescription(
        "osgRaytrace curved-mirror-textures scene: a chrome sphere (ReflectionCoefficient 0.9) "
        "on a checkered floor, surrounded by a striped back wall, a checkered left wall, a "
        "striped right wall and a checkered panel behind the open side (seen only in the "
        "mirror from a camera looking in), lit by one point light. "
        "All textures are generated and filtered LINEAR (docs/shading-model.md 4.4).");

    root->addChild(makePointLight(0, osg::Vec3(0.0f, -0.6f, 1.8f), osg::Vec4(1, 1, 1, 1), 1.0f,
                                  0.05f, 0.02f, *root->getOrCreateStateSet()));

    // The checker helper magnifies NEAREST (the default scene's look); LINEAR here so pass 1
    // samples what the model samples.
    auto checker = [](const std::string& name, int cells, const osg::Vec3& a, const osg::Vec3& b)
    {
        osg::ref_ptr<osg::Texture2D> texture = makeCheckerTexture(name, 64, cells, a, b);
        texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
        return texture;
    };

    root->addChild(makeTexturedPanel(
        "floor", osg::Vec3(-1, -1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 2, 0),
        checker("floor-checker", 8, osg::Vec3(0.9f, 0.9f, 0.85f), osg::Vec3(0.2f, 0.2f, 0.25f))));
    root->addChild(
        makeTexturedPanel("back-wall", osg::Vec3(-1, 1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 0, 2),
                          makeStripeTexture("back-stripes", 64, 8, osg::Vec3(0.9f, 0.8f, 0.2f),
                                            osg::Vec3(0.2f, 0.3f, 0.8f))));
    root->addChild(makeTexturedPanel(
        "left-wall", osg::Vec3(-1, -1, 0), osg::Vec3(0, 2, 0), osg::Vec3(0, 0, 2),
        checker("left-checker", 4, osg::Vec3(0.85f, 0.2f, 0.2f), osg::Vec3(0.95f, 0.95f, 0.95f))));
    root->addChild(
        makeTexturedPanel("right-wall", osg::Vec3(1, -1, 0), osg::Vec3(0, 0, 2), osg::Vec3(0, 2, 0),
                          makeStripeTexture("right-stripes", 64, 6, osg::Vec3(0.2f, 0.75f, 0.3f),
                                            osg::Vec3(0.95f, 0.95f, 0.95f))));
    // Behind a camera looking in from the open side: seen only in the mirror. (z, x) faces +y.
    root->addChild(makeTexturedPanel(
        "front-panel", osg::Vec3(-1.0f, -1.9f, 0.0f), osg::Vec3(0.0f, 0.0f, 1.6f),
        osg::Vec3(2.0f, 0.0f, 0.0f),
        checker("front-checker", 4, osg::Vec3(0.6f, 0.2f, 0.8f), osg::Vec3(0.95f, 0.9f, 0.3f))));

    osg::ref_ptr<osg::Geode> sphere =
        makeObject("chrome-sphere", makeSphere(osg::Vec3(0.0f, 0.1f, 0.35f), 0.35f, 48, 24),
                   makeMaterial(osg::Vec4(0.15f, 0.15f, 0.17f, 1), osg::Vec4(1, 1, 1, 1), 128));
    setReflectionCoefficient(*sphere, 0.9f);
    root->addChild(sphere);
    return root;
}

} // namespace osgrt::scenes
