// The fly camera's collision: a sphere stops at a wall at its radius, slides along it, cannot
// tunnel through a thin wall however fast it moves, respects instance transforms and corners;
// box queries find what brute force finds.
#include "bvh/SceneBvh.h"
#include "bvh/SceneCollider.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QTest>

#include <random>

using namespace lucent;

namespace {
/// Appends a mesh of triangles (object space) and returns its index.
std::uint32_t addMesh(RenderScene& rs, const std::vector<BvhTriangle>& tris)
{
    RenderPrimitive p;
    p.firstIndex = std::uint32_t(rs.indices.size());
    p.baseVertex = std::int32_t(rs.vertices.size());
    p.boundsMin = glm::vec3(FLT_MAX);
    p.boundsMax = glm::vec3(-FLT_MAX);
    std::uint32_t v = 0;
    for (const BvhTriangle& t : tris)
        for (const glm::vec3& pos : {t.v0, t.v1, t.v2}) {
            RenderVertex vert{};
            vert.position = pos;
            rs.vertices.push_back(vert);
            rs.indices.push_back(v++);
            p.boundsMin = glm::min(p.boundsMin, pos);
            p.boundsMax = glm::max(p.boundsMax, pos);
        }
    p.indexCount = v;
    rs.primitives.push_back(p);
    rs.meshes.push_back(RenderMesh{std::uint32_t(rs.primitives.size() - 1), 1});
    return std::uint32_t(rs.meshes.size() - 1);
}

/// The square [-h, h]^2 in the plane x = 0, two triangles.
std::vector<BvhTriangle> wallX(float h)
{
    return {{{0, -h, -h}, {0, h, -h}, {0, h, h}}, {{0, -h, -h}, {0, h, h}, {0, -h, h}}};
}

/// Whether a triangle and a box intersect: the separating axis test over the box's three axes,
/// the triangle's normal and the nine edge-axis cross products.
bool triangleTouchesBox(const glm::vec3& a0, const glm::vec3& b0, const glm::vec3& c0, const glm::vec3& lo, const glm::vec3& hi)
{
    const glm::vec3 centre = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
    const glm::vec3 v[3] = {a0 - centre, b0 - centre, c0 - centre};
    const glm::vec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    auto separated = [&](const glm::vec3& axis) {
        if (glm::dot(axis, axis) < 1e-20f)
            return false;
        float mn = FLT_MAX, mx = -FLT_MAX;
        for (const glm::vec3& p : v) {
            const float d = glm::dot(p, axis);
            mn = std::min(mn, d);
            mx = std::max(mx, d);
        }
        const float r = half.x * std::abs(axis.x) + half.y * std::abs(axis.y) + half.z * std::abs(axis.z);
        return mn > r || mx < -r;
    };
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const glm::vec3& ax : axes)
        if (separated(ax))
            return false;
    if (separated(glm::cross(e[0], e[1])))
        return false;
    for (const glm::vec3& ed : e)
        for (const glm::vec3& ax : axes)
            if (separated(glm::cross(ed, ax)))
                return false;
    return true;
}

struct World
{
    RenderScene scene;
    SceneBvh bvh;
    void build() { bvh.build(scene); }
};
} // namespace

class SceneColliderTest : public QObject
{
    Q_OBJECT
private slots:
    void closestPointIsTheNearestPointOfTheTriangle()
    {
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> u(-2.0f, 2.0f);
        for (int trial = 0; trial < 300; ++trial) {
            const BvhTriangle t{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
            const glm::vec3 p(u(rng), u(rng), u(rng));
            const glm::vec3 q = closestPointOnTriangle(p, t);
            // Dense barycentric sampling can only find points as far or farther.
            float sampled = FLT_MAX;
            const int n = 60;
            for (int i = 0; i <= n; ++i)
                for (int j = 0; i + j <= n; ++j) {
                    const float a = float(i) / n, b = float(j) / n;
                    sampled = std::min(sampled, glm::distance(p, t.v0 + a * (t.v1 - t.v0) + b * (t.v2 - t.v0)));
                }
            const float got = glm::distance(p, q);
            QVERIFY2(got <= sampled + 1e-4f, qPrintable(QString("trial %1: %2 > %3").arg(trial).arg(got).arg(sampled)));
            QVERIFY(got >= sampled - 0.1f); // and it is a point near the triangle, not anywhere
        }
    }

    void stopsAtTheWallAndSlidesAlongIt()
    {
        World w;
        w.scene.instances.push_back(RenderInstance{glm::mat4(1.0f), addMesh(w.scene, wallX(10.0f)), 1});
        w.build();
        SceneCollider c(w.bvh, w.scene);
        const float r = 0.5f;
        glm::vec3 head = c.moveSphere({-2, 0, 0}, {4, 0, 0}, r);
        QVERIFY2(std::abs(head.x + r) < 1e-3f && std::abs(head.y) < 1e-5f, qPrintable(QString::number(head.x)));
        // Diagonal: the part into the wall goes, the part along it stays.
        glm::vec3 slide = c.moveSphere({-2, 0, 0}, {4, 3, -1}, r);
        QVERIFY(std::abs(slide.x + r) < 1e-3f);
        QVERIFY(std::abs(slide.y - 3.0f) < 1e-3f && std::abs(slide.z + 1.0f) < 1e-3f);
        // Away from the wall: nothing in the way.
        QVERIFY(glm::distance(c.moveSphere({-2, 0, 0}, {-3, 1, 0}, r), glm::vec3(-5, 1, 0)) < 1e-5f);
        QVERIFY(!c.overlapsSphere({-0.6f, 0, 0}, r));
        QVERIFY(c.overlapsSphere({-0.4f, 0, 0}, r));
    }

    void slidingAlongASplitFaceDoesNotDrift()
    {
        // A quad is two triangles: pressed against it while moving along it for many frames,
        // the sphere keeps its height (pushes come straight out of the face, not off the
        // diagonal edge).
        World w;
        w.scene.instances.push_back(RenderInstance{glm::mat4(1.0f), addMesh(w.scene, wallX(10.0f)), 1});
        w.build();
        SceneCollider c(w.bvh, w.scene);
        glm::vec3 p(-1, 0.3f, 4);
        for (int frame = 0; frame < 300; ++frame)
            p = c.moveSphere(p, {0.02f, 0.0f, -0.025f}, 0.1f);
        QVERIFY2(std::abs(p.y - 0.3f) < 1e-5f, qPrintable(QString::number(p.y)));
        QVERIFY(std::abs(p.x + 0.1f) < 1e-3f);
        QVERIFY(std::abs(p.z - (4.0f - 300 * 0.025f)) < 1e-3f);
    }

    void cannotTunnelThroughAThinWall()
    {
        World w;
        w.scene.instances.push_back(RenderInstance{glm::mat4(1.0f), addMesh(w.scene, wallX(1000.0f)), 1});
        w.build();
        SceneCollider c(w.bvh, w.scene);
        for (float speed : {1.0f, 10.0f, 100.0f}) {
            const glm::vec3 end = c.moveSphere({-1, 0, 0}, {speed, 0, 0}, 0.5f);
            QVERIFY2(end.x < 0.0f && std::abs(end.x + 0.5f) < 1e-3f, qPrintable(QString::number(speed)));
        }
        // From the other side too (walls are two-sided for the camera).
        const glm::vec3 back = c.moveSphere({1, 0, 0}, {-50, 0, 0}, 0.25f);
        QVERIFY(std::abs(back.x - 0.25f) < 1e-3f);
    }

    void followsInstanceTransforms()
    {
        World w;
        const std::uint32_t mesh = addMesh(w.scene, wallX(1.0f));
        // The unit wall moved to x = 5 and scaled 3x in y and z.
        const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(1, 3, 3));
        w.scene.instances.push_back(RenderInstance{m, mesh, 1});
        w.build();
        SceneCollider c(w.bvh, w.scene);
        const glm::vec3 stopped = c.moveSphere({3, 2.5f, 0}, {4, 0, 0}, 0.5f); // y = 2.5 is inside the scaled wall
        QVERIFY2(std::abs(stopped.x - 4.5f) < 1e-3f, qPrintable(QString::number(stopped.x)));
        const glm::vec3 passed = c.moveSphere({3, 4.0f, 0}, {4, 0, 0}, 0.5f); // above it: free
        QVERIFY(glm::distance(passed, glm::vec3(7, 4, 0)) < 1e-5f);
    }

    void settlesInACorner()
    {
        World w;
        w.scene.instances.push_back(RenderInstance{glm::mat4(1.0f), addMesh(w.scene, wallX(10.0f)), 1});
        // A second wall in the plane z = 0: the first turned about y.
        const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0));
        w.scene.instances.push_back(RenderInstance{turn, 0, 2});
        w.build();
        SceneCollider c(w.bvh, w.scene);
        const glm::vec3 end = c.moveSphere({-3, 0, -3}, {5, 1, 5}, 0.5f);
        QVERIFY2(std::abs(end.x + 0.5f) < 2e-3f && std::abs(end.z + 0.5f) < 2e-3f,
                 qPrintable(QString("%1 %2").arg(end.x).arg(end.z)));
        QVERIFY(std::abs(end.y - 1.0f) < 1e-3f);
    }

    void boxQueriesFindWhatBruteForceFinds()
    {
        World w;
        std::mt19937 rng(9);
        std::uniform_real_distribution<float> u(-5.0f, 5.0f), s(-0.5f, 0.5f);
        std::vector<BvhTriangle> soup;
        for (int i = 0; i < 3000; ++i) {
            const glm::vec3 p(u(rng), u(rng), u(rng));
            soup.push_back({p, p + glm::vec3(s(rng), s(rng), s(rng)), p + glm::vec3(s(rng), s(rng), s(rng))});
        }
        const std::uint32_t mesh = addMesh(w.scene, soup);
        const glm::mat4 second = glm::translate(glm::mat4(1.0f), glm::vec3(7, 0, 0)) *
                                 glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 1, 0)));
        w.scene.instances.push_back(RenderInstance{glm::mat4(1.0f), mesh, 1});
        w.scene.instances.push_back(RenderInstance{second, mesh, 2});
        w.build();
        SceneCollider c(w.bvh, w.scene);
        for (int q = 0; q < 200; ++q) {
            const glm::vec3 centre(u(rng) + 3.0f, u(rng), u(rng));
            const glm::vec3 lo = centre - 0.7f, hi = centre + 0.7f;
            // Found: at least every triangle that truly touches the box, at most those whose box does
            // (pre-split leaves hold pieces of triangles, whose boxes are tighter than the whole's).
            std::size_t touching = 0, boxOverlapping = 0;
            for (const RenderInstance& inst : w.scene.instances)
                for (const BvhTriangle& t : soup) {
                    const glm::vec3 a(inst.world * glm::vec4(t.v0, 1)), b(inst.world * glm::vec4(t.v1, 1)),
                        d(inst.world * glm::vec4(t.v2, 1));
                    const glm::vec3 tlo = glm::min(a, glm::min(b, d)), thi = glm::max(a, glm::max(b, d));
                    boxOverlapping += glm::all(glm::lessThanEqual(tlo, hi)) && glm::all(glm::lessThanEqual(lo, thi));
                    touching += triangleTouchesBox(a, b, d, lo, hi);
                }
            std::size_t found = 0, foundTouching = 0;
            c.overlapBox(lo, hi, [&](const BvhTriangle& t) {
                ++found;
                foundTouching += triangleTouchesBox(t.v0, t.v1, t.v2, lo, hi);
            });
            QCOMPARE(foundTouching, touching);
            QVERIFY(found <= boxOverlapping);
        }
    }
};

QTEST_GUILESS_MAIN(SceneColliderTest)
#include "SceneColliderTest.moc"
