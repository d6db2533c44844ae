#include "pack/LayoutGlslConstants.h"

#include "pack/SceneLayout.h"

#include <osg/GL>
#include <osg/Texture>

namespace osgrt
{

const std::vector<LayoutGlslConstant>& layoutGlslConstants()
{
    // Every value is a SceneLayout.h constexpr or a GL macro, never a literal: this list only
    // names them for GLSL.
    static const std::vector<LayoutGlslConstant> constants = {
        // Record and block sizes in slots.
        {"OSGRT_LIGHT_SLOTS", layout::lightSlots, false},
        {"OSGRT_MATERIAL_SLOTS", layout::materialSlots, false},
        {"OSGRT_DRAWABLE_SLOTS", layout::drawableSlots, false},
        {"OSGRT_TEXTURE_SLOTS", layout::textureSlots, false},
        {"OSGRT_TEXTURE_LEVEL_SLOTS", layout::textureLevelSlots, false},
        {"OSGRT_SLOTS_PER_TRIANGLE", layout::slotsPerTriangle, false},
        {"OSGRT_TEXCOORDS_PER_SLOT", layout::texCoordsPerSlot, false},
        {"OSGRT_BALDWIN_WEBER_SLOTS_PER_TRIANGLE", layout::baldwinWeberSlotsPerTriangle, false},
        {"OSGRT_TRIANGLE_LAYOUT_VERTICES", layout::triangleLayout::vertices, false},
        {"OSGRT_TRIANGLE_LAYOUT_BALDWIN_WEBER", layout::triangleLayout::baldwinWeberRows, false},
        {"OSGRT_TRIANGLE_LAYOUT_SHARED_VERTICES", layout::triangleLayout::sharedVertices, false},
        {"OSGRT_SHARED_VERTEX_SLOTS_PER_TRIANGLE", layout::sharedVertexSlotsPerTriangle, false},
        {"OSGRT_SHARED_VERTEX_SLOTS_PER_VERTEX", layout::sharedVertexSlotsPerVertex, false},
        {"OSGRT_OCTAHEDRAL_NORMAL_SCALE", layout::octahedralNormalScale, false},
        {"OSGRT_OCTAHEDRAL_ZERO_NORMAL", layout::octahedralZeroNormal, false},
        {"OSGRT_BVH_NODE_SLOTS", layout::bvhNodeSlots, false},
        {"OSGRT_INSTANCE_SLOTS", layout::instanceSlots, false},
        {"OSGRT_BVH_STACK_SIZE", layout::bvhStackSize, false},
        {"OSGRT_BVH_STACK_COUNT_BITS", layout::bvhStackCountBits, false},

        // Field slots within a record: OSGRT_<KIND>_<FIELD> is layout::<kind>::<field>.
        {"OSGRT_LIGHT_POSITION", layout::light::position, false},
        {"OSGRT_LIGHT_AMBIENT", layout::light::ambient, false},
        {"OSGRT_LIGHT_DIFFUSE", layout::light::diffuse, false},
        {"OSGRT_LIGHT_SPECULAR", layout::light::specular, false},
        {"OSGRT_LIGHT_SPOT_DIRECTION_EXPONENT", layout::light::spotDirectionExponent, false},
        {"OSGRT_LIGHT_ATTENUATION_CUTOFF", layout::light::attenuationCutoff, false},
        {"OSGRT_LIGHT_FLAGS_NUMBER", layout::light::flagsNumber, false},
        {"OSGRT_MATERIAL_AMBIENT", layout::material::ambient, false},
        {"OSGRT_MATERIAL_DIFFUSE", layout::material::diffuse, false},
        {"OSGRT_MATERIAL_SPECULAR", layout::material::specular, false},
        {"OSGRT_MATERIAL_EMISSION", layout::material::emission, false},
        {"OSGRT_MATERIAL_TEX_ENV_COLOR", layout::material::texEnvColor, false},
        {"OSGRT_MATERIAL_SHININESS_MODES", layout::material::shininessModes, false},
        {"OSGRT_DRAWABLE_RANGES", layout::drawable::ranges, false},
        {"OSGRT_DRAWABLE_ATTRIBUTES", layout::drawable::attributes, false},
        {"OSGRT_DRAWABLE_BOUND", layout::drawable::bound, false},
        {"OSGRT_DRAWABLE_LIGHT_MODEL_AMBIENT", layout::drawable::lightModelAmbient, false},
        {"OSGRT_TEXTURE_EXTENT", layout::texture::extent, false},
        {"OSGRT_TEXTURE_WRAP", layout::texture::wrap, false},
        {"OSGRT_TEXTURE_BORDER_COLOR", layout::texture::borderColor, false},
        {"OSGRT_TEXTURE_LEVELS", layout::texture::levels, false},
        {"OSGRT_TEXTURE_LEVEL_EXTENT", layout::textureLevel::extent, false},
        {"OSGRT_INSTANCE_TO_WORLD", layout::instance::toWorld, false},
        {"OSGRT_INSTANCE_TO_STORED", layout::instance::toStored, false},
        {"OSGRT_INSTANCE_SPHERE", layout::instance::sphere, false},
        {"OSGRT_INSTANCE_LINKS", layout::instance::links, false},

        // Flag bits of the records' int flags fields.
        {"OSGRT_LIGHT_FLAG_EYE_RELATIVE", layout::light::flagEyeRelative, false},
        {"OSGRT_DRAWABLE_FLAG_LIGHTING", layout::drawable::flagLighting, false},
        {"OSGRT_DRAWABLE_FLAG_TWO_SIDED", layout::drawable::flagTwoSided, false},
        {"OSGRT_DRAWABLE_FLAG_NORMALS_GENERATED", layout::drawable::flagNormalsGenerated, false},
        {"OSGRT_DRAWABLE_FLAG_TEXGEN", layout::drawable::flagTexGen, false},

        // The GL enum values the records hold: texture filters and wrap modes, colour material
        // modes, TexEnv modes.
        {"OSGRT_GL_NEAREST", GL_NEAREST, true},
        {"OSGRT_GL_LINEAR", GL_LINEAR, true},
        {"OSGRT_GL_NEAREST_MIPMAP_NEAREST", GL_NEAREST_MIPMAP_NEAREST, true},
        {"OSGRT_GL_LINEAR_MIPMAP_NEAREST", GL_LINEAR_MIPMAP_NEAREST, true},
        {"OSGRT_GL_NEAREST_MIPMAP_LINEAR", GL_NEAREST_MIPMAP_LINEAR, true},
        {"OSGRT_GL_LINEAR_MIPMAP_LINEAR", GL_LINEAR_MIPMAP_LINEAR, true},
        {"OSGRT_GL_CLAMP", GL_CLAMP, true},
        {"OSGRT_GL_REPEAT", GL_REPEAT, true},
        {"OSGRT_GL_CLAMP_TO_BORDER", GL_CLAMP_TO_BORDER, true},
        {"OSGRT_GL_CLAMP_TO_EDGE", GL_CLAMP_TO_EDGE, true},
        {"OSGRT_GL_MIRRORED_REPEAT", GL_MIRRORED_REPEAT, true},
        {"OSGRT_GL_AMBIENT", GL_AMBIENT, true},
        {"OSGRT_GL_DIFFUSE", GL_DIFFUSE, true},
        {"OSGRT_GL_SPECULAR", GL_SPECULAR, true},
        {"OSGRT_GL_EMISSION", GL_EMISSION, true},
        {"OSGRT_GL_AMBIENT_AND_DIFFUSE", GL_AMBIENT_AND_DIFFUSE, true},
        {"OSGRT_GL_MODULATE", GL_MODULATE, true},
        {"OSGRT_GL_DECAL", GL_DECAL, true},
        {"OSGRT_GL_BLEND", GL_BLEND, true},
        {"OSGRT_GL_REPLACE", GL_REPLACE, true},
        {"OSGRT_GL_ADD", GL_ADD, true},
    };
    return constants;
}

} // namespace osgrt
