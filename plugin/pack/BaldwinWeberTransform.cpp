#include "pack/BaldwinWeberTransform.h"

namespace osgrt
{

BaldwinWeberRows baldwinWeberRows(const osg::Vec3d& a, const osg::Vec3d& b, const osg::Vec3d& c)
{
    const osg::Vec3d edge1 = b - a;
    const osg::Vec3d edge2 = c - a;
    const osg::Vec3d normal = edge1 ^ edge2;
    // det [edge1 edge2 normal] = normal . (edge1 x edge2) = |normal|^2.
    const double det = normal * normal;
    BaldwinWeberRows rows;
    if (!(det > 0.0)) return rows;

    // The inverse of the matrix with columns edge1, edge2, normal: its rows are the cross
    // products of the other two columns over the determinant.
    const osg::Vec3d inverse[3] = {(edge2 ^ normal) / det, (normal ^ edge1) / det, normal / det};
    for (int i = 0; i < 3; ++i)
        rows.row[i] = osg::Vec4f(float(inverse[i].x()), float(inverse[i].y()),
                                 float(inverse[i].z()), float(-(inverse[i] * a)));
    return rows;
}

} // namespace osgrt
