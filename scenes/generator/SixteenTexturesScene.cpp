#include "Scenes.h"

#include "SceneBuilding.h"
#include "SixteenTexturesScene.h"

#include <osg/StateSet>

namespace osgrt::scenes
{

// Sixteen panels, each with its own texture, all behind the camera and all reflected at once
// by one full mirror in front of it: pass 2 has to sample sixteen textures in one draw. With
// the six scene buffers bound that is more than the 16 fragment texture units GL 3.3
// guarantees, so it works only because the textures are packed into one texel buffer.
osg::ref_ptr<osg::Node> makeSixteenTexturesScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("sixteen-textures");
    root->addDescription(
        "osgRaytrace sixteen-textures scene: a 4x4 grid of unlit panels (y = -1.6, facing +y), "
        "each with its own 16x16 checker texture of a distinctive colour and near-black, all "
        "reflected at once by a full mirror (ReflectionCoefficient 1) at y = 1 facing -y. "
        "Seen from (0,-1,1) towards +y only the mirror is in view.");

    // Unlit and white, so each textured panel shows its texels unchanged (MODULATE by 1) and a
    // test can look for the exact colours.
    osg::ref_ptr<osg::Group> panels = new osg::Group;
    panels->setName("panels");
    panels->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    root->addChild(panels);
    const float size = 0.44f, gap = 0.08f;
    for (int i = 0; i < 16; ++i)
    {
        const int column = i % 4, row = i / 4;
        const auto& c = sixteenTextureColours[i];
        const std::string name = "panel-" + std::to_string(i);
        // (z, x) faces +y, towards the mirror.
        const osg::Vec3 corner(-1.0f + column * (size + gap), -1.6f, row * (size + gap));
        osg::ref_ptr<osg::Geode> panel =
            makeObject(name, makeQuad(corner, osg::Vec3(0, 0, size), osg::Vec3(size, 0, 0), true),
                       makeMaterial(osg::Vec4(1, 1, 1, 1), osg::Vec4(0, 0, 0, 1), 0));
        // 2x2 cells of 8 texels: large flat areas of the exact colour, magnified on screen.
        osg::ref_ptr<osg::Texture2D> texture = makeCheckerTexture(
            name + "-checker", 16, 2, osg::Vec3(c[0], c[1], c[2]), osg::Vec3(0.05f, 0.05f, 0.05f));
        texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
        panel->getOrCreateStateSet()->setTextureAttributeAndModes(0, texture);
        panels->addChild(panel);
    }

    // Coefficient 1: mirror pixels are the reflection alone, so the colours arrive unmixed.
    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-1.2f, 1.0f, -0.2f), osg::Vec3(2.4f, 0, 0), osg::Vec3(0, 0, 2.4f)),
        makeMaterial(osg::Vec4(0.1f, 0.1f, 0.1f, 1), osg::Vec4(0, 0, 0, 1), 0));
    setReflectionCoefficient(*mirror, 1.0f);
    root->addChild(mirror);
    return root;
}

} // namespace osgrt::scenes
