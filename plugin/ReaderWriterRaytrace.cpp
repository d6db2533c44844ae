// osgdb_raytrace: the pseudo-loader `model.osgt.raytrace` (or `model.osgt.depth=2.raytrace`)
// that loads a model and returns it with raytraced mirror reflections, in the manner of OSG's
// rot/trans/scale pseudo-loaders. The pipeline: collect (stage 1) -> pack (stage 2) -> the
// two-pass graph (stage 3) with pass 2's shaders and the runtime keys.

#include "collect/SceneCollector.h"
#include "graph/RaytraceGraph.h"
#include "graph/RaytraceProgram.h"
#include "keys/RaytraceKeyHandler.h"
#include "options/FileNameParameters.h"
#include "options/RaytraceOptions.h"
#include "pack/ScenePacker.h"

#include <osg/Notify>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/Registry>

namespace
{

/// Packing happens at load time, before any context exists, so the real
/// GL_MAX_TEXTURE_BUFFER_SIZE is not known yet. 2^27 texels is what Mesa and current desktop
/// drivers report; GL only guarantees 65536 (pack/TextureBufferLimit.h), which would refuse any
/// model over ~21800 triangles.
constexpr GLint assumedMaxTextureBufferTexels = 1 << 27;

class ReaderWriterRaytrace : public osgDB::ReaderWriter
{
public:
    ReaderWriterRaytrace()
    {
        supportsExtension("raytrace", "Raytraced mirror reflections pseudo-loader "
                                      "(model.osgt.raytrace, model.osgt.depth=2.raytrace)");
        supportsOption("depth=<0..8>", "Reflection bounces (default 4; 0 shows none)");
        supportsOption("mode=<fixed-reflective|fixed-all|shader-reflective|shader-all>",
                       "Lighting by the fixed pipeline or the shader, shader on reflective "
                       "objects or on all (default fixed-reflective)");
        supportsOption("method=<barycentric|geometric|moller-trumbore|watertight|baldwin-weber>",
                       "Ray/triangle test (default watertight)");
        supportsOption("reflect=<NAME_GLOB:COEF>", "Make nodes and drawables whose name matches "
                                                   "the glob reflective with COEF in [0,1] "
                                                   "(repeatable)");
        supportsOption("stats", "Print the packed scene's sizes");
        supportsOption("debug=<off|first-hit|reflection-origin|reflection-direction>",
                       "Pass 2 writes, unblended, per mirror pixel its first reflection ray's "
                       "hit (drawable, triangle, t), origin or direction instead of the "
                       "reflection; alpha is minus the rays traced (default off)");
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
        if (modelFile.empty()) return failure("raytrace: no model file name in '" + fileName + "'");

        // File-name parameters first, then the reader options: the latter win.
        osgrt::RaytraceOptions settings;
        std::string error;
        const std::string optionString = options ? options->getOptionString() : std::string();
        if (!osgrt::applyRaytraceOptions(parameters + " " + optionString, settings, error))
            return failure(error);

        osg::ref_ptr<osg::Node> model = osgDB::readRefNodeFile(modelFile, options);
        if (!model)
        {
            if (osgDB::findDataFile(modelFile, options).empty())
                return failure("raytrace: cannot find the model file '" + modelFile + "'");
            return failure("raytrace: the model file '" + modelFile + "' loads nothing");
        }

        osgrt::CollectOptions collectOptions;
        collectOptions.reflectRules = settings.reflectRules;
        const osgrt::CollectedScene collected = osgrt::collectScene(*model, collectOptions);
        const osgrt::CollectStats& stats = collected.stats;
        if (stats.trianglesDroppedNonFinite + stats.trianglesDroppedDegenerate +
                stats.trianglesDroppedBadIndex >
            0)
        {
            // The collector's summary with these counts is OSG_INFO; bad geometry deserves a
            // notice that names the file.
            OSG_NOTICE << "raytrace: '" << modelFile << "': dropped "
                       << stats.trianglesDroppedNonFinite << " non-finite, "
                       << stats.trianglesDroppedDegenerate << " degenerate and "
                       << stats.trianglesDroppedBadIndex
                       << " out-of-range triangles from the raytraced scene" << std::endl;
        }
        if (collected.reflectiveDrawableCount() == 0)
        {
            OSG_NOTICE << "raytrace: no reflective object in '" << modelFile
                       << "' (mark nodes with ReflectionCoefficient user data or use "
                          "reflect=NAME_GLOB:COEF); returning the model unchanged"
                       << std::endl;
            return model;
        }

        osgrt::PackedScene packed;
        const osgrt::TriangleLayout triangleLayout = osgrt::readsPrecomputedRows(settings.method)
                                                         ? osgrt::TriangleLayout::BaldwinWeberRows
                                                         : osgrt::TriangleLayout::Vertices;
        if (!osgrt::packScene(collected, assumedMaxTextureBufferTexels, packed, error,
                              triangleLayout))
            return failure("raytrace: " + error);
        if (settings.stats) OSG_NOTICE << packed.stats.report() << std::endl;

        osg::ref_ptr<osg::Program> program = osgrt::createRaytraceProgram(error);
        if (!program) return failure("raytrace: " + error);

        osgrt::RaytraceGraph graph =
            osgrt::buildRaytraceGraph(*model, collected, packed, *program, settings);
        graph.root->addEventCallback(new osgrt::RaytraceKeyHandler(graph.controls.get()));
        OSG_INFO << graph.controls->describe() << ", " << collected.reflectiveDrawableCount()
                 << " reflective of " << collected.drawables.size() << " drawables" << std::endl;
        return graph.root.get();
    }

private:
    /// Errors are printed as warnings too: osgviewer shows only "No data loaded" otherwise.
    static ReadResult failure(const std::string& message)
    {
        OSG_WARN << message << std::endl;
        return ReadResult(message);
    }
};

} // namespace

REGISTER_OSGPLUGIN(raytrace, ReaderWriterRaytrace)
