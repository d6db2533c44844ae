// make_flat_lit_scene OUT.osgt: writes the scene of the flat-lighting rasterizer test: lit,
// but only with flat faces, directional lights and osgviewer's non-local viewer, where every
// term of the GL lighting equation is constant over a face, so fixed-function (per-vertex,
// Gouraud) lighting and the per-fragment model must give the same colours. It exercises what
// the unlit visibility scene cannot: light placement (the headlight, a scene light in world
// space, an ABSOLUTE_RF light in eye space), ColorMaterial with vertex colours under
// osgviewer's global Material, specular highlights, emission and two-sided lighting.
// - light 0: osgviewer's headlight; light 1: directional, world space; light 2: directional,
//   ABSOLUTE_RF (eye space); GL_LIGHT1 and GL_LIGHT2 enabled at the root, as GL requires;
// - a box with per-face normals and a specular Material;
// - a quad with an overall vertex colour and no Material of its own (AMBIENT_AND_DIFFUSE);
// - a quad with an emissive Material;
// - a quad whose back faces the camera, under a two-sided LightModel.

#include "SceneBuilding.h"
#include "TestScenes.h"

#include <osg/LightModel>
#include <osgDB/WriteFile>

#include <iostream>

namespace
{

osg::ref_ptr<osg::LightSource> makeDirectional(int number, const osg::Vec4& position,
                                               const osg::Vec4& diffuse, osg::StateSet& root)
{
    osg::ref_ptr<osg::Light> light = new osg::Light(number);
    light->setPosition(position);
    light->setAmbient(osg::Vec4(0.05f, 0.05f, 0.05f, 1.0f));
    light->setDiffuse(diffuse);
    light->setSpecular(osg::Vec4(0.6f, 0.6f, 0.6f, 1.0f));
    osg::ref_ptr<osg::LightSource> source = osgrt_test::makeLightSource(light.get());
    source->setStateSetModes(root, osg::StateAttribute::ON);
    return source;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: " << argv[0] << " OUT.osgt" << std::endl;
        return 2;
    }
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::StateSet& rootState = *root->getOrCreateStateSet();
    root->addChild(makeDirectional(1, osg::Vec4(-1.0f, 0.5f, 1.0f, 0.0f),
                                   osg::Vec4(0.5f, 0.4f, 0.3f, 1.0f), rootState));
    osg::ref_ptr<osg::LightSource> eyeLight = makeDirectional(
        2, osg::Vec4(0.3f, 0.8f, 0.5f, 0.0f), osg::Vec4(0.2f, 0.3f, 0.4f, 1.0f), rootState);
    eyeLight->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
    root->addChild(eyeLight);

    root->addChild(osgrt::scenes::makeObject(
        "box", osgrt::scenes::makeBox(osg::Vec3(-2, -1, 0), osg::Vec3(2, 2, 1.5f)).get(),
        osgrt::scenes::makeMaterial(osg::Vec4(0.7f, 0.3f, 0.2f, 1), osg::Vec4(0.5f, 0.5f, 0.5f, 1),
                                    30.0f)
            .get()));

    osg::ref_ptr<osg::Geometry> coloured =
        osgrt::scenes::makeQuad(osg::Vec3(0.5f, -1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 1, 1.5f));
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array(osg::Array::BIND_OVERALL);
    colours->push_back(osg::Vec4(0.2f, 0.6f, 0.9f, 1.0f));
    coloured->setColorArray(colours.get());
    root->addChild(osgrt::scenes::makeObject("vertex-coloured quad", coloured.get(), nullptr));

    osg::ref_ptr<osg::Material> glowing =
        osgrt::scenes::makeMaterial(osg::Vec4(0.3f, 0.3f, 0.3f, 1), osg::Vec4(0, 0, 0, 1), 0.0f);
    glowing->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(0.3f, 0.1f, 0.0f, 1));
    root->addChild(osgrt::scenes::makeObject(
        "emissive quad",
        osgrt::scenes::makeQuad(osg::Vec3(-3, 1.5f, 0), osg::Vec3(2.5f, 0, 0), osg::Vec3(0, 0, 2))
            .get(),
        glowing.get()));

    // (0, 0, 2) x (2, 0, 0) points along +y, away from cameras on the -y side.
    osg::ref_ptr<osg::Geode> backFacing = osgrt::scenes::makeObject(
        "two-sided quad",
        osgrt::scenes::makeQuad(osg::Vec3(0.5f, 1.5f, 0), osg::Vec3(0, 0, 2), osg::Vec3(2, 0, 0))
            .get(),
        osgrt::scenes::makeMaterial(osg::Vec4(0.4f, 0.8f, 0.3f, 1), osg::Vec4(0.3f, 0.3f, 0.3f, 1),
                                    10.0f)
            .get());
    osg::ref_ptr<osg::LightModel> twoSided = new osg::LightModel;
    twoSided->setAmbientIntensity(osg::Vec4(0.1f, 0.1f, 0.1f, 1.0f));
    twoSided->setTwoSided(true);
    backFacing->getOrCreateStateSet()->setAttributeAndModes(twoSided.get());
    root->addChild(backFacing);

    if (!osgDB::writeNodeFile(*root, argv[1]))
    {
        std::cerr << "cannot write " << argv[1] << std::endl;
        return 1;
    }
    return 0;
}
