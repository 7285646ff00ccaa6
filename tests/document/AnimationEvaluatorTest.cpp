// Animation sampling against hand-computed values for STEP, LINEAR, slerp and CUBICSPLINE, and
// a real file's animation moving its joints.
#include "document/AnimationEvaluator.h"
#include "io/GltfImporter.h"

#include <QFileInfo>
#include <QTest>

#include <glm/gtc/quaternion.hpp>

using namespace lucent;

namespace {
AnimationSampler sampler(Interpolation i, std::vector<float> times, std::vector<float> values, int components)
{
    AnimationSampler s;
    s.interpolation = i;
    s.times = std::move(times);
    s.values = std::move(values);
    s.components = components;
    return s;
}
bool near(float a, float b, float eps = 1e-5f) { return std::abs(a - b) < eps; }
} // namespace

class AnimationEvaluatorTest : public QObject
{
    Q_OBJECT
private slots:
    void stepHoldsTheEarlierKey()
    {
        AnimationSampler s = sampler(Interpolation::Step, {0, 1, 2}, {0, 0, 0, 1, 2, 3, 4, 5, 6}, 3);
        QCOMPARE(AnimationEvaluator::sample(s, 0.99f, AnimationPath::Translation), (std::vector<float>{0, 0, 0}));
        QCOMPARE(AnimationEvaluator::sample(s, 1.5f, AnimationPath::Translation), (std::vector<float>{1, 2, 3}));
        // Clamped outside the key range.
        QCOMPARE(AnimationEvaluator::sample(s, -5.0f, AnimationPath::Translation), (std::vector<float>{0, 0, 0}));
        QCOMPARE(AnimationEvaluator::sample(s, 9.0f, AnimationPath::Translation), (std::vector<float>{4, 5, 6}));
    }

    void linearInterpolatesAndSlerps()
    {
        AnimationSampler t = sampler(Interpolation::Linear, {1, 3}, {0, 0, 0, 4, -2, 8}, 3);
        std::vector<float> v = AnimationEvaluator::sample(t, 1.5f, AnimationPath::Translation);
        QVERIFY(near(v[0], 1.0f) && near(v[1], -0.5f) && near(v[2], 2.0f));
        // 0 to 90 degrees about Y: halfway is 45 degrees, on the arc (not a normalized lerp).
        glm::quat a(1, 0, 0, 0), b = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
        AnimationSampler r = sampler(Interpolation::Linear, {0, 1}, {a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w}, 4);
        std::vector<float> q = AnimationEvaluator::sample(r, 0.25f, AnimationPath::Rotation);
        glm::quat expected = glm::angleAxis(glm::radians(22.5f), glm::vec3(0, 1, 0));
        QVERIFY(near(q[1], expected.y) && near(q[3], expected.w));
        // The shortest path: a key stored as -q turns the short way round.
        AnimationSampler r2 = sampler(Interpolation::Linear, {0, 1}, {a.x, a.y, a.z, a.w, -b.x, -b.y, -b.z, -b.w}, 4);
        std::vector<float> q2 = AnimationEvaluator::sample(r2, 0.25f, AnimationPath::Rotation);
        QVERIFY(near(std::abs(q2[1]), expected.y) && near(std::abs(q2[3]), expected.w));
    }

    void cubicSplineUsesTangents()
    {
        // One component; keys at t=0 (value 0, out-tangent 2) and t=2 (in-tangent -1, value 1).
        // p(u) = h00*0 + h10*dt*2 + h01*1 + h11*dt*(-1) with dt = 2.
        AnimationSampler s = sampler(Interpolation::CubicSpline, {0, 2}, {9, 0, 2, -1, 1, 9}, 1);
        for (float t : {0.5f, 1.0f, 1.5f}) {
            float u = t / 2.0f, u2 = u * u, u3 = u2 * u;
            float expected = (u3 - 2 * u2 + u) * 2 * 2 + (-2 * u3 + 3 * u2) * 1 + (u3 - u2) * 2 * -1;
            QVERIFY(near(AnimationEvaluator::sample(s, t, AnimationPath::Scale)[0], expected));
        }
        // Keys themselves are hit exactly, tangents ignored there.
        QVERIFY(near(AnimationEvaluator::sample(s, 0.0f, AnimationPath::Scale)[0], 0.0f));
        QVERIFY(near(AnimationEvaluator::sample(s, 2.0f, AnimationPath::Scale)[0], 1.0f));
    }

    void weightsSampleEveryTarget()
    {
        AnimationSampler s = sampler(Interpolation::Linear, {0, 1}, {0, 1, 1, 0}, 2);
        std::vector<float> w = AnimationEvaluator::sample(s, 0.25f, AnimationPath::Weights);
        QCOMPARE(w.size(), std::size_t(2));
        QVERIFY(near(w[0], 0.25f) && near(w[1], 0.75f));
    }

    void foxAnimationMovesJoints()
    {
        QString f = QStringLiteral(LUCENT_SCENES_DIR "/fox/Fox.glb");
        if (!QFileInfo::exists(f))
            QSKIP("fox not present");
        ImportResult r = GltfImporter::load(f.toStdString());
        QVERIFY(r.ok);
        QCOMPARE(r.scene.animations.size(), std::size_t(3));
        QCOMPARE(r.scene.skins.size(), std::size_t(1));
        QCOMPARE(r.scene.skins[0].joints.size(), r.scene.skins[0].inverseBindMatrices.size());
        const Animation& walk = r.scene.animations[1];
        QVERIFY(walk.duration() > 0.1f);
        Pose a = AnimationEvaluator::evaluate(r.scene, walk, 0.0f);
        Pose b = AnimationEvaluator::evaluate(r.scene, walk, walk.duration() * 0.5f);
        QVERIFY(!a.transforms.empty());
        int moved = 0;
        for (const auto& [id, t] : a.transforms)
            moved += !(t == b.transforms.at(id));
        QVERIFY2(moved > 3, "the walk moves no joints halfway through");
    }
};

QTEST_GUILESS_MAIN(AnimationEvaluatorTest)
#include "AnimationEvaluatorTest.moc"
