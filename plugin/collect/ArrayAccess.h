#ifndef OSGRT_COLLECT_ARRAYACCESS_H
#define OSGRT_COLLECT_ARRAYACCESS_H

#include <osg/Array>
#include <osg/Vec2>
#include <osg/Vec3d>
#include <osg/Vec4>

namespace osgrt
{

// Typed reads of one element of an osg::Array whatever its element type, so the triangulator
// does not need a template instantiation per array type. Each returns false when the index is
// out of range or the array type cannot hold that kind of value.

/// A vertex position. Vec2 arrays give z = 0; Vec4 arrays are homogeneous, so the point is
/// xyz / w (what the vertex stage computes after the perspective divide of an affine transform).
bool readPosition(const osg::Array& array, unsigned int index, osg::Vec3d& position);

/// A normal direction, not normalised. Signed byte and short normals are returned as the raw
/// integers: glNormalPointer maps them linearly to [-1,1], which only scales the vector, and
/// every normal is renormalised after the normal-matrix transform anyway.
bool readDirection(const osg::Array& array, unsigned int index, osg::Vec3d& direction);

/// A unit-0 style texture coordinate (s,t). Float arrays give (s,0); Vec4 arrays give
/// (s/q, t/q) because fixed-function 2D texturing divides by q.
bool readTexCoord(const osg::Array& array, unsigned int index, osg::Vec2& texCoord);

/// An RGBA colour. Unsigned byte colours are normalised by 1/255 as glColorPointer does; RGB
/// arrays get alpha 1.
bool readColor(const osg::Array& array, unsigned int index, osg::Vec4& color);

} // namespace osgrt

#endif
