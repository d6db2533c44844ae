#include "floor/GroundPlane.h"

#include "collect/ReflectionMarking.h"
#include "floor/CheckerImage.h"
#include "floor/ModelBox.h"

#include <osg/Texture2D>
#include <osg/ValueObject>

namespace osgrt
{

const char* const groundPlaneName = "raytrace floor";
const char* const groundGroupName = "raytrace floor: the model and its ground plane";

namespace
{

/// The group's sphere is the model's (addGroundPlane says why).
class ModelSphereCallback : public osg::Node::ComputeBoundingSphereCallback
{
public:
    explicit ModelSphereCallback(osg::Node* model) : _model(model) {}

    osg::BoundingSphere computeBound(const osg::Node&) const override
    {
        osg::ref_ptr<osg::Node> model;
        return _model.lock(model) ? model->getBound() : osg::BoundingSphere();
    }

private:
    osg::observer_ptr<osg::Node> _model;
};

} // namespace

bool placeGroundPlane(const osg::BoundingBoxd& modelBox, const osg::BoundingSphere& modelSphere,
                      GroundPlacement& placement)
{
    if (!modelBox.valid() || !modelSphere.valid() || !(modelSphere.radius() > 0.0f)) return false;
    const double radius = modelSphere.radius();
    const osg::Vec3d boxCentre = modelBox.center();
    placement.centre =
        osg::Vec3d(boxCentre.x(), boxCentre.y(), modelBox.zMin() - groundGapInRadii * radius);
    placement.halfExtent = groundHalfExtentInRadii * radius;
    return true;
}

osg::ref_ptr<osg::Geometry> createGroundPlane(const GroundPlacement& placement,
                                              const FloorOption& floor)
{
    const osg::Vec3d& c = placement.centre;
    const double h = placement.halfExtent;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    vertices->push_back(osg::Vec3(c.x() - h, c.y() - h, c.z()));
    vertices->push_back(osg::Vec3(c.x() + h, c.y() - h, c.z()));
    vertices->push_back(osg::Vec3(c.x() + h, c.y() + h, c.z()));
    vertices->push_back(osg::Vec3(c.x() - h, c.y() + h, c.z()));
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array(osg::Array::BIND_OVERALL);
    normals->push_back(osg::Vec3(0.0f, 0.0f, 1.0f));
    const bool checker = floor.pattern == FloorPattern::Checker;
    const float grey = checker ? 1.0f : groundPlainGrey;
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array(osg::Array::BIND_OVERALL);
    colours->push_back(osg::Vec4(grey, grey, grey, 1.0f));

    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setName(groundPlaneName);
    geometry->setVertexArray(vertices.get());
    geometry->setNormalArray(normals.get());
    geometry->setColorArray(colours.get());
    osg::ref_ptr<osg::DrawElementsUShort> triangles =
        new osg::DrawElementsUShort(osg::PrimitiveSet::TRIANGLES);
    for (unsigned short index : {0, 1, 2, 0, 2, 3})
        triangles->push_back(index);
    geometry->addPrimitiveSet(triangles.get());
    geometry->setUserValue(reflectionCoefficientName, floor.coefficient);

    osg::StateSet* state = geometry->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    if (checker)
    {
        const float r = float(groundTextureRepeats);
        osg::ref_ptr<osg::Vec2Array> texcoords = new osg::Vec2Array(osg::Array::BIND_PER_VERTEX);
        texcoords->push_back(osg::Vec2(0.0f, 0.0f));
        texcoords->push_back(osg::Vec2(r, 0.0f));
        texcoords->push_back(osg::Vec2(r, r));
        texcoords->push_back(osg::Vec2(0.0f, r));
        geometry->setTexCoordArray(0, texcoords.get());

        osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(createCheckerImage().get());
        texture->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
        texture->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
        texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
        texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
        state->setTextureAttributeAndModes(0, texture.get(), osg::StateAttribute::ON);
    }
    return geometry;
}

osg::ref_ptr<osg::Group> addGroundPlane(osg::Node& model, const FloorOption& floor,
                                        std::string& problem)
{
    GroundPlacement placement;
    if (!placeGroundPlane(worldVertexBox(model), model.getBound(), placement))
    {
        problem = "no floor: the model has no bounding box to stand on";
        return nullptr;
    }
    osg::ref_ptr<osg::Group> group = new osg::Group;
    group->setName(groundGroupName);
    group->addChild(&model);
    group->addChild(createGroundPlane(placement, floor).get());
    group->setComputeBoundingSphereCallback(new ModelSphereCallback(&model));
    group->setCullingActive(false);
    return group;
}

} // namespace osgrt
