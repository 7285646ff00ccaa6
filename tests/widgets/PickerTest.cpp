// CPU picking: nearest triangle wins across instances and transforms; the box prefilter never
// loses a hit; ScreenProjection's rays go through the pixels points project to.
#include "Picker.h"
#include "Aabb.h"
#include "ScreenProjection.h"
#include "TestScenes.h"
#include "bvh/SceneBvh.h"
#include "document/DefaultScene.h"
#include "document/MeshShapes.h"
#include "document/RenderSceneBuilder.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

using namespace lucent;

namespace {
Transform at(glm::vec3 t, glm::vec3 s = glm::vec3(1.0f))
{
    Transform x;
    x.translation = t;
    x.scale = s;
    return x;
}
} // namespace

class PickerTest : public QObject
{
    Q_OBJECT
private slots:
    void nearestInstanceWins()
    {
        Scene s;
        Mesh m;
        m.primitives.push_back(shapes::box({1, 1, 1}));
        s.meshes.push_back(m);
        const NodeId far = test::addNode(s, "far", kNoNode, at({0, 0, -10}), 0);
        const NodeId nearer = test::addNode(s, "near", kNoNode, at({0, 0, -5}), 0);
        const NodeId aside = test::addNode(s, "aside", kNoNode, at({3, 0, -5}), 0);
        RenderScene rs = RenderSceneBuilder::build(s);

        PickHit hit = Picker::pick(rs, Ray{{0, 0, 0}, {0, 0, -1}});
        QCOMPARE(hit.node, nearer);
        QVERIFY(std::abs(hit.distance - 4.5f) < 1e-4f); // front face of the box at z = -4.5

        hit = Picker::pick(rs, Ray{{3, 0, 0}, {0, 0, -1}});
        QCOMPARE(hit.node, aside);
        hit = Picker::pick(rs, Ray{{0, 0, -20}, {0, 0, 1}}); // from behind: two-sided
        QCOMPARE(hit.node, far);
        hit = Picker::pick(rs, Ray{{0, 5, 0}, {0, 0, -1}});
        QVERIFY(!hit.hit());
    }

    void bvhPickAgreesWithTestingEveryTriangle()
    {
        // The editor picks through the scene BVH; this loop is the reference: the same node at
        // the same distance for rays from all around the default scene (walls, boxes, rotated
        // and scaled nodes) and from inside it.
        const Scene s = makeDefaultScene();
        const RenderScene rs = RenderSceneBuilder::build(s);
        SceneBvh bvh(SceneBvhOptions{BvhQuality::Medium});
        bvh.build(rs);
        const Aabb box = Aabb::ofScene(rs);
        std::uint32_t seed = 12345;
        auto next = [&] {
            seed = seed * 1664525u + 1013904223u;
            return float(seed >> 8) / float(1u << 24);
        };
        int hits = 0;
        for (int i = 0; i < 3000; ++i) {
            const glm::vec3 from = box.center() + (glm::vec3(next(), next(), next()) * 2.0f - 1.0f) * box.radius() * 1.5f;
            const glm::vec3 to = box.center() + (glm::vec3(next(), next(), next()) * 2.0f - 1.0f) * box.radius() * 0.5f;
            const Ray ray{from, glm::normalize(to - from)};
            const PickHit slow = Picker::pick(rs, ray), fast = Picker::pick(bvh, rs, ray);
            QCOMPARE(fast.hit(), slow.hit());
            if (!slow.hit())
                continue;
            ++hits;
            QVERIFY(std::abs(fast.distance - slow.distance) <= 1e-4f * std::max(1.0f, slow.distance));
            // Coplanar faces of two nodes (a box standing on the floor) tie up to rounding.
            if (std::abs(fast.distance - slow.distance) > 1e-5f * std::max(1.0f, slow.distance))
                QCOMPARE(fast.node, slow.node);
        }
        QVERIFY(hits > 1000);
    }

    void scaledAndChildInstances()
    {
        Scene s;
        Mesh m;
        m.primitives.push_back(shapes::box({1, 1, 1}));
        s.meshes.push_back(m);
        const NodeId parent = test::addNode(s, "parent", kNoNode, at({0, 0, -10}, {4, 4, 4}));
        const NodeId child = test::addNode(s, "child", parent, at({0.5f, 0, 0}), 0);
        RenderScene rs = RenderSceneBuilder::build(s);
        // World: box centred at x = 2, 4 units wide, so x = 3.9 still hits and 4.1 misses.
        QCOMPARE(Picker::pick(rs, Ray{{3.9f, 0, 0}, {0, 0, -1}}).node, child);
        QVERIFY(!Picker::pick(rs, Ray{{4.1f, 0, 0}, {0, 0, -1}}).hit());
        QVERIFY(std::abs(Picker::pick(rs, Ray{{2, 0, 0}, {0, 0, -1}}).distance - 8.0f) < 1e-3f);

        Aabb box = Aabb::ofNodes(rs, {child});
        QVERIFY(box.valid());
        QVERIFY(glm::length(box.center() - glm::vec3(2, 0, -10)) < 1e-4f);
        QVERIFY(!Aabb::ofNodes(rs, {parent}).valid()); // the parent has no geometry itself
    }

    void screenRaysGoThroughProjectedPoints()
    {
        const glm::mat4 view =
            glm::lookAt(glm::vec3(2, 3, 6), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
        for (const glm::mat4& proj : {glm::infinitePerspective(0.8f, 1.5f, 0.05f),
                                      glm::perspective(0.8f, 1.5f, 0.05f, 100.0f)}) {
            ScreenProjection sp(view, proj, QSizeF(900, 600));
            const glm::vec3 point(0.7f, -0.3f, 1.1f);
            QPointF px;
            QVERIFY(sp.project(point, &px));
            Ray r = sp.ray(px);
            // Distance from the point to the ray.
            glm::vec3 toPoint = point - r.origin;
            glm::vec3 offAxis = toPoint - r.direction * glm::dot(toPoint, r.direction);
            QVERIFY2(glm::length(offAxis) < 1e-3f,
                     qPrintable(QString::number(glm::length(offAxis))));
            // One pixel at this depth is as wide as worldPerPixel says.
            QPointF px2;
            glm::mat4 world = glm::inverse(view);
            sp.project(point + glm::vec3(world[0]) * sp.worldPerPixel(point) * 10.0f, &px2);
            QVERIFY(std::abs(QLineF(px, px2).length() - 10.0) < 0.05);
        }
    }
};

QTEST_GUILESS_MAIN(PickerTest)
#include "PickerTest.moc"
