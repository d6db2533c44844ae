#ifndef OSGRT_COLLECT_COLLECTEDSCENE_H
#define OSGRT_COLLECT_COLLECTEDSCENE_H

#include <osg/BoundingSphere>
#include <osg/Drawable>
#include <osg/Material>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/TexEnv>
#include <osg/TexGen>
#include <osg/Texture>
#include <osg/Vec2>
#include <osg/Vec3d>
#include <osg/Vec4>
#include <osg/Vec4d>
#include <osg/ref_ptr>

#include <cstddef>
#include <string>
#include <vector>

namespace osgrt
{

/// Front-face values of the effective osg::Material of a drawable.
/// The defaults are GL's (and osg::Material's); the collector normally starts from osgviewer's
/// global Material instead (ViewerDefaults.h: ColorMode AMBIENT_AND_DIFFUSE).
struct MaterialValues
{
    osg::Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    osg::Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    osg::Vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    osg::Vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;
    /// With a mode other than OFF, GL_COLOR_MATERIAL makes the current colour (the vertex colour,
    /// see CollectedDrawable::colors) replace the named terms; Material::apply also sets the
    /// current colour from the material itself, so a drawable without colours uses `diffuse`.
    osg::Material::ColorMode colorMode = osg::Material::OFF;
};

/// One drawable, flattened to a world-space triangle soup the later stages upload unindexed.
/// Every per-vertex vector is either empty or holds exactly one entry per entry of `positions`.
struct CollectedDrawable
{
    std::string name;
    /// The source drawable, kept alive so later stages can reach it (e.g. to re-add it to the
    /// reflective graph); it is never modified.
    osg::ref_ptr<const osg::Drawable> drawable;
    /// Local-to-world matrix of the drawable's NodePath (row-vector convention: world = local * M).
    osg::Matrixd worldMatrix;
    /// The NodePath it was collected on, from the collected root to the drawable: with
    /// osg::computeLocalToWorld() it gives the world matrix of a later frame. Raw pointers into
    /// the user's graph, valid while that graph keeps its nodes.
    osg::NodePath nodePath;
    /// True when a transform on the path may change after collection: it has an update
    /// callback (an osg::AnimationPathCallback, say), a node above it has one (which may change
    /// it), or its data variance is DYNAMIC. The positions stay those of the collection time;
    /// a stage that follows motion re-reads the matrix from nodePath each frame.
    bool movable = false;

    /// World positions, three per triangle, wound counter-clockwise about the side the source's
    /// front face (and its normals) point to, also under mirroring transforms.
    std::vector<osg::Vec3d> positions;
    /// Unit world normals, one per position: the geometry's normals through the normal matrix
    /// (inverse transpose of the upper 3x3), or generated flat per face (normalsGenerated).
    std::vector<osg::Vec3d> normals;
    /// Unit-0 texture coordinates; present only when `texture` is set (untextured drawables upload
    /// none, as the design requires).
    std::vector<osg::Vec2> texCoords;
    /// Vertex colours; present only when the geometry binds a colour array (OVERALL and
    /// PER_PRIMITIVE_SET bindings are expanded per vertex).
    std::vector<osg::Vec4> colors;
    /// True when the geometry had no usable normal array and the normals are flat face normals.
    bool normalsGenerated = false;

    MaterialValues material;
    /// Effective unit-0 texture when its target mode is on; null when the drawable is untextured.
    osg::ref_ptr<const osg::Texture> texture;
    osg::TexEnv::Mode texEnvMode = osg::TexEnv::MODULATE;
    osg::Vec4 texEnvColor{0.0f, 0.0f, 0.0f, 0.0f};
    /// Effective unit-0 TexGen when GL_TEXTURE_GEN_S is on (e.g. cow.osgt's sphere map); the
    /// texCoords are then what the array holds, and a consumer must generate its own.
    osg::ref_ptr<const osg::TexGen> texGen;

    /// Effective ReflectionCoefficient in [0,1]; 0 means not reflective.
    float reflectionCoefficient = 0.0f;
    /// Sphere enclosing the world positions (centre of their box, radius to the farthest one).
    osg::BoundingSphered worldBound;

    /// Effective GL_LIGHTING mode; when false the drawable shows its colour unlit.
    bool lightingEnabled = false;
    /// Effective osg::LightModel: global ambient and two-sided lighting (GL defaults when none).
    osg::Vec4 lightModelAmbient{0.2f, 0.2f, 0.2f, 1.0f};
    bool twoSidedLighting = false;
    /// LightModel local viewer: specular highlights use the direction to the eye instead of
    /// eye-space +z (GL's default, and osgviewer's, is a non-local viewer).
    bool localViewer = false;

    std::size_t triangleCount() const { return positions.size() / 3; }
};

/// One light, in world coordinates unless `eyeRelative`.
struct CollectedLight
{
    enum class Source
    {
        Scene,    ///< from an osg::LightSource in the graph
        Headlight ///< osgviewer's stand-in light 0 (osg::View::HEADLIGHT)
    };

    Source source = Source::Scene;
    /// Position and spot direction are in eye coordinates, so the shader and the reference
    /// renderer must place the light relative to the camera: true for the headlight and for
    /// LightSources with ABSOLUTE_RF (CullVisitor applies those with an identity modelview).
    bool eyeRelative = false;
    unsigned int lightNum = 0;
    /// Name of the LightSource node (empty for the headlight).
    std::string name;

    /// Positional light: (x,y,z,1), already divided by w. Directional light (w = 0): unit xyz
    /// pointing towards the light, as GL's VP vector for an infinite light.
    osg::Vec4d position{0.0, 0.0, 1.0, 0.0};
    /// Unit spot axis (GL transforms it by the modelview's upper 3x3, not the inverse transpose).
    osg::Vec3d spotDirection{0.0, 0.0, -1.0};
    osg::Vec4 ambient{0.05f, 0.05f, 0.05f, 1.0f};
    osg::Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    osg::Vec4 specular{0.05f, 0.05f, 0.05f, 1.0f};
    float constantAttenuation = 1.0f;
    float linearAttenuation = 0.0f;
    float quadraticAttenuation = 0.0f;
    float spotExponent = 0.0f;
    /// Degrees; 180 means not a spot light.
    float spotCutoff = 180.0f;

    bool isDirectional() const { return position.w() == 0.0; }
};

/// What the collector saw, accepted and dropped; every drop and skip has its own counter.
struct CollectStats
{
    unsigned int drawablesVisited = 0;
    unsigned int drawablesCollected = 0;
    /// Visited geometries that produced no triangle (points/lines only, or every triangle dropped).
    unsigned int drawablesWithoutTriangles = 0;
    unsigned int drawablesWithGeneratedNormals = 0;

    unsigned int trianglesAccepted = 0;
    /// Zero area, repeated vertex or collinear within the relative threshold (TriangleQuality.h).
    unsigned int trianglesDroppedDegenerate = 0;
    /// A NaN or infinite world coordinate.
    unsigned int trianglesDroppedNonFinite = 0;
    /// An index past the end of the vertex array.
    unsigned int trianglesDroppedBadIndex = 0;
    /// Vertex normals that were zero or non-finite and were replaced by the face normal.
    unsigned int normalsRepaired = 0;
    /// Textured drawables without a unit-0 texcoord array: they get GL's current texcoord (0,0).
    unsigned int texturedWithoutTexCoords = 0;
    /// Primitive sets of modes with no triangle meaning for TriangleIndexFunctor (adjacency,
    /// patches); points and lines are not counted here.
    unsigned int primitiveSetsUnsupported = 0;
    /// DrawElements GL_TRIANGLES whose index count is not a multiple of 3: the tail is ignored.
    unsigned int primitiveSetsTruncated = 0;
    /// DrawArrays, DrawArrayLengths or MultiDrawArrays runs with a negative first, starting past
    /// the vertex array or reaching far beyond it: clipped (PrimitiveTriangles.h).
    unsigned int vertexRunsClipped = 0;

    // Geometries skipped, by reason.
    /// Drawables that are not osg::Geometry (osgText, custom drawables): no arrays to read.
    unsigned int skippedNotGeometry = 0;
    /// Geometries without a vertex array, or with an empty one.
    unsigned int skippedNoVertices = 0;
    /// Vertex arrays of a type that holds no positions (e.g. byte vectors).
    unsigned int skippedUnreadableVertices = 0;
    /// Geometries with pre-3.0 deprecated bindings, which OSG 3.6 itself refuses to draw.
    unsigned int skippedDeprecatedData = 0;
    /// Drawables of an osg::Billboard: their orientation depends on the eye.
    unsigned int skippedBillboardDrawables = 0;

    /// Nested osg::Camera subgraphs (HUDs, render-to-texture): rendered in another view.
    unsigned int camerasSkipped = 0;
    /// ReflectionCoefficient user values that were non-numeric, non-finite or outside [0,1].
    unsigned int invalidReflectionValues = 0;
    /// Scene lights that a later LightSource with the same light number replaced.
    unsigned int lightsReplaced = 0;
    /// Children that are also an ancestor (a cycle: a graph built in code, or read by a stock
    /// OSG reader from a file whose UniqueID references point back up): not entered again.
    unsigned int cyclesCut = 0;
};

/// The output of stage 1: everything the packing, BVH, shader and reference stages consume.
struct CollectedScene
{
    std::vector<CollectedDrawable> drawables;
    std::vector<CollectedLight> lights;
    CollectStats stats;
    /// Problems that did not stop collection (a drawable skipped, a ReflectionCoefficient
    /// rejected), one sentence each naming the node or drawable, for the caller to report with
    /// the name of the file.
    std::vector<std::string> warnings;
    /// Facts the user should know although nothing is wrong (a LightSource replacing another
    /// with the same light number), one sentence each, reported like the warnings.
    std::vector<std::string> notices;
    /// What was left out and why (nested cameras, billboards, drawables with nothing to trace),
    /// one sentence each, for the caller's detail log (OSG_NOTIFY_LEVEL=INFO).
    std::vector<std::string> details;

    std::size_t triangleCount() const;
    std::size_t reflectiveDrawableCount() const;
    /// One line for logs: the counts collected, dropped and skipped.
    std::string summary() const;
};

} // namespace osgrt

#endif
