// Drawables with identical material records (MaterialValues, TexEnv mode and colour) share one
// record; any difference, down to one bit of shininess, the colour mode or the TexEnv mode,
// gives a record of its own; stats count the merges.

#include "CollectTestSupport.h"
#include "PackTestScene.h"
#include "SceneLayoutDecoder.h"

#include <pack/ScenePacker.h>

#include <cmath>

int main()
{
    // The mixed scene: A (floor, crate, crate2), B (mirror), C (painted), A + DECAL (decal).
    {
        osgrt::PackedScene packed;
        std::string error;
        if (osgrt::packScene(osgrt_test::makeMixedScene(), 1 << 20, packed, error))
        {
            CHECK_EQ(packed.materialCount, 4);
            CHECK_EQ(packed.stats.materials, 4u);
            CHECK_EQ(packed.stats.materialsMerged, 2u);
            const osgrt_test::SceneLayoutDecoder decoder(packed);
            const int floor = decoder.drawable(0).materialIndex;
            CHECK_EQ(decoder.drawable(2).materialIndex, floor);
            CHECK_EQ(decoder.drawable(5).materialIndex, floor);
            CHECK(decoder.drawable(1).materialIndex != floor);
            CHECK(decoder.drawable(3).materialIndex != floor);
            CHECK(decoder.drawable(4).materialIndex != floor);
            CHECK_EQ(packed.drawableMaterial[2], floor);
        }
        else
            FAIL("packScene failed: " + error);
    }

    // Eight copies of one drawable, some changed in one field each.
    {
        osgrt::CollectedScene scene = osgrt_test::makeMixedScene();
        const osgrt::CollectedDrawable floor = scene.drawables[0];
        scene.drawables.assign(8, floor);
        scene.drawables[1].material.shininess =
            std::nextafter(floor.material.shininess, 1.0f); // one bit
        scene.drawables[2].material.colorMode = osg::Material::DIFFUSE;
        scene.drawables[3].texEnvMode = osg::TexEnv::REPLACE;
        scene.drawables[4].texEnvColor.a() = 0.5f;
        scene.drawables[5].material.emission.g() = 0.25f;
        // 6 and 7 stay identical to 0.
        osgrt::PackedScene packed;
        std::string error;
        if (osgrt::packScene(scene, 1 << 20, packed, error))
        {
            CHECK_EQ(packed.materialCount, 6);
            CHECK_EQ(packed.stats.materialsMerged, 2u);
            const osgrt_test::SceneLayoutDecoder decoder(packed);
            CHECK_EQ(decoder.drawable(6).materialIndex, decoder.drawable(0).materialIndex);
            CHECK_EQ(decoder.drawable(7).materialIndex, decoder.drawable(0).materialIndex);
            for (int a = 0; a < 6; ++a)
                for (int b = a + 1; b < 6; ++b)
                    CHECK(decoder.drawable(a).materialIndex != decoder.drawable(b).materialIndex);
            CHECK_EQ(decoder.material(decoder.drawable(3).materialIndex).texEnvMode, GL_REPLACE);
            CHECK_EQ(decoder.material(decoder.drawable(2).materialIndex).colorMode, GL_DIFFUSE);
            CHECK_EQ(decoder.material(decoder.drawable(0).materialIndex).colorMode, 0);
        }
        else
            FAIL("packScene failed: " + error);
    }
    return osgrt_test::finishChecks("identical_materials_stored_once");
}
