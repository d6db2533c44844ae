// Renders one headless frame of a full-screen quad whose fragment shader
// (data/read_packed_scene.frag) includes the real shaders/scene_layout.glsl, embedded at build
// time, and answers one query per pixel through its readers: a vertex position, normal,
// texcoord or colour, a field of a drawable, material, light or texture record, a
// sampleSceneTexture() at a chosen uv, the count uniforms. The float image read back must hold
// the collected scene's values (and, for samples, what the GL specification's sampling rules
// give on the CPU), and OSG must report no GL error with ONCE_PER_ATTRIBUTE checking.
//
// The scene is the mixed test scene plus 17 textured triangles with distinct textures: 19
// textures, more than the 16 texture units GL guarantees, all sampled by one program through
// osgrt_textureTexels. The packed buffers are bound with setTextureAttributeAndModes(unit, ON),
// so on stock OSG this reports GL errors (glEnable(GL_TEXTURE_BUFFER)); the fork reports none.
//
// Usage: pack_glsl_layout_reader_matches_packer SHADER.frag

#include "CollectTestSupport.h"
#include "PackTestScene.h"
#include "SceneLayoutDecoder.h"
#include "TextureSamplingReference.h"

#include "headless/FramebufferCapture.h"
#include "headless/GLErrorCounter.h"
#include "headless/HeadlessViewer.h"

#include <graph/MaxTextureBufferSize.h>
#include <graph/PackedSceneBinding.h>
#include <pack/ScenePacker.h>
#include <shadersource/ShaderIncludes.h>
#include <shadersource/ShaderSource.h>

#include <osg/BoundingBox>
#include <osg/GLExtensions>
#include <osg/Geometry>
#include <osg/Program>
#include <osg/TextureBuffer>
#include <osgViewer/Viewer>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{

const int imageWidth = 64;
const unsigned int queryUnit = 0;
const unsigned int firstSceneUnit = 2;

enum Kind
{
    Position = 0,
    Normal = 1,
    TexCoord = 2,
    Color = 3,
    Drawable = 4,
    Material = 5,
    Light = 6,
    Texture = 7,
    Sample = 8,
    Counts = 9,
    TriangleTexCoords = 10
};

struct Query
{
    osg::Vec4 query;
    osg::Vec4d expected;
    /// Largest allowed difference per component: 0 for values the GLSL only fetches (the float
    /// framebuffer returns them exactly), a little for filtered samples.
    double tolerance;
    std::string what;
};

osg::Vec4d vec4d(const osg::Vec4& v)
{
    return osg::Vec4d(v.x(), v.y(), v.z(), v.w());
}

/// x rounded to float and widened back. Through a volatile because GCC 12.2 at -O2 (its SLP
/// vectorizer) was seen to drop the float(x) of `osg::Vec4d(float(x), float(y), ...)` in this
/// file, storing the unrounded doubles; a volatile store cannot be elided.
double asFloat(double x)
{
    volatile float rounded = float(x);
    return rounded;
}

osg::Vec4d asFloats(const osg::Vec3d& v, double w)
{
    return osg::Vec4d(asFloat(v.x()), asFloat(v.y()), asFloat(v.z()), w);
}

osg::Vec4d rebased(const osg::Vec3d& world, const osg::Vec3d& origin, double w)
{
    return asFloats(world - origin, w);
}

class QueryList
{
public:
    void add(Kind kind, int index, float a, float b, const osg::Vec4d& expected,
             const std::string& what, double tolerance = 0.0)
    {
        _queries.push_back({osg::Vec4(float(kind), float(index), a, b), expected, tolerance, what});
    }
    const std::vector<Query>& queries() const { return _queries; }

private:
    std::vector<Query> _queries;
};

int seedOf(const osg::Texture& texture)
{
    // makeTestTexture names its textures "texture-<seed>".
    return std::stoi(texture.getName().substr(texture.getName().find('-') + 1));
}

void addVertexQueries(const osgrt::CollectedScene& scene, const osg::Vec3d& origin, QueryList& list)
{
    int triangle = 0;
    for (std::size_t d = 0; d < scene.drawables.size(); ++d)
    {
        const osgrt::CollectedDrawable& drawable = scene.drawables[d];
        for (std::size_t t = 0; t < drawable.triangleCount(); ++t, ++triangle)
            for (int v = 0; v < 3; ++v)
            {
                const std::size_t k = 3 * t + v;
                const std::string where = drawable.name + " triangle " + std::to_string(triangle) +
                                          " vertex " + std::to_string(v);
                // w: fetchTriangleSource, the triangle's index within its drawable (each
                // drawable here is one BVH leaf, which keeps the collected order).
                list.add(Position, triangle, float(v), 0,
                         rebased(drawable.positions[k], origin, double(t)), "position of " + where);
                // The default shared-vertex layout keeps normals as 16-bit octahedral codes:
                // within 2e-4 of the float normal (0.01 degrees, pack.shared_vertices_*).
                list.add(Normal, triangle, float(v), 0, asFloats(drawable.normals[k], 0.0),
                         "normal of " + where, 2e-4);
                if (drawable.texture.valid())
                {
                    const osg::Vec4d uv(drawable.texCoords[k].x(), drawable.texCoords[k].y(), 0, 0);
                    // b: the drawable, whose record says where its texcoords and colours are.
                    list.add(TexCoord, triangle, float(v), float(d), uv, "texcoord of " + where);
                    list.add(TriangleTexCoords, triangle, float(v), float(d), uv,
                             "fetchTriangleTexCoords of " + where);
                }
                if (!drawable.colors.empty())
                    list.add(Color, triangle, float(v), float(d), vec4d(drawable.colors[k]),
                             "colour of " + where);
            }
    }
}

void addRecordQueries(const osgrt::CollectedScene& scene, const osgrt::PackedScene& packed,
                      QueryList& list)
{
    int firstTriangle = 0, texCoordOffset = 0, colorOffset = 0;
    for (std::size_t d = 0; d < scene.drawables.size(); ++d)
    {
        const osgrt::CollectedDrawable& drawable = scene.drawables[d];
        const int triangles = int(drawable.triangleCount());
        const int material = packed.drawableMaterial[d];
        const std::string name = drawable.name;
        list.add(Drawable, int(d), 0, 0,
                 osg::Vec4d(firstTriangle, triangles, material, packed.drawableTexture[d]),
                 name + " ranges");
        const int flags = (drawable.lightingEnabled ? 1 : 0) | (drawable.twoSidedLighting ? 2 : 0) |
                          (drawable.normalsGenerated ? 4 : 0) | (drawable.texGen.valid() ? 8 : 0);
        list.add(Drawable, int(d), 1, 0,
                 osg::Vec4d(drawable.texture.valid() ? texCoordOffset : -1,
                            drawable.colors.empty() ? -1 : colorOffset, flags,
                            drawable.reflectionCoefficient),
                 name + " attributes");
        list.add(Drawable, int(d), 2, 0,
                 rebased(drawable.worldBound.center(), packed.origin,
                         asFloat(drawable.worldBound.radius())),
                 name + " bound");
        list.add(Drawable, int(d), 3, 0, vec4d(drawable.lightModelAmbient),
                 name + " light model ambient");

        const osgrt::MaterialValues& m = drawable.material;
        const std::string of = " of the material of " + name;
        list.add(Material, material, 0, 0, vec4d(m.ambient), "ambient" + of);
        list.add(Material, material, 1, 0, vec4d(m.diffuse), "diffuse" + of);
        list.add(Material, material, 2, 0, vec4d(m.specular), "specular" + of);
        list.add(Material, material, 3, 0, vec4d(m.emission), "emission" + of);
        list.add(Material, material, 4, 0, vec4d(drawable.texEnvColor), "texenv colour" + of);
        list.add(Material, material, 5, 0,
                 osg::Vec4d(m.shininess, m.colorMode == osg::Material::OFF ? 0 : int(m.colorMode),
                            int(drawable.texEnvMode), 0),
                 "shininess and modes" + of);

        firstTriangle += triangles;
        if (drawable.texture.valid()) texCoordOffset += 3 * triangles;
        if (!drawable.colors.empty()) colorOffset += 3 * triangles;
    }

    for (std::size_t i = 0; i < scene.lights.size(); ++i)
    {
        const osgrt::CollectedLight& light = scene.lights[i];
        const std::string of = " of light " + std::to_string(i);
        const osg::Vec3d xyz(light.position.x(), light.position.y(), light.position.z());
        const bool rebase = !light.isDirectional() && !light.eyeRelative;
        list.add(Light, int(i), 0, 0,
                 rebase ? rebased(xyz, packed.origin, 1.0) : asFloats(xyz, light.position.w()),
                 "position" + of);
        list.add(Light, int(i), 1, 0, vec4d(light.ambient), "ambient" + of);
        list.add(Light, int(i), 2, 0, vec4d(light.diffuse), "diffuse" + of);
        list.add(Light, int(i), 3, 0, vec4d(light.specular), "specular" + of);
        list.add(Light, int(i), 4, 0, asFloats(light.spotDirection, light.spotExponent),
                 "spot direction" + of);
        list.add(Light, int(i), 5, 0,
                 osg::Vec4d(light.constantAttenuation, light.linearAttenuation,
                            light.quadraticAttenuation, light.spotCutoff),
                 "attenuation" + of);
        list.add(Light, int(i), 6, 0, osg::Vec4d(light.eyeRelative ? 1 : 0, light.lightNum, 0, 0),
                 "flags" + of);
    }
}

/// Directory fields and samples of every texture, at uvs inside, beside and far outside [0,1]
/// whose texel-space fractions stay clear of filter boundaries (0.3 and 0.8 of a texel).
void addTextureQueries(const osgrt::CollectedScene& scene, const osgrt::PackedScene& packed,
                       QueryList& list)
{
    const osgrt_test::SceneLayoutDecoder decoder(packed);
    std::vector<bool> done(packed.textureCount, false);
    for (std::size_t d = 0; d < scene.drawables.size(); ++d)
    {
        const int index = packed.drawableTexture[d];
        if (index < 0 || done[index]) continue;
        done[index] = true;
        const osg::Texture& texture = *scene.drawables[d].texture;
        const osg::Image& image = *texture.getImage(0);
        osgrt_test::SamplingParameters p;
        p.width = image.s();
        p.height = image.t();
        p.wrapS = texture.getWrap(osg::Texture::WRAP_S);
        p.wrapT = texture.getWrap(osg::Texture::WRAP_T);
        p.filter = texture.getFilter(osg::Texture::MAG_FILTER);
        p.border = texture.getBorderColor();
        const std::string name = texture.getName();

        list.add(Texture, index, 0, 0,
                 osg::Vec4d(decoder.texture(index).texelOffset, p.width, p.height, p.filter),
                 name + " extent");
        list.add(Texture, index, 1, 0, osg::Vec4d(p.wrapS, p.wrapT, 0, 0), name + " wrap");
        list.add(
            Texture, index, 2, 0,
            asFloats(osg::Vec3d(p.border.r(), p.border.g(), p.border.b()), asFloat(p.border.a())),
            name + " border");

        const int seed = seedOf(texture);
        const GLenum format = image.getPixelFormat();
        const osgrt_test::TexelLookup texel = [&](int s, int t)
        {
            const osgrt_test::Texel bytes = osgrt_test::expectedTexel(format, seed, s, t);
            return osg::Vec4d(bytes[0], bytes[1], bytes[2], bytes[3]) / 255.0;
        };
        const int uSteps[] = {-p.width - 1,   -1, 0, p.width / 2, p.width - 1, p.width,
                              2 * p.width + 1};
        const int vSteps[] = {-1, 0, p.height - 1, p.height};
        for (int uStep : uSteps)
            for (double uFraction : {0.3, 0.8})
                for (int vStep : vSteps)
                {
                    const float u = float((uStep + uFraction) / p.width);
                    const float v = float((vStep + 0.65) / p.height);
                    std::ostringstream what;
                    what << name << " sampled at (" << u << ", " << v << ")";
                    list.add(Sample, index, u, v, osgrt_test::referenceSample(p, texel, u, v),
                             what.str(), 2e-6);
                }
    }
}

void addCountQueries(const osgrt::CollectedScene& scene, const osgrt::PackedScene& packed,
                     QueryList& list)
{
    osg::BoundingBoxd box;
    for (const osgrt::CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& p : drawable.positions)
            box.expandBy(p);
    const int lights = int(scene.lights.size()), drawables = int(scene.drawables.size());
    // The mixed scene has 4 distinct materials; the added triangles reuse material A.
    const int materials = 4;
    int triangles = 0;
    for (const osgrt::CollectedDrawable& drawable : scene.drawables)
        triangles += int(drawable.triangleCount());
    const int materialsStart = 7 * lights, drawablesStart = materialsStart + 6 * materials,
              texturesStart = drawablesStart + 4 * drawables;
    list.add(Counts, 0, 0, 0, osg::Vec4d(lights, materials, drawables, packed.textureCount),
             "light, material, drawable and texture counts");
    list.add(Counts, 0, 1, 0, osg::Vec4d(triangles, materialsStart, drawablesStart, texturesStart),
             "triangle count and record starts");
    list.add(Counts, 0, 2, 0, asFloats(box.center(), 0.0), "osgrt_sceneOrigin");
}

osg::ref_ptr<osg::TextureBuffer> makeQueryBuffer(const std::vector<Query>& queries)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(int(queries.size()), 1, 1, GL_RGBA, GL_FLOAT);
    image->setInternalTextureFormat(GL_RGBA32F_ARB);
    for (std::size_t i = 0; i < queries.size(); ++i)
        *reinterpret_cast<osg::Vec4f*>(image->data(int(i))) = queries[i].query;
    osg::ref_ptr<osg::TextureBuffer> buffer = new osg::TextureBuffer;
    buffer->setImage(image.get());
    buffer->setInternalFormat(GL_RGBA32F_ARB);
    return buffer;
}

bool readFile(const std::string& path, std::string& text)
{
    std::ifstream in(path.c_str(), std::ios::binary);
    if (!in) return false;
    std::ostringstream content;
    content << in.rdbuf();
    text = content.str();
    return true;
}

osg::ref_ptr<osg::Node> makeQueryQuad(const osgrt::PackedScene& packed,
                                      const std::vector<Query>& queries,
                                      const std::string& fragmentSource)
{
    osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(
        osg::Vec3(-1.0f, -1.0f, 0.0f), osg::Vec3(2.0f, 0.0f, 0.0f), osg::Vec3(0.0f, 2.0f, 0.0f));
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(new osg::Shader(osg::Shader::VERTEX,
                                       "#version 330 compatibility\n"
                                       "void main() { gl_Position = ftransform(); }\n"));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, fragmentSource));

    osg::StateSet* stateSet = quad->getOrCreateStateSet();
    stateSet->setAttributeAndModes(program.get());
    osgrt::bindPackedScene(packed, *stateSet, firstSceneUnit);
    stateSet->setTextureAttributeAndModes(queryUnit, makeQueryBuffer(queries).get(),
                                          osg::StateAttribute::ON);
    stateSet->addUniform(new osg::Uniform("queries", int(queryUnit)));
    stateSet->addUniform(new osg::Uniform("queryCount", int(queries.size())));
    stateSet->addUniform(new osg::Uniform("imageWidth", imageWidth));
    return quad;
}

int compare(const osg::Image& image, const std::vector<Query>& queries)
{
    int mismatches = 0;
    for (std::size_t i = 0; i < queries.size(); ++i)
    {
        const osg::Vec4f& pixel = *reinterpret_cast<const osg::Vec4f*>(
            image.data(int(i % imageWidth), int(i / imageWidth)));
        const Query& q = queries[i];
        bool equal = true;
        double worst = 0.0;
        for (int c = 0; c < 4; ++c)
        {
            const double difference = std::fabs(double(pixel[c]) - q.expected[c]);
            worst = std::max(worst, difference);
            equal = equal && difference <= q.tolerance;
        }
        osgrt_test::report(equal, __FILE__, __LINE__,
                           q.what + ": GLSL gave " + osgrt_test::show(pixel) + ", expected " +
                               osgrt_test::show(q.expected) + " (differs by up to " +
                               osgrt_test::show(worst) + ")");
        if (!equal) ++mismatches;
    }
    return mismatches;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: " << argv[0] << " read_packed_scene.frag" << std::endl;
        return 2;
    }
    std::string shaderText, error;
    if (!readFile(argv[1], shaderText))
    {
        std::cerr << "FAIL: cannot read " << argv[1] << std::endl;
        return 1;
    }
    const std::string fragmentSource = osgrt::expandShaderIncludes(
        shaderText, "read_packed_scene.frag", osgrt::loadShaderSource, error);
    if (fragmentSource.empty())
    {
        std::cerr << "FAIL: " << error << std::endl;
        return 1;
    }

    osgrt::CollectedScene scene = osgrt_test::makeMixedScene();
    osgrt_test::addTexturedTriangles(scene, osgrt_test::makeDistinctTextures(17));

    osg::ref_ptr<osgrt::GLErrorCounter> glErrors = osgrt::installGLErrorCounter();
    osgViewer::Viewer viewer;
    // Sized once the query count is known; every query is one pixel.
    const int queryEstimate = 4096;
    osgrt::HeadlessSettings settings;
    settings.width = imageWidth;
    settings.height = queryEstimate / imageWidth;
    osg::ref_ptr<osgrt::HeadlessGraphicsContext> context =
        osgrt::setUpHeadlessViewer(viewer, settings, error);
    if (!context)
    {
        std::cerr << "FAIL: " << error << std::endl;
        return 1;
    }
    osg::Camera* camera = viewer.getCamera();
    camera->setProjectionMatrixAsOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    camera->setViewMatrix(osg::Matrix::identity());
    camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);

    // The limit comes from the context, through the query pass 2 makes at its first cull.
    viewer.realize();
    if (!viewer.isRealized() || !context->makeCurrent())
    {
        std::cerr << "FAIL: cannot realize the OSMesa context: " << context->getError()
                  << std::endl;
        return 1;
    }
    const GLint maxTexels = osgrt::queryCurrentMaxTextureBufferSize();
    context->releaseContext();
    std::cout << "GL_MAX_TEXTURE_BUFFER_SIZE: " << maxTexels << " texels" << std::endl;
    if (maxTexels < osgrt::guaranteedMaxTextureBufferSize)
    {
        std::cerr << "FAIL: the context reports GL_MAX_TEXTURE_BUFFER_SIZE " << maxTexels
                  << ", below the " << osgrt::guaranteedMaxTextureBufferSize
                  << " texels GL 3.1 guarantees" << std::endl;
        return 1;
    }
    if (context->getColorBufferType() != GL_FLOAT)
    {
        std::cerr << "FAIL: the OSMesa colour buffer is not float; values cannot be compared"
                  << std::endl;
        return 1;
    }

    osgrt::PackedScene packed;
    if (!osgrt::packScene(scene, maxTexels, packed, error))
    {
        std::cerr << "FAIL: " << error << std::endl;
        return 1;
    }
    QueryList list;
    addVertexQueries(scene, packed.origin, list);
    addRecordQueries(scene, packed, list);
    addTextureQueries(scene, packed, list);
    addCountQueries(scene, packed, list);
    const std::vector<Query>& queries = list.queries();
    if (int(queries.size()) > queryEstimate)
    {
        std::cerr << "FAIL: " << queries.size() << " queries do not fit the " << imageWidth << "x"
                  << settings.height << " image" << std::endl;
        return 1;
    }
    std::cout << queries.size() << " queries over " << packed.textureCount << " textures, "
              << packed.triangleCount << " triangles" << std::endl;

    viewer.setSceneData(makeQueryQuad(packed, queries, fragmentSource).get());
    viewer.frame();
    // Positions, enums and texel offsets lie outside [0, 1]. The shader's outputs reach the float
    // buffer unclamped, but glReadPixels on OSMesa clamps them to [0, 1] under GL's default
    // GL_CLAMP_READ_COLOR (GL_FIXED_ONLY), so switch read clamping off for the capture.
    if (context->makeCurrent())
    {
        const osg::GLExtensions* extensions = context->getState()->get<osg::GLExtensions>();
        if (extensions->isClampColorSupported)
            extensions->glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
        context->releaseContext();
    }
    osg::ref_ptr<osg::Image> image = osgrt::captureFramebuffer(*camera, error);
    const unsigned int errorCount = glErrors->getCount();
    glErrors->uninstall();
    if (!image)
    {
        std::cerr << "FAIL: " << error << std::endl;
        return 1;
    }

    const int mismatches = compare(*image, queries);
    std::cout << "queries whose GLSL answer differs: " << mismatches << " of " << queries.size()
              << std::endl;
    std::cout << "GL errors detected: " << errorCount << " (expecting none)" << std::endl;
    CHECK_EQ(errorCount, 0u);
    return osgrt_test::finishChecks("glsl_layout_reader_matches_packer");
}
