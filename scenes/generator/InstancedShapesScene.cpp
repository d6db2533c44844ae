#include "Scenes.h"

#include "SceneBuilding.h"

#include <osg/MatrixTransform>

namespace osgrt::scenes
{

// One shape (a Geode with a sphere and a box) shared by four MatrixTransforms in front of a
// mirror: moved, rotated, scaled unevenly and mirrored. The raytracer stores the shared
// geometry once and instances it under each transform (the mirrored copy apart, since a
// mirroring matrix reverses its winding), so the reflections check the instance matrices.
osg::ref_ptr<osg::Node> makeInstancedShapesScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("instanced-shapes");
    root->addDescription(
        "osgRaytrace instanced-shapes scene: one Geode (a sphere on a box) shared by four "
        "MatrixTransforms - translated, rotated, scaled unevenly, mirrored (scale -1 in x) - "
        "on a grey floor in front of a mirror on the back wall (ReflectionCoefficient 0.85), "
        "lit by one point light.");

    root->addChild(makePointLight(0, osg::Vec3(0.0f, -0.6f, 1.8f), osg::Vec4(1, 1, 1, 1), 1.0f,
                                  0.1f, 0.02f, *root->getOrCreateStateSet()));

    const osg::Vec4 noSpecular(0, 0, 0, 1);
    root->addChild(makeObject(
        "floor",
        makeQuad(osg::Vec3(-1.5f, -1.5f, 0), osg::Vec3(3, 0, 0), osg::Vec3(0, 3, 0), false, 12),
        makeMaterial(osg::Vec4(0.55f, 0.55f, 0.6f, 1), noSpecular, 0)));
    // makeQuad faces along u x v: (x, z) faces -y, towards the shapes and the camera.
    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-1.4f, 0.9f, 0.05f), osg::Vec3(2.8f, 0, 0), osg::Vec3(0, 0, 1.5f)),
        makeMaterial(osg::Vec4(0.08f, 0.08f, 0.1f, 1), osg::Vec4(0.6f, 0.6f, 0.6f, 1), 96));
    setReflectionCoefficient(*mirror, 0.85f);
    root->addChild(mirror);

    // The shape about its own origin: a box 0.3 wide with an off-centre sphere on top, so that
    // rotation and mirroring change how it looks.
    osg::ref_ptr<osg::Geode> shape = makeObject(
        "shape", makeBox(osg::Vec3(-0.15f, -0.15f, 0.0f), osg::Vec3(0.3f, 0.3f, 0.3f)),
        makeMaterial(osg::Vec4(0.9f, 0.5f, 0.15f, 1), osg::Vec4(0.3f, 0.3f, 0.3f, 1), 24));
    shape->addDrawable(makeSphere(osg::Vec3(0.06f, 0.0f, 0.42f), 0.12f, 24, 12));

    const osg::Matrixd placements[] = {
        osg::Matrixd::translate(-0.9, 0.1, 0.0),
        osg::Matrixd::rotate(osg::DegreesToRadians(35.0), osg::Vec3d(0, 0, 1)) *
            osg::Matrixd::translate(-0.3, 0.3, 0.0),
        osg::Matrixd::scale(1.6, 0.8, 1.3) * osg::Matrixd::translate(0.3, 0.2, 0.0),
        osg::Matrixd::scale(-1.0, 1.0, 1.0) *
            osg::Matrixd::rotate(osg::DegreesToRadians(-20.0), osg::Vec3d(0, 0, 1)) *
            osg::Matrixd::translate(0.9, 0.0, 0.0),
    };
    const char* names[] = {"moved", "rotated", "scaled", "mirrored"};
    for (int i = 0; i < 4; ++i)
    {
        osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(placements[i]);
        transform->setName(names[i]);
        transform->addChild(shape.get());
        root->addChild(transform.get());
    }
    return root;
}

} // namespace osgrt::scenes
