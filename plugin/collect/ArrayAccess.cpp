#include "ArrayAccess.h"

namespace osgrt
{

namespace
{

template <class ArrayT>
const typename ArrayT::ElementDataType& element(const osg::Array& array, unsigned int index)
{
    return (*static_cast<const ArrayT*>(&array))[index];
}

} // namespace

bool readPosition(const osg::Array& array, unsigned int index, osg::Vec3d& position)
{
    if (index >= array.getNumElements()) return false;
    switch (array.getType())
    {
    case osg::Array::Vec2ArrayType:
    {
        const osg::Vec2& v = element<osg::Vec2Array>(array, index);
        position.set(v.x(), v.y(), 0.0);
        return true;
    }
    case osg::Array::Vec3ArrayType:
        position = osg::Vec3d(element<osg::Vec3Array>(array, index));
        return true;
    case osg::Array::Vec4ArrayType:
    {
        const osg::Vec4& v = element<osg::Vec4Array>(array, index);
        position.set(double(v.x()) / v.w(), double(v.y()) / v.w(), double(v.z()) / v.w());
        return true;
    }
    case osg::Array::Vec2dArrayType:
    {
        const osg::Vec2d& v = element<osg::Vec2dArray>(array, index);
        position.set(v.x(), v.y(), 0.0);
        return true;
    }
    case osg::Array::Vec3dArrayType:
        position = element<osg::Vec3dArray>(array, index);
        return true;
    case osg::Array::Vec4dArrayType:
    {
        const osg::Vec4d& v = element<osg::Vec4dArray>(array, index);
        position.set(v.x() / v.w(), v.y() / v.w(), v.z() / v.w());
        return true;
    }
    default:
        return false;
    }
}

bool readDirection(const osg::Array& array, unsigned int index, osg::Vec3d& direction)
{
    if (index >= array.getNumElements()) return false;
    switch (array.getType())
    {
    case osg::Array::Vec3ArrayType:
        direction = osg::Vec3d(element<osg::Vec3Array>(array, index));
        return true;
    case osg::Array::Vec3dArrayType:
        direction = element<osg::Vec3dArray>(array, index);
        return true;
    case osg::Array::Vec3bArrayType:
    {
        const osg::Vec3b& v = element<osg::Vec3bArray>(array, index);
        direction.set(v.x(), v.y(), v.z());
        return true;
    }
    case osg::Array::Vec3sArrayType:
    {
        const osg::Vec3s& v = element<osg::Vec3sArray>(array, index);
        direction.set(v.x(), v.y(), v.z());
        return true;
    }
    default:
        return false;
    }
}

bool readTexCoord(const osg::Array& array, unsigned int index, osg::Vec2& texCoord)
{
    if (index >= array.getNumElements()) return false;
    switch (array.getType())
    {
    case osg::Array::FloatArrayType:
        texCoord.set(element<osg::FloatArray>(array, index), 0.0f);
        return true;
    case osg::Array::Vec2ArrayType:
        texCoord = element<osg::Vec2Array>(array, index);
        return true;
    case osg::Array::Vec3ArrayType:
    {
        const osg::Vec3& v = element<osg::Vec3Array>(array, index);
        texCoord.set(v.x(), v.y());
        return true;
    }
    case osg::Array::Vec4ArrayType:
    {
        const osg::Vec4& v = element<osg::Vec4Array>(array, index);
        texCoord.set(v.x() / v.w(), v.y() / v.w());
        return true;
    }
    case osg::Array::DoubleArrayType:
        texCoord.set(float(element<osg::DoubleArray>(array, index)), 0.0f);
        return true;
    case osg::Array::Vec2dArrayType:
    {
        const osg::Vec2d& v = element<osg::Vec2dArray>(array, index);
        texCoord.set(float(v.x()), float(v.y()));
        return true;
    }
    default:
        return false;
    }
}

bool readColor(const osg::Array& array, unsigned int index, osg::Vec4& color)
{
    if (index >= array.getNumElements()) return false;
    switch (array.getType())
    {
    case osg::Array::Vec4ArrayType:
        color = element<osg::Vec4Array>(array, index);
        return true;
    case osg::Array::Vec3ArrayType:
    {
        const osg::Vec3& v = element<osg::Vec3Array>(array, index);
        color.set(v.x(), v.y(), v.z(), 1.0f);
        return true;
    }
    case osg::Array::Vec4ubArrayType:
    {
        const osg::Vec4ub& v = element<osg::Vec4ubArray>(array, index);
        color.set(v.r() / 255.0f, v.g() / 255.0f, v.b() / 255.0f, v.a() / 255.0f);
        return true;
    }
    case osg::Array::Vec3ubArrayType:
    {
        const osg::Vec3ub& v = element<osg::Vec3ubArray>(array, index);
        color.set(v.r() / 255.0f, v.g() / 255.0f, v.b() / 255.0f, 1.0f);
        return true;
    }
    case osg::Array::Vec4dArrayType:
    {
        const osg::Vec4d& v = element<osg::Vec4dArray>(array, index);
        color.set(float(v.x()), float(v.y()), float(v.z()), float(v.w()));
        return true;
    }
    case osg::Array::Vec3dArrayType:
    {
        const osg::Vec3d& v = element<osg::Vec3dArray>(array, index);
        color.set(float(v.x()), float(v.y()), float(v.z()), 1.0f);
        return true;
    }
    default:
        return false;
    }
}

} // namespace osgrt
