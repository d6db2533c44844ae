#ifndef OSGRT_FLOOR_GROUNDPLANE_H
#define OSGRT_FLOOR_GROUNDPLANE_H

#include "options/RaytraceOptions.h"

#include <osg/BoundingBox>
#include <osg/BoundingSphere>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/ref_ptr>

#include <string>

namespace osgrt
{

/// The floor's square is this many bounding-sphere radii from its centre to each edge: wide
/// enough that the home view's lower half and the reflections of a model seen from around it lie
/// on the floor, not so wide that its far part shrinks to a few pixels per row.
constexpr double groundHalfExtentInRadii = 3.0;
/// The floor lies this many radii below the model's lowest point: a model standing on z = zmin
/// (a cow's hooves, a truck's tyres) would otherwise share the floor's depth there (z-fighting in
/// pass 1, and a reflection ray starting on the floor would hit the touching faces at t = 0).
constexpr double groundGapInRadii = 1.0e-3;
/// The checker image repeats this many times along each side (GL_REPEAT): with
/// checkerCellsPerImage that is 32 x 32 cells over the square, 0.19 radii each.
constexpr int groundTextureRepeats = 4;
/// The plain floor's grey: the checker's mean.
constexpr float groundPlainGrey = 0.55f;
/// The names the floor's nodes carry (a reflect= rule matching "raytrace floor" overrides COEF,
/// as rules override any user data).
extern const char* const groundPlaneName;
extern const char* const groundGroupName;

/// Where the floor goes: OSG's convention is Z up, so the square is horizontal (normal +z), centred
/// below the bounding box's centre at z = box zmin - groundGapInRadii r, with half-extent
/// groundHalfExtentInRadii r, r the bounding sphere's radius (the sphere the home view frames).
struct GroundPlacement
{
    osg::Vec3d centre;
    double halfExtent = 0.0;
};

/// False when the box or sphere is invalid or the radius is not positive (nothing to stand on).
bool placeGroundPlane(const osg::BoundingBoxd& modelBox, const osg::BoundingSphere& modelSphere,
                      GroundPlacement& placement);

/// The floor's geometry: one square (two triangles, counter-clockwise from above), normal +z,
/// a ReflectionCoefficient user value of `floor.coefficient` (collect/ReflectionMarking.h), and
/// GL_LIGHTING off. Unlit because osgviewer's headlight shines along the view direction, which in
/// the home view is horizontal, so a lit floor would get N.L = 0 and show only the 0.1 ambient.
/// Checker: white vertex colour modulated by the checker image (CheckerImage.h) on unit 0, with
/// GL_REPEAT, GL_LINEAR_MIPMAP_LINEAR minification and GL_LINEAR magnification, as a user's
/// textured floor would be set up (texture coordinates 0..groundTextureRepeats). Plain: the
/// colour groundPlainGrey and no texture.
osg::ref_ptr<osg::Geometry> createGroundPlane(const GroundPlacement& placement,
                                              const FloorOption& floor);

/// The scene floor= asks for: a Group holding `model` and the floor placed under the box of its
/// vertices in world coordinates (ModelBox.h). The group reports the
/// model's bounding sphere, so that the home view (osgGA's manipulators, osgrt-render --home,
/// osgrt-reference) frames the model as without the floor, and its culling is off (which turns it
/// off above it too, osg::Node::isCullingActive), so that this smaller sphere never culls the
/// floor; the floor's own geometry is culled by its own bound. Returns null with `problem` set
/// when the model has no bound to stand on.
osg::ref_ptr<osg::Group> addGroundPlane(osg::Node& model, const FloorOption& floor,
                                        std::string& problem);

} // namespace osgrt

#endif
