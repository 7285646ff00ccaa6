// RenderFeatures, what `lucent info --gpu` and the status bar say: every effect #9 names is
// listed, built effects follow the settings, and each optional path's state follows the GL's
// extensions (active / fallback for paths a pass uses, unused / absent for the others).
#include "RenderFeatures.h"

#include <QTest>

#include <algorithm>

using namespace lucent;
using State = RenderFeature::State;

namespace {
const RenderFeature* find(const std::vector<RenderFeature>& list, const std::string& id)
{
    auto it = std::find_if(list.begin(), list.end(), [&](const RenderFeature& f) { return f.id == id; });
    return it == list.end() ? nullptr : &*it;
}
} // namespace

class RenderFeaturesTest : public QObject
{
    Q_OBJECT
private slots:
    void everyEffectIsListedOnce()
    {
        const std::vector<RenderFeature> effects = RenderFeatures::effects(RenderSettings{}, GlCapabilities{});
        for (const char* id : {"taa", "upscaler", "bloom", "ssao", "ssr", "volumetric", "atmosphere", "oit", "hiz culling",
                               "tonemap", "frustum culling", "vxgi"}) {
            QVERIFY2(find(effects, id), id);
            QCOMPARE(std::count_if(effects.begin(), effects.end(), [&](const RenderFeature& f) { return f.id == id; }), 1);
        }
    }

    void builtEffectsFollowTheSettings()
    {
        RenderSettings s;
        const GlCapabilities caps;
        QCOMPARE(find(RenderFeatures::effects(s, caps), "bloom")->state, State::Off);
        QCOMPARE(find(RenderFeatures::effects(s, caps), "ssao")->state, State::Off);
        QCOMPARE(find(RenderFeatures::effects(s, caps), "oit")->state, State::Off);
        s.bloom = s.ssao = s.vxgi = s.taa = s.oit = true;
        s.frustumCulling = false;
        s.tonemapper = Tonemapper::Agx;
        s.exposure = 2.5f;
        const std::vector<RenderFeature> on = RenderFeatures::effects(s, caps);
        QCOMPARE(find(on, "bloom")->state, State::On);
        QCOMPARE(find(on, "ssao")->state, State::On);
        QCOMPARE(find(on, "taa")->state, State::On);
        QCOMPARE(find(on, "oit")->state, State::On);
        QCOMPARE(find(on, "vxgi")->state, State::On);
        QCOMPARE(find(on, "frustum culling")->state, State::Off);
        // Occlusion culling works through the frustum cull's table: off without it.
        s.occlusionCulling = true;
        QCOMPARE(find(RenderFeatures::effects(s, caps), "hiz culling")->state, State::Off);
        s.frustumCulling = true;
        QCOMPARE(find(RenderFeatures::effects(s, caps), "hiz culling")->state, State::On);
        QCOMPARE(find(RenderFeatures::effects(RenderSettings{}, caps), "hiz culling")->state, State::Off);
        QVERIFY(find(on, "tonemap")->detail.find("AgX") != std::string::npos);
        QVERIFY(find(on, "tonemap")->detail.find("exposure 2.5") != std::string::npos);
    }

    void optionalPathsFollowTheExtensions()
    {
        GlCapabilities none;
        for (const RenderFeature& f : RenderFeatures::optionalPaths(none))
            QVERIFY2(f.state == State::Fallback || f.state == State::Absent, f.id.c_str());
        QCOMPARE(RenderFeatures::activeSummary(none), std::string());
        GlCapabilities all;
        all.conservativeRaster = all.viewportLayerArray = all.meshShader = all.shadingRateImage = all.bindlessTexture =
            all.indirectParameters = all.shaderSubgroup = all.anisotropicFilter = true;
        const std::vector<RenderFeature> paths = RenderFeatures::optionalPaths(all);
        QCOMPARE(find(paths, "GL_NV_conservative_raster")->state, State::Active);
        QCOMPARE(find(paths, "GL_NV_mesh_shader")->state, State::Unused); // no meshlet path yet
        QCOMPARE(find(paths, "GL_ARB_indirect_parameters")->state, State::Active);
        QCOMPARE(RenderFeatures::activeSummary(all),
                 std::string("GL_NV_conservative_raster, GL_ARB_shader_viewport_layer_array, GL_ARB_indirect_parameters"));
        // VXGI says which voxelization it gets.
        QVERIFY(find(RenderFeatures::effects(RenderSettings{}, all), "vxgi")->detail.find("conservative voxelization") !=
                std::string::npos);
        QVERIFY(find(RenderFeatures::effects(RenderSettings{}, none), "vxgi")->detail.find("no conservative") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(RenderFeaturesTest)
#include "RenderFeaturesTest.moc"
