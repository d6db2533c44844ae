#include "FuzzedSceneGraph.h"

#include <osg/Billboard>
#include <osg/Camera>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Image>
#include <osg/LOD>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/PositionAttitudeTransform>
#include <osg/Switch>
#include <osg/TexEnv>
#include <osg/TexGen>
#include <osg/Texture2D>
#include <osg/ValueObject>

#include <vector>

namespace osgrt_fuzz
{
namespace
{

constexpr unsigned int maxNodes = 32;
constexpr unsigned int maxDepth = 6;
constexpr unsigned int maxArrayElements = 48;
constexpr unsigned int maxIndices = 64;
constexpr unsigned int maxImageSide = 8;

float real(FuzzInput& in)
{
    return float(in.number());
}

osg::Vec3 vec3(FuzzInput& in)
{
    return osg::Vec3(real(in), real(in), real(in));
}

osg::Vec4 vec4(FuzzInput& in)
{
    return osg::Vec4(real(in), real(in), real(in), real(in));
}

osg::Vec4 colour(FuzzInput& in)
{
    if (in.flag()) return vec4(in);
    return osg::Vec4(in.byte() / 255.0f, in.byte() / 255.0f, in.byte() / 255.0f, 1.0f);
}

template <typename ArrayT, typename Fill>
osg::ref_ptr<osg::Array> makeArray(FuzzInput& in, Fill fill)
{
    osg::ref_ptr<ArrayT> array = new ArrayT;
    for (unsigned int n = in.range(0, maxArrayElements); n > 0; --n)
        array->push_back(fill(in));
    return array;
}

osg::ref_ptr<osg::Array> vertexArray(FuzzInput& in)
{
    switch (in.range(0, 7))
    {
    case 0:
        return nullptr;
    case 1:
        return makeArray<osg::Vec2Array>(in,
                                         [](FuzzInput& i) { return osg::Vec2(real(i), real(i)); });
    case 2:
        return makeArray<osg::Vec4Array>(in, vec4);
    case 3:
        return makeArray<osg::Vec3dArray>(
            in, [](FuzzInput& i) { return osg::Vec3d(i.number(), i.number(), i.number()); });
    case 4:
        return makeArray<osg::ByteArray>(in, [](FuzzInput& i) { return GLbyte(i.byte()); });
    case 5:
        return makeArray<osg::FloatArray>(in, real);
    default:
        return makeArray<osg::Vec3Array>(in, vec3);
    }
}

osg::ref_ptr<osg::Array> normalArray(FuzzInput& in)
{
    switch (in.range(0, 4))
    {
    case 0:
        return nullptr;
    case 1:
        return makeArray<osg::Vec3bArray>(in, [](FuzzInput& i)
                                          { return osg::Vec3b(i.byte(), i.byte(), i.byte()); });
    case 2:
        return makeArray<osg::Vec3sArray>(in,
                                          [](FuzzInput& i)
                                          {
                                              return osg::Vec3s(short(i.range(0, 65535)),
                                                                short(i.range(0, 65535)),
                                                                short(i.range(0, 65535)));
                                          });
    case 3:
        return makeArray<osg::Vec4Array>(in, vec4);
    default:
        return makeArray<osg::Vec3Array>(in, vec3);
    }
}

osg::ref_ptr<osg::Array> colourArray(FuzzInput& in)
{
    switch (in.range(0, 3))
    {
    case 0:
        return nullptr;
    case 1:
        return makeArray<osg::Vec4ubArray>(
            in, [](FuzzInput& i) { return osg::Vec4ub(i.byte(), i.byte(), i.byte(), i.byte()); });
    case 2:
        return makeArray<osg::Vec3Array>(in, vec3);
    default:
        return makeArray<osg::Vec4Array>(in, colour);
    }
}

osg::ref_ptr<osg::Array> texCoordArray(FuzzInput& in)
{
    switch (in.range(0, 3))
    {
    case 0:
        return nullptr;
    case 1:
        return makeArray<osg::FloatArray>(in, real);
    case 2:
        return makeArray<osg::Vec4Array>(in, vec4);
    default:
        return makeArray<osg::Vec2Array>(in,
                                         [](FuzzInput& i) { return osg::Vec2(real(i), real(i)); });
    }
}

osg::Array::Binding binding(FuzzInput& in)
{
    return in.pick({osg::Array::BIND_PER_VERTEX, osg::Array::BIND_OFF, osg::Array::BIND_OVERALL,
                    osg::Array::BIND_PER_PRIMITIVE_SET, osg::Array::BIND_UNDEFINED});
}

GLenum primitiveMode(FuzzInput& in)
{
    return in.pick<GLenum>({GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                            GL_QUAD_STRIP, GL_POLYGON, GL_POINTS, GL_LINES, GL_LINE_STRIP,
                            GL_LINE_LOOP, 0x000A /* GL_LINES_ADJACENCY */,
                            0x000C /* GL_TRIANGLES_ADJACENCY */, 0x000E /* GL_PATCHES */});
}

/// A count or first index: usually small, sometimes far beyond any array.
unsigned int count(FuzzInput& in)
{
    if (in.range(0, 7) == 0)
        return in.pick<unsigned int>({1000000u, 0x7fffffffu, 0xfffffffdu, 0xffffffffu, in.u32()});
    return in.range(0, 60);
}

template <typename ElementsT>
osg::ref_ptr<osg::PrimitiveSet> drawElements(FuzzInput& in, GLenum mode)
{
    osg::ref_ptr<ElementsT> elements = new ElementsT(mode);
    for (unsigned int n = in.range(0, maxIndices); n > 0; --n)
        elements->push_back(typename ElementsT::value_type(in.flag() ? in.range(0, 50) : in.u32()));
    return elements;
}

osg::ref_ptr<osg::PrimitiveSet> primitiveSet(FuzzInput& in)
{
    const GLenum mode = primitiveMode(in);
    switch (in.range(0, 4))
    {
    case 0:
        return new osg::DrawArrays(mode, GLint(count(in)), GLsizei(count(in)));
    case 1:
    {
        osg::ref_ptr<osg::DrawArrayLengths> lengths =
            new osg::DrawArrayLengths(mode, GLint(count(in)));
        for (unsigned int n = in.range(0, 6); n > 0; --n)
            lengths->push_back(GLsizei(count(in)));
        return lengths;
    }
    case 2:
        return drawElements<osg::DrawElementsUByte>(in, mode);
    case 3:
        return drawElements<osg::DrawElementsUShort>(in, mode);
    default:
        return drawElements<osg::DrawElementsUInt>(in, mode);
    }
}

osg::ref_ptr<osg::Image> image(FuzzInput& in)
{
    osg::ref_ptr<osg::Image> result = new osg::Image;
    if (in.range(0, 5) == 0) return result; // no data at all
    const GLenum format =
        in.pick<GLenum>({GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_BGR,
                         GL_BGRA, GL_RED, GL_RG, GL_DEPTH_COMPONENT, GL_INTENSITY});
    const GLenum type =
        in.pick<GLenum>({GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, GL_BYTE, GL_HALF_FLOAT,
                         GL_INT, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_8_8_8_8});
    const int s = int(in.range(0, maxImageSide)), t = int(in.range(0, maxImageSide));
    result->allocateImage(s, t, 1, format, type);
    if (result->data())
        for (unsigned int i = 0; i < result->getTotalSizeInBytes(); ++i)
            result->data()[i] = in.byte();
    return result;
}

osg::StateAttribute::GLModeValue modeValue(FuzzInput& in)
{
    return in.pick<osg::StateAttribute::GLModeValue>(
        {osg::StateAttribute::ON, osg::StateAttribute::OFF,
         osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE,
         osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED,
         osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE | osg::StateAttribute::PROTECTED,
         osg::StateAttribute::INHERIT});
}

osg::ref_ptr<osg::StateSet> stateSet(FuzzInput& in,
                                     std::vector<osg::ref_ptr<osg::Texture2D>>& textures)
{
    osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
    for (unsigned int n = in.range(0, 5); n > 0; --n)
    {
        switch (in.range(0, 6))
        {
        case 0:
        {
            osg::ref_ptr<osg::Material> material = new osg::Material;
            material->setAmbient(osg::Material::FRONT_AND_BACK, colour(in));
            material->setDiffuse(osg::Material::FRONT, colour(in));
            material->setSpecular(osg::Material::FRONT_AND_BACK, colour(in));
            material->setEmission(osg::Material::BACK, colour(in));
            material->setShininess(osg::Material::FRONT_AND_BACK, real(in));
            material->setColorMode(in.pick({osg::Material::OFF, osg::Material::AMBIENT_AND_DIFFUSE,
                                            osg::Material::DIFFUSE, osg::Material::EMISSION,
                                            osg::Material::SPECULAR, osg::Material::AMBIENT}));
            state->setAttribute(material, modeValue(in));
            break;
        }
        case 1:
        {
            osg::ref_ptr<osg::Texture2D> texture;
            if (!textures.empty() && in.flag())
                texture = textures[in.range(0, std::uint32_t(textures.size() - 1))];
            else
            {
                texture = new osg::Texture2D;
                if (in.range(0, 4) != 0) texture->setImage(image(in));
                texture->setWrap(osg::Texture::WRAP_S,
                                 in.pick({osg::Texture::REPEAT, osg::Texture::CLAMP_TO_EDGE,
                                          osg::Texture::MIRROR, osg::Texture::CLAMP_TO_BORDER}));
                texture->setFilter(osg::Texture::MAG_FILTER,
                                   in.pick({osg::Texture::LINEAR, osg::Texture::NEAREST}));
                textures.push_back(texture);
            }
            state->setTextureAttributeAndModes(in.range(0, 2), texture, modeValue(in));
            break;
        }
        case 2:
            state->setMode(GL_LIGHTING, modeValue(in));
            break;
        case 3:
        {
            osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
            model->setAmbientIntensity(colour(in));
            model->setTwoSided(in.flag());
            model->setLocalViewer(in.flag());
            state->setAttributeAndModes(model, modeValue(in));
            break;
        }
        case 4:
        {
            osg::ref_ptr<osg::TexEnv> env = new osg::TexEnv(
                in.pick({osg::TexEnv::MODULATE, osg::TexEnv::DECAL, osg::TexEnv::BLEND,
                         osg::TexEnv::REPLACE, osg::TexEnv::ADD}));
            env->setColor(colour(in));
            state->setTextureAttribute(0, env, modeValue(in));
            break;
        }
        case 5:
        {
            // Held by a ref_ptr: with INHERIT the StateSet does not keep the attribute.
            osg::ref_ptr<osg::TexGen> texGen = new osg::TexGen;
            state->setTextureAttributeAndModes(0, texGen, modeValue(in));
            break;
        }
        default:
            state->setTextureMode(0, GL_TEXTURE_2D, modeValue(in));
            break;
        }
    }
    return state;
}

void reflectionValue(FuzzInput& in, osg::Object& object)
{
    const char* key = in.range(0, 7) == 0 ? "reflectioncoefficient" : "ReflectionCoefficient";
    switch (in.range(0, 5))
    {
    case 0:
        object.setUserValue(key, float(in.number()));
        break;
    case 1:
        object.setUserValue(key, in.number());
        break;
    case 2:
        object.setUserValue(key, std::string("0.5"));
        break;
    case 3:
        object.setUserValue(key, int(in.range(0, 3)) - 1);
        break;
    case 4:
        object.setUserValue(key, in.flag());
        break;
    default:
        break;
    }
}

osg::ref_ptr<osg::Geometry> geometry(FuzzInput& in,
                                     std::vector<osg::ref_ptr<osg::Texture2D>>& textures)
{
    osg::ref_ptr<osg::Geometry> result = new osg::Geometry;
    // OSG 3.6.5's own bound computation (osg::Drawable::computeBoundingBox, reached from any
    // getBound(), e.g. LOD::traverse) reads the vertex array at every index a primitive set
    // names, unchecked, and crashes on the out-of-range ones made here (fuzz/README.md). An
    // empty box from a callback keeps the run on the project's code.
    result->setComputeBoundingBoxCallback(new osg::Drawable::ComputeBoundingBoxCallback);
    result->setName(in.name());
    result->setVertexArray(vertexArray(in));
    if (osg::ref_ptr<osg::Array> normals = normalArray(in))
    {
        normals->setBinding(binding(in));
        result->setNormalArray(normals);
    }
    if (osg::ref_ptr<osg::Array> colours = colourArray(in))
    {
        colours->setBinding(binding(in));
        result->setColorArray(colours);
    }
    for (unsigned int unit = in.range(0, 2); unit > 0; --unit)
        if (osg::ref_ptr<osg::Array> texCoords = texCoordArray(in))
            result->setTexCoordArray(unit - 1, texCoords);
    for (unsigned int n = in.range(0, 4); n > 0; --n)
        result->addPrimitiveSet(primitiveSet(in));
    if (in.flag()) result->setStateSet(stateSet(in, textures));
    if (in.flag()) reflectionValue(in, *result);
    return result;
}

osg::Matrixd matrix(FuzzInput& in)
{
    switch (in.range(0, 3))
    {
    case 0:
        return osg::Matrixd::scale(in.number(), in.number(), in.number());
    case 1:
        return osg::Matrixd::rotate(in.number(), in.number(), in.number(), in.number()) *
               osg::Matrixd::translate(in.number(), in.number(), in.number());
    case 2:
        return osg::Matrixd(); // identity
    default:
    {
        osg::Matrixd any;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                any(r, c) = in.number();
        return any;
    }
    }
}

osg::ref_ptr<osg::Light> light(FuzzInput& in)
{
    osg::ref_ptr<osg::Light> result = new osg::Light(int(in.range(0, 9)));
    result->setPosition(in.flag() ? osg::Vec4(vec3(in), in.pick({0.0f, 1.0f, 2.0f})) : vec4(in));
    result->setDirection(vec3(in));
    result->setAmbient(colour(in));
    result->setDiffuse(colour(in));
    result->setSpecular(colour(in));
    result->setConstantAttenuation(real(in));
    result->setLinearAttenuation(real(in));
    result->setQuadraticAttenuation(real(in));
    result->setSpotExponent(real(in));
    result->setSpotCutoff(in.flag() ? 180.0f : real(in));
    return result;
}

class Builder
{
public:
    explicit Builder(FuzzInput& in) : _in(in) {}

    osg::ref_ptr<osg::Node> node(unsigned int depth)
    {
        if (_built.size() >= maxNodes || _in.empty()) return new osg::Group;
        if (!_built.empty() && _in.range(0, 7) == 0)
            return _built[_in.range(0, std::uint32_t(_built.size() - 1))]; // shared subgraph

        osg::ref_ptr<osg::Node> result;
        const bool leaf = depth >= maxDepth;
        switch (leaf ? 0 : _in.range(0, 10))
        {
        case 0:
        case 1:
        case 2:
        {
            osg::ref_ptr<osg::Geode> geode = new osg::Geode;
            for (unsigned int n = _in.range(1, 3); n > 0; --n)
                geode->addDrawable(geometry(_in, _textures));
            result = geode;
            break;
        }
        case 3:
        {
            osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(matrix(_in));
            if (_in.range(0, 3) == 0) transform->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
            result = withChildren(transform, depth);
            break;
        }
        case 4:
        {
            osg::ref_ptr<osg::PositionAttitudeTransform> transform =
                new osg::PositionAttitudeTransform;
            transform->setPosition(osg::Vec3d(_in.number(), _in.number(), _in.number()));
            transform->setAttitude(
                osg::Quat(_in.number(), _in.number(), _in.number(), _in.number()));
            transform->setScale(osg::Vec3d(_in.number(), _in.number(), _in.number()));
            transform->setPivotPoint(osg::Vec3d(_in.number(), _in.number(), _in.number()));
            result = withChildren(transform, depth);
            break;
        }
        case 5:
        {
            osg::ref_ptr<osg::Switch> choice = new osg::Switch;
            withChildren(choice, depth);
            for (unsigned int i = 0; i < choice->getNumChildren(); ++i)
                choice->setValue(i, _in.flag());
            result = choice;
            break;
        }
        case 6:
        {
            osg::ref_ptr<osg::LOD> lod = new osg::LOD;
            withChildren(lod, depth);
            for (unsigned int i = 0; i < lod->getNumChildren(); ++i)
                lod->setRange(i, float(_in.number()), float(_in.number()));
            result = lod;
            break;
        }
        case 7:
        {
            osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
            source->setLight(light(_in));
            if (_in.flag()) source->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
            result = withChildren(source, depth);
            break;
        }
        case 8:
        {
            osg::ref_ptr<osg::Billboard> billboard = new osg::Billboard;
            billboard->addDrawable(geometry(_in, _textures), osg::Vec3(vec3(_in)));
            result = billboard;
            break;
        }
        case 9:
            result = withChildren(new osg::Camera, depth);
            break;
        default:
            result = withChildren(new osg::Group, depth);
            break;
        }
        result->setName(_in.name());
        if (_in.range(0, 3) == 0) result->setStateSet(stateSet(_in, _textures));
        if (_in.range(0, 3) == 0) reflectionValue(_in, *result);
        if (_in.range(0, 15) == 0) result->setNodeMask(_in.u32());
        _built.push_back(result);
        return result;
    }

private:
    osg::ref_ptr<osg::Group> withChildren(osg::ref_ptr<osg::Group> group, unsigned int depth)
    {
        for (unsigned int n = _in.range(0, 3); n > 0; --n)
            group->addChild(node(depth + 1));
        return group;
    }

    FuzzInput& _in;
    std::vector<osg::ref_ptr<osg::Node>> _built;
    std::vector<osg::ref_ptr<osg::Texture2D>> _textures;
};

} // namespace

osg::ref_ptr<osg::Node> buildFuzzedSceneGraph(FuzzInput& in)
{
    return Builder(in).node(0);
}

osgrt::CollectOptions fuzzedCollectOptions(FuzzInput& in)
{
    osgrt::CollectOptions options;
    for (unsigned int n = in.range(0, 3); n > 0; --n)
    {
        osgrt::ReflectRule rule;
        rule.nameGlob = in.pick<const char*>({"*", "mirror", "Mirror?", "*.osgt", "a:b", "?*"});
        rule.coefficient = float(in.range(0, 4)) / 4.0f;
        options.reflectRules.push_back(rule);
    }
    if (in.range(0, 3) == 0) options.baseStateSet = nullptr;
    options.viewerHeadlight = in.flag();
    if (in.range(0, 3) == 0) options.traversalMode = osg::NodeVisitor::TRAVERSE_ALL_CHILDREN;
    return options;
}

} // namespace osgrt_fuzz
