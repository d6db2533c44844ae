// osgdb_raytrace: the pseudo-loader `model.osgt.raytrace` (or `model.osgt.depth=2.raytrace`)
// that loads a model and returns it with raytraced mirror reflections, in the manner of OSG's
// rot/trans/scale pseudo-loaders. The pipeline: collect (stage 1) -> accel (stage 2, the BVH) ->
// pack (stage 3) -> the two-pass graph (stage 4) with pass 2's shaders and the runtime keys.

#include "collect/SceneCollector.h"
#include "floor/GroundPlane.h"
#include "graph/RaytraceGraph.h"
#include "graph/RaytraceProgram.h"
#include "keys/RaytraceKeyHandler.h"
#include "messages/LoaderMessage.h"
#include "options/FileNameParameters.h"
#include "options/RaytraceOptions.h"
#include "pack/SceneLayout.h"
#include "pack/ScenePacker.h"

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/Registry>

#include <chrono>
#include <climits>
#include <sstream>

namespace
{

using osgrt::LoaderStage;

class ReaderWriterRaytrace : public osgDB::ReaderWriter
{
public:
    ReaderWriterRaytrace()
    {
        supportsExtension("raytrace", "Raytraced mirror reflections pseudo-loader "
                                      "(model.osgt.raytrace, model.osgt.depth=2.raytrace)");
        const osgrt::RaytraceOptions defaults;
        supportsOption("depth=<" + std::to_string(osgrt::minimumDepth) + ".." +
                           std::to_string(osgrt::maximumDepth) + ">",
                       "Reflection bounces (default " + std::to_string(defaults.depth) +
                           "; 0 shows none)");
        supportsOption("mode=<" + osgrt::joinedNames(osgrt::allRenderModes(), "|") + ">",
                       std::string("Lighting by the fixed pipeline or the shader, shader on "
                                   "reflective objects or on all (default ") +
                           osgrt::renderModeName(defaults.mode) + ")");
        supportsOption("method=<" + osgrt::joinedNames(osgrt::allIntersectionMethods(), "|") + ">",
                       std::string("Ray/triangle test (default ") +
                           osgrt::intersectionMethodName(defaults.method) + ")");
        supportsOption("accel=<" + osgrt::joinedNames(osgrt::allAccelerationStructures(), "|") +
                           ">",
                       std::string("Closest-hit search: the two-level BVH, or every drawable "
                                   "whose bounding sphere the ray reaches (default ") +
                           osgrt::accelerationStructureName(defaults.accel) + ")");
        supportsOption("reflect=<NAME_GLOB:COEF>", "Make nodes and drawables whose name matches "
                                                   "the glob reflective with COEF in [0,1] "
                                                   "(repeatable)");
        supportsOption("floor=<COEF[:" + osgrt::joinedNames(osgrt::allFloorPatterns(), "|") +
                           "]|off>",
                       "Add a ground plane reflecting with COEF in [0,1] under the model's "
                       "bounding box, checker-textured unless :plain (default off)");
        supportsOption("stats", "Print the packed scene's sizes");
        supportsOption("lod=<" + osgrt::joinedNames(osgrt::allTextureLods(), "|") + ">",
                       std::string("Texture level of detail of reflected rays: level 0 only, or "
                                   "ray cones over the mipmap levels (default ") +
                           osgrt::textureLodName(defaults.lod) + ")");
        supportsOption("debug=<" + osgrt::joinedNames(osgrt::allDebugOutputs(), "|") + ">",
                       std::string("Pass 2 writes, unblended, per mirror pixel its first "
                                   "reflection ray's hit (drawable, triangle, t), origin or "
                                   "direction instead of the reflection; alpha is minus the rays "
                                   "traced (default ") +
                           osgrt::debugOutputName(defaults.debug) + ")");
    }

    const char* className() const override { return "raytrace pseudo-loader"; }

    ReadResult readObject(const std::string& fileName, const Options* options) const override
    {
        return readNode(fileName, options);
    }

    ReadResult readNode(const std::string& fileName, const Options* options) const override
    {
        if (!acceptsExtension(osgDB::getLowerCaseFileExtension(fileName)))
            return ReadResult::FILE_NOT_HANDLED;

        std::string modelFile;
        std::string parameters;
        osgrt::splitFileNameParameters(osgDB::getNameLessExtension(fileName), modelFile,
                                       parameters);
        if (modelFile.empty())
            return failure(fileName, LoaderStage::Load, "no model file name before .raytrace");

        // File-name parameters first, then the reader options: the latter win.
        osgrt::RaytraceOptions settings;
        std::string error;
        const std::string optionString = options ? options->getOptionString() : std::string();
        if (!osgrt::applyRaytraceOptions(parameters + " " + optionString, settings, error))
            return failure(modelFile, LoaderStage::Options, error);
        // What the options came to, in the spelling osgrt-reference and osgrt-bench print too
        // (raytrace.option_strings_parse_alike compares them).
        osgrt::infoLoader(modelFile, LoaderStage::Options,
                          osgrt::describeRaytraceOptions(settings));

        const auto loadStart = std::chrono::steady_clock::now();
        osg::ref_ptr<osg::Node> model = osgDB::readRefNodeFile(modelFile, options);
        const std::chrono::duration<double, std::milli> loadTime =
            std::chrono::steady_clock::now() - loadStart;
        if (!model)
        {
            if (osgDB::findDataFile(modelFile, options).empty())
                return failure(modelFile, LoaderStage::Load, "cannot find the model file");
            return failure(modelFile, LoaderStage::Load,
                           "the model file loads nothing (no plugin reads it, or it is malformed)");
        }

        // floor= goes in before stage 1, so that the floor is part of the scene as any drawable
        // of the model's is (osgrt-reference adds the same one).
        if (settings.floor.present)
        {
            osg::ref_ptr<osg::Group> withFloor =
                osgrt::addGroundPlane(*model, settings.floor, error);
            if (withFloor)
                model = withFloor;
            else
                warn(modelFile, LoaderStage::Load, error);
        }

        osgrt::CollectOptions collectOptions;
        collectOptions.reflectRules = settings.reflectRules;
        const osgrt::CollectedScene collected = osgrt::collectScene(*model, collectOptions);
        reportCollection(modelFile, collected);
        if (collected.stats.trianglesAccepted == 0)
        {
            notice(modelFile, LoaderStage::Collect,
                   "no triangles to raytrace (" + collected.summary() +
                       "); returning the model unchanged");
            return model;
        }
        if (collected.reflectiveDrawableCount() == 0)
        {
            notice(modelFile, LoaderStage::Collect,
                   std::string("no reflective object (mark nodes with ReflectionCoefficient user "
                               "data or use reflect=NAME_GLOB:COEF); returning the model ") +
                       (settings.floor.present ? "on its floor, not raytraced" : "unchanged"));
            return model;
        }

        // No context exists yet: only the limits of GLSL and osg::Image apply here; pass 2 checks
        // the context's GL_MAX_TEXTURE_BUFFER_SIZE at its first cull (ContextSupportCallback).
        osgrt::PackedScene packed;
        const osgrt::TriangleLayout triangleLayout = osgrt::triangleLayoutFor(
            osgrt::readsPrecomputedRows(settings.method),
            osgrt::isDisabled(settings, osgrt::TracerSpeedUp::SharedVertices));
        if (!osgrt::packScene(collected, GLint(INT_MAX), packed, error, triangleLayout))
            return unchanged(model, modelFile, LoaderStage::Pack, error);
        for (const std::string& warning : packed.warnings)
            warn(modelFile, LoaderStage::Pack, warning);
        if (settings.stats) reportStats(modelFile, loadTime.count(), packed.stats);
        if (settings.accel == osgrt::AccelerationStructure::Bvh && !packed.bvhFitsStack())
        {
            warn(modelFile, LoaderStage::Pack,
                 "the BVH is " + std::to_string(packed.bvhTraversalDepth) +
                     " levels deep (top level plus deepest geometry), more than the shader's "
                     "traversal stack of " +
                     std::to_string(osgrt::layout::bvhStackSize) + "; using accel=spheres");
            settings.accel = osgrt::AccelerationStructure::Spheres;
        }

        osg::ref_ptr<osg::Program> program = osgrt::createRaytraceProgram(error);
        if (!program) return unchanged(model, modelFile, LoaderStage::Graph, error);

        osgrt::RaytraceGraph graph =
            osgrt::buildRaytraceGraph(*model, collected, packed, *program, settings, modelFile);
        graph.root->addEventCallback(
            new osgrt::RaytraceKeyHandler(graph.controls.get(), modelFile));
        osgrt::infoLoader(modelFile, LoaderStage::Graph,
                          graph.controls->describe() + ", " +
                              std::to_string(collected.reflectiveDrawableCount()) +
                              " reflective of " + std::to_string(collected.drawables.size()) +
                              " drawables");
        return graph.root.get();
    }

private:
    static void warn(const std::string& file, LoaderStage stage, const std::string& cause)
    {
        osgrt::warnLoader(file, stage, cause);
    }

    static void notice(const std::string& file, LoaderStage stage, const std::string& cause)
    {
        osgrt::noticeLoader(file, stage, cause);
    }

    /// Errors are printed as warnings too: osgviewer shows only "No data loaded" otherwise.
    static ReadResult failure(const std::string& file, LoaderStage stage, const std::string& cause)
    {
        warn(file, stage, cause);
        return ReadResult(osgrt::loaderMessage(file, stage, cause));
    }

    /// The stats option: the model's load time, then each line of PackStats::report() as a
    /// notice of its own, so every line names the file like any other message.
    static void reportStats(const std::string& file, double loadMilliseconds,
                            const osgrt::PackStats& stats)
    {
        std::ostringstream time;
        time << "model loaded in " << loadMilliseconds << " ms";
        notice(file, LoaderStage::Load, time.str());
        std::istringstream report(stats.report());
        for (std::string line; std::getline(report, line);)
        {
            const std::size_t text = line.find_first_not_of(' ');
            if (text != std::string::npos) notice(file, LoaderStage::Pack, line.substr(text));
        }
    }

    /// A model that loaded but cannot be raytraced is still the user's model: show it.
    static ReadResult unchanged(osg::Node* model, const std::string& file, LoaderStage stage,
                                const std::string& cause)
    {
        warn(file, stage, cause + "; returning the model unchanged");
        return model;
    }

    /// The collector's warnings, notices (its own, and for geometry it repaired or dropped) and
    /// details.
    static void reportCollection(const std::string& file, const osgrt::CollectedScene& collected)
    {
        for (const std::string& warning : collected.warnings)
            warn(file, LoaderStage::Collect, warning);
        for (const std::string& fact : collected.notices)
            notice(file, LoaderStage::Collect, fact);
        for (const std::string& detail : collected.details)
            osgrt::infoLoader(file, LoaderStage::Collect, detail);
        osgrt::infoLoader(file, LoaderStage::Collect, collected.summary());
        const osgrt::CollectStats& stats = collected.stats;
        if (stats.trianglesDroppedNonFinite + stats.trianglesDroppedDegenerate +
                stats.trianglesDroppedBadIndex + stats.vertexRunsClipped >
            0)
        {
            std::string clipped;
            if (stats.vertexRunsClipped > 0)
                clipped = ", and clipped " + std::to_string(stats.vertexRunsClipped) +
                          " vertex runs to the vertex array";
            notice(file, LoaderStage::Collect,
                   "dropped " + std::to_string(stats.trianglesDroppedNonFinite) + " non-finite, " +
                       std::to_string(stats.trianglesDroppedDegenerate) + " degenerate and " +
                       std::to_string(stats.trianglesDroppedBadIndex) +
                       " out-of-range triangles from the raytraced scene" + clipped);
        }
        if (stats.drawablesWithGeneratedNormals > 0)
            notice(file, LoaderStage::Collect,
                   std::to_string(stats.drawablesWithGeneratedNormals) +
                       " drawable(s) without normals: normals generated from the triangles");
    }
};

} // namespace

REGISTER_OSGPLUGIN(raytrace, ReaderWriterRaytrace)
