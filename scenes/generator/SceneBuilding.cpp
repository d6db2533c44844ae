#include "SceneBuilding.h"

#include <osg/Image>
#include <osg/ValueObject>

#include <algorithm>
#include <cmath>
#include <functional>

namespace osgrt::scenes
{

osg::ref_ptr<osg::Geometry> makeQuad(const osg::Vec3& corner, const osg::Vec3& u,
                                     const osg::Vec3& v, bool withTexCoords, int subdivisions)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec2Array> texCoords = new osg::Vec2Array;
    osg::Vec3 normal = u ^ v;
    normal.normalize();
    const int n = std::max(1, subdivisions);
    for (int j = 0; j <= n; ++j)
    {
        for (int i = 0; i <= n; ++i)
        {
            const float a = float(i) / n, b = float(j) / n;
            vertices->push_back(corner + u * a + v * b);
            normals->push_back(normal);
            texCoords->push_back(osg::Vec2(a, b));
        }
    }
    osg::ref_ptr<osg::DrawElementsUShort> quads = new osg::DrawElementsUShort(GL_QUADS);
    for (int j = 0; j < n; ++j)
    {
        for (int i = 0; i < n; ++i)
        {
            const unsigned short first = j * (n + 1) + i;
            quads->push_back(first);
            quads->push_back(first + 1);
            quads->push_back(first + n + 2);
            quads->push_back(first + n + 1);
        }
    }
    geometry->setVertexArray(vertices);
    geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
    if (withTexCoords) geometry->setTexCoordArray(0, texCoords, osg::Array::BIND_PER_VERTEX);
    geometry->addPrimitiveSet(quads);
    return geometry;
}

osg::ref_ptr<osg::Geometry> makeSphere(const osg::Vec3& centre, float radius, int slices,
                                       int stacks)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec2Array> texCoords = new osg::Vec2Array;
    for (int stack = 0; stack <= stacks; ++stack)
    {
        const double theta = osg::PI * double(stack) / stacks;
        for (int slice = 0; slice <= slices; ++slice)
        {
            const double phi = 2.0 * osg::PI * double(slice) / slices;
            const osg::Vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
            vertices->push_back(centre + n * radius);
            normals->push_back(n);
            texCoords->push_back(osg::Vec2(float(slice) / slices, 1.0f - float(stack) / stacks));
        }
    }
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    const int row = slices + 1;
    for (int stack = 0; stack < stacks; ++stack)
    {
        for (int slice = 0; slice < slices; ++slice)
        {
            const unsigned a = stack * row + slice, b = a + 1, c = a + row, d = c + 1;
            // The pole rows collapse to a point: emit only the non-degenerate triangle there.
            if (stack != 0)
            {
                triangles->push_back(a);
                triangles->push_back(c);
                triangles->push_back(b);
            }
            if (stack != stacks - 1)
            {
                triangles->push_back(b);
                triangles->push_back(c);
                triangles->push_back(d);
            }
        }
    }
    geometry->setVertexArray(vertices);
    geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
    geometry->setTexCoordArray(0, texCoords, osg::Array::BIND_PER_VERTEX);
    geometry->addPrimitiveSet(triangles);
    return geometry;
}

osg::ref_ptr<osg::Geometry> makeBox(const osg::Vec3& minCorner, const osg::Vec3& size)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    const osg::Vec3 x(size.x(), 0, 0), y(0, size.y(), 0), z(0, 0, size.z());
    const osg::Vec3 o = minCorner;
    auto face = [&](const osg::Vec3& corner, const osg::Vec3& u, const osg::Vec3& v)
    {
        osg::Vec3 n = u ^ v;
        n.normalize();
        for (const osg::Vec3& p : {corner, corner + u, corner + u + v, corner + v})
        {
            vertices->push_back(p);
            normals->push_back(n);
        }
    };
    face(o, y, x);     // bottom, -z
    face(o + z, x, y); // top, +z
    face(o, x, z);     // front, -y
    face(o + y, z, x); // back, +y
    face(o, z, y);     // left, -x
    face(o + x, y, z); // right, +x
    geometry->setVertexArray(vertices);
    geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, GLsizei(vertices->size())));
    return geometry;
}

osg::ref_ptr<osg::Material> makeMaterial(const osg::Vec4& diffuse, const osg::Vec4& specular,
                                         float shininess)
{
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setAmbient(osg::Material::FRONT_AND_BACK, diffuse);
    material->setDiffuse(osg::Material::FRONT_AND_BACK, diffuse);
    material->setSpecular(osg::Material::FRONT_AND_BACK, specular);
    material->setShininess(osg::Material::FRONT_AND_BACK, shininess);
    return material;
}

osg::ref_ptr<osg::Geode> makeObject(const std::string& name, osg::Geometry* geometry,
                                    osg::Material* material)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName(name);
    geometry->setName(name);
    geode->addDrawable(geometry);
    if (material) geode->getOrCreateStateSet()->setAttributeAndModes(material);
    return geode;
}

void setReflectionCoefficient(osg::Node& node, float coefficient)
{
    node.setUserValue("ReflectionCoefficient", coefficient);
}

osg::ref_ptr<osg::LightSource> makePointLight(int lightNum, const osg::Vec3& position,
                                              const osg::Vec4& diffuse, float constant,
                                              float linear, float quadratic,
                                              osg::StateSet& stateRoot)
{
    osg::ref_ptr<osg::Light> light = new osg::Light(lightNum);
    light->setPosition(osg::Vec4(position, 1.0f));
    light->setAmbient(osg::Vec4(0.05f, 0.05f, 0.05f, 1.0f));
    light->setDiffuse(diffuse);
    light->setSpecular(diffuse);
    light->setConstantAttenuation(constant);
    light->setLinearAttenuation(linear);
    light->setQuadraticAttenuation(quadratic);
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->setName("light" + std::to_string(lightNum));
    source->setLight(light);
    source->setLocalStateSetModes(osg::StateAttribute::ON);
    source->setStateSetModes(stateRoot, osg::StateAttribute::ON);
    return source;
}

osg::ref_ptr<osg::LightSource> makeSpotLight(int lightNum, const osg::Vec3& position,
                                             const osg::Vec3& direction, float cutoffDegrees,
                                             float exponent, const osg::Vec4& diffuse,
                                             float constant, float linear, float quadratic,
                                             osg::StateSet& stateRoot)
{
    osg::ref_ptr<osg::LightSource> source =
        makePointLight(lightNum, position, diffuse, constant, linear, quadratic, stateRoot);
    osg::Light* light = source->getLight();
    light->setDirection(direction);
    light->setSpotCutoff(cutoffDegrees);
    light->setSpotExponent(exponent);
    return source;
}

namespace
{

// An RGB texture of two colours, colourA where useA(s, t) holds, repeating in both directions.
osg::ref_ptr<osg::Texture2D> makeTwoColourTexture(const std::string& name, int size,
                                                  const std::function<bool(int, int)>& useA,
                                                  const osg::Vec3& colourA,
                                                  const osg::Vec3& colourB,
                                                  osg::Texture::FilterMode magFilter)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(size, size, 1, GL_RGB, GL_UNSIGNED_BYTE);
    image->setInternalTextureFormat(GL_RGB8);
    for (int t = 0; t < size; ++t)
    {
        for (int s = 0; s < size; ++s)
        {
            const osg::Vec3& c = useA(s, t) ? colourA : colourB;
            unsigned char* p = image->data(s, t);
            for (int i = 0; i < 3; ++i)
                p[i] = (unsigned char)std::lround(osg::clampBetween(c[i], 0.0f, 1.0f) * 255.0f);
        }
    }
    image->setFileName(name + ".rgb");
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image);
    texture->setName(name);
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR);
    texture->setFilter(osg::Texture::MAG_FILTER, magFilter);
    texture->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
    texture->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
    return texture;
}

} // namespace

osg::ref_ptr<osg::Texture2D> makeCheckerTexture(const std::string& name, int size, int cells,
                                                const osg::Vec3& colourA, const osg::Vec3& colourB)
{
    return makeTwoColourTexture(
        name, size,
        [=](int s, int t) { return ((s * cells / size) + (t * cells / size)) % 2 == 0; }, colourA,
        colourB, osg::Texture::NEAREST);
}

osg::ref_ptr<osg::Texture2D> makeStripeTexture(const std::string& name, int size, int stripes,
                                               const osg::Vec3& colourA, const osg::Vec3& colourB)
{
    return makeTwoColourTexture(
        name, size, [=](int s, int) { return (s * stripes / size) % 2 == 0; }, colourA, colourB,
        osg::Texture::LINEAR);
}

} // namespace osgrt::scenes
