// Small helpers for building test and demo scenes in code: lit, optionally
// textured geometry with explicit normals, so every scene states exactly what
// the renderer gets (no ShapeDrawable tessellation choices hidden in OSG).
#pragma once

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/Texture2D>

#include <string>

namespace osgrt::scenes
{

// A rectangle spanned by corner + u + v, facing along cross(u, v), as a grid of
// subdivisions^2 quads: fixed-function lighting is per vertex, so large walls need
// inner vertices to show a point light's falloff.
osg::ref_ptr<osg::Geometry> makeQuad(const osg::Vec3& corner, const osg::Vec3& u,
                                     const osg::Vec3& v, bool withTexCoords = false,
                                     int subdivisions = 1);

// A UV sphere with per-vertex normals; slices around z, stacks pole to pole.
osg::ref_ptr<osg::Geometry> makeSphere(const osg::Vec3& centre, float radius, int slices,
                                       int stacks);

// An axis-aligned box with outward normals, min corner and size.
osg::ref_ptr<osg::Geometry> makeBox(const osg::Vec3& minCorner, const osg::Vec3& size);

// Diffuse-plus-specular material; ambient follows diffuse as in OSG's default material.
osg::ref_ptr<osg::Material> makeMaterial(const osg::Vec4& diffuse, const osg::Vec4& specular,
                                         float shininess);

// A Geode named `name` holding `geometry` with `material` on its StateSet.
osg::ref_ptr<osg::Geode> makeObject(const std::string& name, osg::Geometry* geometry,
                                    osg::Material* material);

// Marks a node reflective the way the product reads it: a FloatValueObject
// "ReflectionCoefficient" in its user data.
void setReflectionCoefficient(osg::Node& node, float coefficient);

// A point light with attenuation, enabled on `stateRoot`.
osg::ref_ptr<osg::LightSource> makePointLight(int lightNum, const osg::Vec3& position,
                                              const osg::Vec4& diffuse, float constant,
                                              float linear, float quadratic,
                                              osg::StateSet& stateRoot);

// A spot light: makePointLight's light narrowed to a cone of half-angle `cutoffDegrees`
// around `direction`, falling off towards its edge with `exponent`.
osg::ref_ptr<osg::LightSource> makeSpotLight(int lightNum, const osg::Vec3& position,
                                             const osg::Vec3& direction, float cutoffDegrees,
                                             float exponent, const osg::Vec4& diffuse,
                                             float constant, float linear, float quadratic,
                                             osg::StateSet& stateRoot);

// A checkerboard RGB texture of `cells` x `cells` squares, generated (no image files).
osg::ref_ptr<osg::Texture2D> makeCheckerTexture(const std::string& name, int size, int cells,
                                                const osg::Vec3& colourA, const osg::Vec3& colourB);

// An RGB texture of `stripes` vertical stripes (constant along t) alternating between the
// two colours. Filtered LINEAR both ways, which is what docs/shading-model.md §4.4 models,
// so pass 1 and the reflections sample it identically.
osg::ref_ptr<osg::Texture2D> makeStripeTexture(const std::string& name, int size, int stripes,
                                               const osg::Vec3& colourA, const osg::Vec3& colourB);

} // namespace osgrt::scenes
