// Texture coordinates are collected only for drawables whose effective unit-0 texture is on
// (the design: untextured drawables upload none); colour arrays are expanded per vertex.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Texture2D>

namespace
{

using osgrt_test::makeArray;

osg::ref_ptr<osg::Geometry> triangleWithTexCoords()
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).get());
    geometry->setTexCoordArray(
        0, makeArray<osg::Vec2Array>({{0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f}}).get());
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    return geometry;
}

osgrt::CollectedScene collect(osg::Geometry* geometry)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry);
    return osgrt::collectScene(*geode);
}

const osgrt::CollectedDrawable* only(const osgrt::CollectedScene& scene)
{
    return scene.drawables.size() == 1 ? &scene.drawables[0] : nullptr;
}

} // namespace

int main()
{
    // Untextured: the texcoord array exists but nothing is collected.
    {
        osg::ref_ptr<osg::Geometry> geometry = triangleWithTexCoords();
        const osgrt::CollectedScene scene = collect(geometry.get());
        if (const osgrt::CollectedDrawable* d = only(scene))
        {
            CHECK(!d->texture.valid());
            CHECK(d->texCoords.empty());
        }
        else
            FAIL("untextured triangle not collected");
    }

    // Textured on unit 0: texcoords follow the vertices.
    {
        osg::ref_ptr<osg::Geometry> geometry = triangleWithTexCoords();
        osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D;
        geometry->getOrCreateStateSet()->setTextureAttributeAndModes(0, texture.get());
        const osgrt::CollectedScene scene = collect(geometry.get());
        if (const osgrt::CollectedDrawable* d = only(scene))
        {
            CHECK(d->texture.get() == texture.get());
            CHECK_EQ(d->texCoords.size(), 3u);
            if (d->texCoords.size() == 3)
            {
                CHECK_NEAR(d->texCoords[0], osg::Vec2(0, 0), 0.0);
                CHECK_NEAR(d->texCoords[1], osg::Vec2(1, 0), 0.0);
                CHECK_NEAR(d->texCoords[2], osg::Vec2(0, 1), 0.0);
            }
            CHECK_EQ(int(d->texEnvMode), int(osg::TexEnv::MODULATE));
        }
        else
            FAIL("textured triangle not collected");
    }

    // The attribute without its GL_TEXTURE_2D mode does not texture in fixed-function GL.
    {
        osg::ref_ptr<osg::Geometry> geometry = triangleWithTexCoords();
        geometry->getOrCreateStateSet()->setTextureAttribute(0, new osg::Texture2D);
        const osgrt::CollectedScene scene = collect(geometry.get());
        if (const osgrt::CollectedDrawable* d = only(scene))
        {
            CHECK(!d->texture.valid());
            CHECK(d->texCoords.empty());
        }
        else
            FAIL("attribute-only triangle not collected");
    }

    // A texture on unit 1 only leaves unit 0 untextured.
    {
        osg::ref_ptr<osg::Geometry> geometry = triangleWithTexCoords();
        geometry->getOrCreateStateSet()->setTextureAttributeAndModes(1, new osg::Texture2D);
        const osgrt::CollectedScene scene = collect(geometry.get());
        if (const osgrt::CollectedDrawable* d = only(scene))
            CHECK(!d->texture.valid());
        else
            FAIL("unit-1 triangle not collected");
    }

    // Textured but no texcoord array: GL's current texcoord (0,0) everywhere, counted.
    {
        osg::ref_ptr<osg::Geometry> geometry = triangleWithTexCoords();
        geometry->setTexCoordArray(0, nullptr);
        geometry->getOrCreateStateSet()->setTextureAttributeAndModes(0, new osg::Texture2D);
        osg::ref_ptr<osg::TexEnv> decal = new osg::TexEnv(osg::TexEnv::DECAL);
        geometry->getOrCreateStateSet()->setTextureAttribute(0, decal.get());
        const osgrt::CollectedScene scene = collect(geometry.get());
        CHECK_EQ(scene.stats.texturedWithoutTexCoords, 1u);
        if (const osgrt::CollectedDrawable* d = only(scene))
        {
            CHECK_EQ(d->texCoords.size(), 3u);
            for (const osg::Vec2& st : d->texCoords)
                CHECK_NEAR(st, osg::Vec2(0, 0), 0.0);
            CHECK_EQ(int(d->texEnvMode), int(osg::TexEnv::DECAL));
        }
        else
            FAIL("texcoord-less triangle not collected");
    }

    // No colour array: no colours (the material's diffuse is the current colour).
    {
        osg::ref_ptr<osg::Geometry> geometry = triangleWithTexCoords();
        const osgrt::CollectedScene scene = collect(geometry.get());
        if (const osgrt::CollectedDrawable* d = only(scene))
            CHECK(d->colors.empty());
        else
            FAIL("colourless triangle not collected");
    }

    // BIND_OVERALL colour expands to all three vertices.
    {
        osg::ref_ptr<osg::Geometry> geometry = triangleWithTexCoords();
        geometry->setColorArray(
            makeArray<osg::Vec4Array>({{0.25f, 0.5f, 0.75f, 1.0f}}, osg::Array::BIND_OVERALL)
                .get());
        const osgrt::CollectedScene scene = collect(geometry.get());
        if (const osgrt::CollectedDrawable* d = only(scene))
        {
            CHECK_EQ(d->colors.size(), 3u);
            for (const osg::Vec4& c : d->colors)
                CHECK_NEAR(c, osg::Vec4(0.25f, 0.5f, 0.75f, 1.0f), 0.0);
        }
        else
            FAIL("overall-colour triangle not collected");
    }

    // Per-vertex unsigned-byte colours are normalised by 1/255.
    {
        osg::ref_ptr<osg::Geometry> geometry = triangleWithTexCoords();
        geometry->setColorArray(
            makeArray<osg::Vec4ubArray>({osg::Vec4ub(255, 0, 0, 255), osg::Vec4ub(0, 255, 0, 255),
                                         osg::Vec4ub(0, 0, 51, 102)})
                .get());
        const osgrt::CollectedScene scene = collect(geometry.get());
        if (const osgrt::CollectedDrawable* d = only(scene))
        {
            CHECK_EQ(d->colors.size(), 3u);
            if (d->colors.size() == 3)
            {
                CHECK_NEAR(d->colors[0], osg::Vec4(1, 0, 0, 1), 1e-7);
                CHECK_NEAR(d->colors[1], osg::Vec4(0, 1, 0, 1), 1e-7);
                CHECK_NEAR(d->colors[2], osg::Vec4(0, 0, 0.2f, 0.4f), 1e-7);
            }
        }
        else
            FAIL("byte-colour triangle not collected");
    }

    return osgrt_test::finishChecks("texcoords_and_colors_follow_state_and_bindings");
}
