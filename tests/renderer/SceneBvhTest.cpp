// The scene BVH (a BLAS per mesh, a TLAS over instances) and refitting: TLAS closest and any hit
// against brute forces over every instance (in instance space, and over world-space triangles)
// on random rays, for synthetic scenes with instancing, mirrored and singular instances and
// for glTF files (EXT_mesh_gpu_instancing, skinned shared scenes); updates after moving instances
// or deforming meshes against fresh builds; the CPU refit against a rebuild and brute force;
// the GL compute refit (headless EGL) against the CPU refit, box for box; determinism.
#include "BvhTestMeshes.h"
#include "SceneBvhTestScenes.h"
#include "ShaderRoot.h"
#include "bvh/BvhRefit.h"
#include "bvh/RayTriangle.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfImporter.h"
#include "../io/GltfWriterForTests.h"
#include "passes/BvhRefitPass.h"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <cfloat>
#include <chrono>
#include <cstring>
#include <random>

using namespace lucent;
using namespace lucent::bvhtest;
using namespace lucent::scenebvhtest;

namespace {

double msSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

float sceneSize(const RenderScene& scene)
{
    glm::vec3 lo, hi;
    scene.worldBounds(lo, hi);
    return lo.x <= hi.x ? glm::length(hi - lo) : 1.0f;
}

/// As in BvhTest: t rounding grows with the triangle's distance from the origin, so the tree may
/// settle for another triangle of the same surface a few ulps further on.
float tTolerance(const BvhRay& ray, float size) { return 4e-6f * size / glm::length(ray.direction); }

/// The ray in the space of `instance`, as SceneBvh and bruteForceInstances make it.
BvhRay localRay(const RenderScene& scene, std::uint32_t instance, const BvhRay& ray)
{
    const glm::mat4 toObject(glm::inverse(glm::dmat4(scene.instances[instance].world)));
    return {glm::vec3(toObject * glm::vec4(ray.origin, 1.0f)), glm::mat3(toObject) * ray.direction, ray.tMin, ray.tMax};
}

/// Empty when the hit's fields describe what it hit: the primitive and triangle within it name
/// the same vertices as the mesh triangle, and position and normal are those of the surface.
QString checkHitFields(const SceneBvh& bvh, const RenderScene& scene, const BvhRay& ray, const SceneBvhHit& h)
{
    if (h.instance >= scene.instances.size() || h.mesh != scene.instances[h.instance].mesh)
        return QStringLiteral("instance %1 mesh %2").arg(h.instance).arg(h.mesh);
    const RenderMesh& mesh = scene.meshes[h.mesh];
    if (h.primitive < mesh.firstPrimitive || h.primitive >= mesh.firstPrimitive + mesh.primitiveCount)
        return QStringLiteral("primitive %1 not in mesh %2").arg(h.primitive).arg(h.mesh);
    const RenderPrimitive& prim = scene.primitives[h.primitive];
    if (h.material != prim.material || 3 * h.triangle + 2 >= prim.indexCount)
        return QStringLiteral("material %1 triangle %2").arg(h.material).arg(h.triangle);
    const BvhTriangle& tri = bvh.blases()[h.mesh].triangles[h.meshTriangle];
    for (int k = 0; k < 3; ++k) {
        glm::vec3 p = scene.vertices[std::size_t(prim.baseVertex + std::int32_t(scene.indices[prim.firstIndex + 3 * h.triangle + k]))].position;
        if (p != (&tri.v0)[k])
            return QStringLiteral("primitive triangle %1 is not mesh triangle %2").arg(h.triangle).arg(h.meshTriangle);
    }
    const glm::mat4& w = scene.instances[h.instance].world;
    const glm::vec3 a(w * glm::vec4(tri.v0, 1.0f)), b(w * glm::vec4(tri.v1, 1.0f)), c(w * glm::vec4(tri.v2, 1.0f));
    const glm::vec3 surface = a + h.u * (b - a) + h.v * (c - a);
    const float scale = 1e-4f * (1.0f + glm::length(surface) + glm::length(ray.origin));
    if (glm::length(surface - h.position) > scale || glm::length(ray.origin + h.t * ray.direction - h.position) > scale)
        return QStringLiteral("position off the surface by %1").arg(double(glm::length(surface - h.position)));
    glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::determinant(glm::mat3(w)) < 0.0f)
        n = -n; // glTF: a mirroring matrix flips which winding is the front
    if (std::abs(glm::length(h.normal) - 1.0f) > 1e-5f || glm::dot(glm::normalize(n), h.normal) < 0.999f)
        return QStringLiteral("normal (%1 %2 %3)").arg(h.normal.x).arg(h.normal.y).arg(h.normal.z);
    return {};
}

/// Empty when the TLAS answers every ray as the instance-space brute force does (the same hit
/// and t, or a genuine hit within tTolerance, counted in `nearTies`) and any-hit agrees.
QString compareWithInstances(const SceneBvh& bvh, const RenderScene& scene, std::span<const BvhRay> rays,
                             std::size_t& nearTies, std::size_t& hits)
{
    const float size = sceneSize(scene);
    std::size_t wrong = 0;
    nearTies = hits = 0;
    QString first;
    const std::vector<glm::mat4> inverses = instanceInverses(scene);
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const BvhRay& ray = rays[i];
        const SceneBvhHit want = bruteForceInstances(bvh, scene, inverses, ray);
        const float tolerance = tTolerance(ray, size);
        SceneBvhHit got;
        const bool hit = bvh.intersectClosest(ray, got);
        bool ok = hit == got.hit();
        QString why;
        if (ok && hit && want.hit()) {
            ++hits;
            float t, u, v;
            const BvhRay local = localRay(scene, got.instance, ray);
            const bool genuine = intersectWatertight(makeWatertightRay(local.origin, local.direction),
                                                     bvh.blases()[got.mesh].triangles[got.meshTriangle], ray.tMin,
                                                     ray.tMax, t, u, v) && t == got.t;
            const bool same = got.instance == want.instance && got.meshTriangle == want.meshTriangle;
            const bool exact = got.t == want.t && (same || genuine);
            const bool near = genuine && got.t >= want.t && got.t - want.t <= tolerance;
            ok = exact || near;
            nearTies += !exact && near;
            if (ok)
                why = checkHitFields(bvh, scene, ray, got);
            ok = ok && why.isEmpty();
        } else if (ok && hit != want.hit()) {
            const float edge = hit ? got.t : want.t;
            ok = std::abs(edge - ray.tMin) <= tolerance || std::abs(edge - ray.tMax) <= tolerance;
            nearTies += ok;
        }
        ok = ok && bvh.intersectAny(ray) == hit;
        if (!ok && wrong++ == 0)
            first = QStringLiteral("ray %1: tlas %2 t=%3 instance %4 tri %5, brute force %6 t=%7 instance %8 tri %9 %10")
                        .arg(i)
                        .arg(hit)
                        .arg(double(got.t), 0, 'g', 9)
                        .arg(got.instance)
                        .arg(got.meshTriangle)
                        .arg(want.hit())
                        .arg(double(want.t), 0, 'g', 9)
                        .arg(want.instance)
                        .arg(want.meshTriangle)
                        .arg(why);
    }
    return wrong ? QStringLiteral("%1 of %2 rays differ; first %3").arg(wrong).arg(rays.size()).arg(first) : QString();
}

/// Against a brute force over every instance's triangles transformed to world space: the same
/// surfaces at the same distances up to the rounding of the two transforms. Rays that graze an
/// edge or a surface may go either way, or differ in t by more (t is ill-conditioned at grazing
/// angles): those are counted in `disagreements` (rare, or the transforms are wrong); empty
/// unless `first` is set to the first of them.
void compareWithWorld(const SceneBvh& bvh, const RenderScene& scene, std::span<const BvhRay> rays,
                      std::size_t& disagreements, QString& first)
{
    std::vector<glm::uvec2> owner;
    const std::vector<BvhTriangle> world = worldTriangles(scene, &owner);
    const std::vector<BvhHit> expected = bruteForceHits(world, rays);
    const float size = sceneSize(scene);
    disagreements = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        SceneBvhHit got;
        const bool hit = bvh.intersectClosest(rays[i], got);
        const BvhHit& want = expected[i];
        const float tolerance = 1e-5f * size / glm::length(rays[i].direction);
        if (hit == want.hit() && (!hit || std::abs(got.t - want.t) <= tolerance))
            continue;
        if (disagreements++ == 0)
            first = QStringLiteral("ray %1: tlas %2 t=%3 instance %4 tri %5, world brute force %6 t=%7 instance %8 tri %9")
                        .arg(i)
                        .arg(hit)
                        .arg(double(got.t), 0, 'g', 9)
                        .arg(got.instance)
                        .arg(got.meshTriangle)
                        .arg(want.hit())
                        .arg(double(want.t), 0, 'g', 9)
                        .arg(want.hit() ? owner[want.triangle].x : ~0u)
                        .arg(want.hit() ? owner[want.triangle].y : ~0u);
    }
}

/// Both brute forces; fails the test on a difference.
void checkScene(const char* label, const SceneBvh& bvh, const RenderScene& scene, std::size_t rayCount, std::uint32_t seed)
{
    const std::vector<BvhRay> rays = sceneRays(scene, rayCount, seed);
    QElapsedTimer timer;
    timer.start();
    std::size_t nearTies = 0, hits = 0, disagreements = 0;
    const QString instances = compareWithInstances(bvh, scene, rays, nearTies, hits);
    QString firstDisagreement;
    compareWithWorld(bvh, scene, rays, disagreements, firstDisagreement);
    qInfo("%s: %zu instances, %zu BLAS, %zu rays (%zu hits, %zu near ties, %zu grazing world-space disagreements) in %.0f ms",
          label, scene.instances.size(), bvh.builtBlasCount(), rays.size(), hits, nearTies, disagreements,
          double(timer.nsecsElapsed()) / 1e6);
    if (disagreements)
        qInfo("  first: %s", qPrintable(firstDisagreement));
    QVERIFY2(instances.isEmpty(), qPrintable(QStringLiteral("%1: %2").arg(label, instances)));
    QVERIFY2(nearTies * 100 <= rays.size(), qPrintable(QStringLiteral("%1: %2 near ties").arg(label).arg(nearTies)));
    QVERIFY2(disagreements * 500 <= rays.size(),
             qPrintable(QStringLiteral("%1: %2 world-space disagreements; first %3").arg(label).arg(disagreements).arg(firstDisagreement)));
    QVERIFY2(hits * 5 >= rays.size(), qPrintable(QStringLiteral("%1: only %2 hits").arg(label).arg(hits)));
}

/// Every field of every ray's hit equal between two SceneBvhs (same trees: same answers).
QString compareExactly(const SceneBvh& a, const SceneBvh& b, std::span<const BvhRay> rays)
{
    for (std::size_t i = 0; i < rays.size(); ++i) {
        SceneBvhHit x, y;
        const bool hx = a.intersectClosest(rays[i], x), hy = b.intersectClosest(rays[i], y);
        if (hx != hy || std::memcmp(&x, &y, sizeof x) != 0 || a.intersectAny(rays[i]) != b.intersectAny(rays[i]))
            return QStringLiteral("ray %1: t=%2 instance %3 tri %4 against t=%5 instance %6 tri %7")
                .arg(i)
                .arg(double(x.t), 0, 'g', 9)
                .arg(x.instance)
                .arg(x.meshTriangle)
                .arg(double(y.t), 0, 'g', 9)
                .arg(y.instance)
                .arg(y.meshTriangle);
    }
    return {};
}

/// Hits of a refitted and a freshly built tree: the same t, or both within tTolerance of each
/// other on genuine hits (different trees settle near ties differently); counts those.
QString compareTrees(const SceneBvh& refit, const SceneBvh& fresh, const RenderScene& scene,
                     std::span<const BvhRay> rays, std::size_t& nearTies)
{
    const float size = sceneSize(scene);
    nearTies = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        SceneBvhHit x, y;
        const bool hx = refit.intersectClosest(rays[i], x), hy = fresh.intersectClosest(rays[i], y);
        const float tolerance = tTolerance(rays[i], size);
        const bool same = hx == hy && (!hx || (x.t == y.t && (x.instance == y.instance && x.meshTriangle == y.meshTriangle)));
        const bool tie = hx == hy && hx && x.t == y.t;
        const bool near = hx == hy && hx && std::abs(x.t - y.t) <= tolerance;
        nearTies += !same && (tie || near);
        if (!same && !tie && !near)
            return QStringLiteral("ray %1: refit %2 t=%3 tri %4, rebuild %5 t=%6 tri %7")
                .arg(i)
                .arg(hx)
                .arg(double(x.t), 0, 'g', 9)
                .arg(x.meshTriangle)
                .arg(hy)
                .arg(double(y.t), 0, 'g', 9)
                .arg(y.meshTriangle);
    }
    return {};
}

/// Empty when every box is the tight box of what lies below it (refitBvh's promise).
QString checkTight(const Bvh& bvh, std::span<const BvhTriangle> tris)
{
    for (std::size_t i = bvh.nodes.size(); i-- > 0;) {
        if (i == 1)
            continue;
        const shared::GpuBvhNode& n = bvh.nodes[i];
        glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
        if (n.triangleCount > 0) {
            for (std::uint32_t k = 0; k < n.triangleCount; ++k)
                for (glm::vec3 p : {tris[bvh.triangleRefs[n.firstChildOrTriangle + k]].v0,
                                    tris[bvh.triangleRefs[n.firstChildOrTriangle + k]].v1,
                                    tris[bvh.triangleRefs[n.firstChildOrTriangle + k]].v2}) {
                    lo = glm::min(lo, p);
                    hi = glm::max(hi, p);
                }
        } else {
            lo = glm::min(bvh.nodes[n.firstChildOrTriangle].min, bvh.nodes[n.firstChildOrTriangle + 1].min);
            hi = glm::max(bvh.nodes[n.firstChildOrTriangle].max, bvh.nodes[n.firstChildOrTriangle + 1].max);
        }
        if (lo != n.min || hi != n.max)
            return QStringLiteral("node %1 is not the tight box of its contents").arg(i);
    }
    return {};
}

/// Box for box (== on floats: min and max are exact; only the sign of a zero may differ).
QString compareNodes(std::span<const shared::GpuBvhNode> gpu, std::span<const shared::GpuBvhNode> cpu)
{
    if (gpu.size() != cpu.size())
        return QStringLiteral("%1 nodes against %2").arg(gpu.size()).arg(cpu.size());
    for (std::size_t i = 0; i < cpu.size(); ++i) {
        if (i == 1)
            continue;
        const shared::GpuBvhNode &g = gpu[i], &c = cpu[i];
        if (g.min != c.min || g.max != c.max || g.firstChildOrTriangle != c.firstChildOrTriangle ||
            g.triangleCount != c.triangleCount)
            return QStringLiteral("node %1: gpu (%2 %3 %4)-(%5 %6 %7), cpu (%8 %9 %10)-(%11 %12 %13)")
                .arg(i)
                .arg(g.min.x).arg(g.min.y).arg(g.min.z).arg(g.max.x).arg(g.max.y).arg(g.max.z)
                .arg(c.min.x).arg(c.min.y).arg(c.min.z).arg(c.max.x).arg(c.max.y).arg(c.max.z);
    }
    return {};
}

std::vector<BvhTriangle> deformed(std::span<const BvhTriangle> tris, float amount, std::uint32_t seed)
{
    // A smooth function of the position: shared vertices move together, as skinning moves them.
    std::vector<BvhTriangle> out(tris.begin(), tris.end());
    for (BvhTriangle& t : out)
        for (glm::vec3* p : {&t.v0, &t.v1, &t.v2}) {
            const glm::vec3 q = *p;
            *p += glm::vec3(std::sin(q.y * 3.1f + float(seed)), std::cos(q.z * 2.3f), std::sin(q.x * 1.7f)) * amount;
        }
    return out;
}

struct SkinnedScene
{
    ImportResult file;
    RenderScene scene;
    bool loaded = false;
};

/// A shared skinned scene in the pose of its first animation at `time`.
SkinnedScene loadPosed(const QString& path)
{
    SkinnedScene s;
    if (!QFileInfo::exists(path))
        return s;
    s.file = GltfImporter::load(path.toStdString(), ImageDecoding::Deferred);
    if (!s.file.ok || s.file.scene.animations.empty())
        return s;
    const Pose pose = AnimationEvaluator::evaluate(s.file.scene, s.file.scene.animations[0], 0.0f);
    s.scene = RenderSceneBuilder::build(s.file.scene, &pose);
    s.loaded = true;
    return s;
}

void pose(SkinnedScene& s, float time)
{
    const Pose p = AnimationEvaluator::evaluate(s.file.scene, s.file.scene.animations[0], time);
    RenderSceneBuilder::refresh(s.file.scene, s.scene, RenderChangeGeometry | RenderChangeInstances, &p);
}

const char* kSkinned[] = {"cesium-man/CesiumMan.glb", "fox/Fox.glb", "littlest-tokyo/LittlestTokyo.glb"};

} // namespace

class SceneBvhTest : public QObject
{
    Q_OBJECT
private slots:
    void emptyScenes()
    {
        SceneBvh bvh;
        RenderScene scene;
        SceneBvhReport report = bvh.build(scene);
        QVERIFY(report.tlasBuilt);
        QCOMPARE(report.tlasInstances, std::size_t(0));
        SceneBvhHit hit;
        const BvhRay ray{glm::vec3(0.0f), glm::vec3(0, 0, 1)};
        QVERIFY(!bvh.intersectClosest(ray, hit));
        QVERIFY(!bvh.intersectAny(ray));
        // An instance of a mesh without triangles, and a NaN ray.
        addMesh(scene, std::vector<BvhTriangle>{}, 1);
        scene.instances.push_back({glm::mat4(1.0f), 0, 1});
        report = bvh.build(scene);
        QCOMPARE(report.tlasInstances, std::size_t(0));
        QVERIFY(!bvh.intersectAny(ray));
        QVERIFY(!bvh.intersectClosest({glm::vec3(NAN), glm::vec3(0, 0, 1)}, hit));
    }

    void syntheticSceneMatchesBruteForce()
    {
        const RenderScene scene = syntheticScene(7);
        SceneBvh bvh;
        const SceneBvhReport report = bvh.build(scene);
        qInfo("synthetic: TLAS over %zu instances in %.3f ms, %zu BLAS in %.2f ms", report.tlasInstances,
              report.tlasMilliseconds, report.blasBuilt, report.blasMilliseconds);
        // Four meshes are used (the fifth is not), and every instance but the singular one.
        QCOMPARE(report.blasBuilt, std::size_t(4));
        QCOMPARE(bvh.builtBlasCount(), std::size_t(4));
        QCOMPARE(report.tlasInstances, scene.instances.size() - 1);
        QVERIFY(bvh.blases()[4].refittable && !bvh.blases()[0].refittable);
        checkScene("synthetic", bvh, scene, 6000, 11);
        // Rays with a finite interval starting inside the scene.
        std::vector<BvhRay> rays = sceneRays(scene, 2000, 12);
        for (BvhRay& r : rays) {
            r.tMin = 0.5f;
            r.tMax = 4.0f;
        }
        std::size_t nearTies = 0, hits = 0;
        QString wrong = compareWithInstances(bvh, scene, rays, nearTies, hits);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
    }

    /// Queries over part of the scene (the shadow rays' opaque-then-see-through split): for a
    /// mask of meshes, the closest hit among the masked meshes and among the others is the
    /// whole scene's closest hit whichever is nearer, and any-hit is the OR of the two halves.
    void meshMaskSplitsTheScene()
    {
        const RenderScene scene = syntheticScene(7);
        SceneBvh bvh;
        bvh.build(scene);
        SceneBvh::MeshMask mask(bvh.blases().size(), 0);
        for (std::size_t m = 0; m < mask.size(); m += 2)
            mask[m] = 1;
        std::size_t hits = 0, inHits = 0, outHits = 0;
        for (const BvhRay& ray : sceneRays(scene, 4000, 21)) {
            SceneBvhHit all, in, out;
            const bool any = bvh.intersectClosest(ray, all);
            const bool hitIn = bvh.intersectClosest(ray, in, mask, true);
            const bool hitOut = bvh.intersectClosest(ray, out, mask, false);
            QCOMPARE(hitIn || hitOut, any);
            QCOMPARE(bvh.intersectAny(ray, mask, true), hitIn);
            QCOMPARE(bvh.intersectAny(ray, mask, false), hitOut);
            if (hitIn)
                QVERIFY(mask[in.mesh] == 1);
            if (hitOut)
                QVERIFY(mask[out.mesh] == 0);
            if (any) {
                ++hits;
                inHits += hitIn;
                outHits += hitOut;
                const SceneBvhHit& nearer = !hitOut || (hitIn && in.t <= out.t) ? in : out;
                QCOMPARE(nearer.t, all.t);
            }
        }
        qInfo("mesh mask: %zu of 4000 rays hit, %zu hit masked meshes, %zu the others", hits, inHits, outHits);
        QVERIFY(inHits > 0 && outHits > 0 && inHits < hits && outHits < hits);
    }

    /// mergeForCpu: the meshes one instance each uses are walked as world-space trees, the
    /// opaque and the see-through ones apart. The answers are the per-mesh trees' (the same
    /// surfaces at the same distances, up to the rounding of world against instance space),
    /// a brute force's over the world-space triangles, and masks still split the scene: the
    /// see-through split whole, any other member by member.
    void mergedTreesAnswerAsPerMeshTrees()
    {
        RenderScene scene;
        std::mt19937 rng(31);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        scene.materials.resize(2);
        scene.materials[0].alphaMode = ALPHA_OPAQUE;
        scene.materials[1].alphaMode = ALPHA_BLEND;
        std::uint64_t node = 1;
        const auto place = [&](std::uint32_t mesh, std::int32_t material, glm::vec3 at, bool mirror) {
            for (std::uint32_t p = 0; p < scene.meshes[mesh].primitiveCount; ++p)
                scene.primitives[scene.meshes[mesh].firstPrimitive + p].material = material;
            const glm::vec3 axis = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) - 0.5f + glm::vec3(1e-3f));
            glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), at), 6.2831853f * unit(rng), axis);
            m = glm::scale(m, glm::vec3(0.7f + unit(rng), 0.8f, mirror ? -1.0f : 1.0f));
            scene.instances.push_back({m, mesh, node++});
        };
        // 16 single-use meshes, every fourth see-through, overlapping their neighbours.
        for (int i = 0; i < 16; ++i) {
            const std::uint32_t mesh = i % 2 ? addMesh(scene, closedSphere(2, glm::vec3(0.0f), 1.0f), 2)
                                             : addMesh(scene, triangleSoup(200, glm::vec3(-1.0f), 2.0f, 40 + i), 1);
            place(mesh, i % 4 == 3 ? 1 : 0, glm::vec3((i % 4) * 1.8f - 3.0f, (i / 4) * 1.8f - 3.0f, 0.3f * float(i % 3)), i % 5 == 0);
        }
        // A mesh two instances share (stays on the TLAS) and a single-use plane.
        const std::uint32_t shared = addMesh(scene, closedSphere(2, glm::vec3(0.0f), 1.0f), 1);
        place(shared, 0, glm::vec3(-2.0f, 0.0f, 3.0f), false);
        place(shared, 0, glm::vec3(2.0f, 0.0f, 3.0f), false);
        place(addMesh(scene, planeGrid(6, glm::vec3(-8.0f, -8.0f, -2.0f), 16.0f), 1), 0, glm::vec3(0.0f), false);

        SceneBvh perMesh;
        perMesh.build(scene);
        SceneBvhOptions options;
        options.mergeForCpu = true;
        SceneBvh merged(options);
        const SceneBvhReport report = merged.build(scene);
        QCOMPARE(perMesh.mergedTreeCount(), std::size_t(0));
        QCOMPARE(merged.mergedTreeCount(), std::size_t(2));
        QCOMPARE(merged.mergedInstanceCount(), std::size_t(17));
        QCOMPARE(report.mergedBuilt, std::size_t(2));
        QCOMPARE(merged.tlas().nodes.size(), perMesh.tlas().nodes.size()); // the GPU's layout as it was
        for (std::uint32_t m = 0; m < 16; ++m)
            QCOMPARE(merged.seeThroughMeshes()[m], std::uint8_t(m % 4 == 3 ? 1 : 0));

        const float size = sceneSize(scene);
        const auto compare = [&](const char* label, const SceneBvh::MeshMask* mask, bool in) {
            std::size_t hits = 0, sameTriangle = 0, grazing = 0;
            QString first;
            for (const BvhRay& ray : sceneRays(scene, 4000, 77)) {
                SceneBvhHit a, b;
                const bool ha = mask ? perMesh.intersectClosest(ray, a, *mask, in) : perMesh.intersectClosest(ray, a);
                const bool hb = mask ? merged.intersectClosest(ray, b, *mask, in) : merged.intersectClosest(ray, b);
                const bool anyB = mask ? merged.intersectAny(ray, *mask, in) : merged.intersectAny(ray);
                if (ha != hb || anyB != hb || (ha && std::abs(a.t - b.t) > tTolerance(ray, size))) {
                    if (grazing++ == 0)
                        first = QStringLiteral("per-mesh %1 t=%2, merged %3 t=%4 any %5").arg(ha).arg(double(a.t), 0, 'g', 9).arg(hb).arg(double(b.t), 0, 'g', 9).arg(anyB);
                    continue;
                }
                if (!hb)
                    continue;
                ++hits;
                sameTriangle += a.instance == b.instance && a.meshTriangle == b.meshTriangle;
                const QString why = checkHitFields(merged, scene, ray, b);
                QVERIFY2(why.isEmpty(), qPrintable(QStringLiteral("%1: %2").arg(label, why)));
                if (mask)
                    QVERIFY(((*mask)[b.mesh] != 0) == in);
            }
            qInfo("%s: %zu of 4000 rays hit, %zu on the per-mesh trees' triangle, %zu grazing differences", label, hits,
                  sameTriangle, grazing);
            QVERIFY2(grazing * 500 <= 4000, qPrintable(first));
            QVERIFY(hits > 500 && sameTriangle * 100 >= hits * 99);
        };
        compare("merged", nullptr, false);
        compare("merged, opaque part", &merged.seeThroughMeshes(), false);
        compare("merged, see-through part", &merged.seeThroughMeshes(), true);
        SceneBvh::MeshMask alternate(merged.blases().size(), 0);
        for (std::size_t m = 0; m < alternate.size(); m += 2)
            alternate[m] = 1;
        compare("merged, a mask across the trees", &alternate, true);
        std::size_t disagreements = 0;
        QString first;
        compareWithWorld(merged, scene, sceneRays(scene, 3000, 78), disagreements, first);
        QVERIFY2(disagreements * 500 <= 3000, qPrintable(first));

        // Moving a shared mesh's instance rebuilds no merged tree; moving a merged one rebuilds
        // its own tree only; a material turned see-through regroups the meshes.
        scene.instances[16].world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 1.0f)) * scene.instances[16].world;
        QCOMPARE(merged.update(scene, RenderChangeInstances).mergedBuilt, std::size_t(0));
        scene.instances[0].world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.0f)) * scene.instances[0].world;
        QCOMPARE(merged.update(scene, RenderChangeInstances).mergedBuilt, std::size_t(1));
        perMesh.update(scene, RenderChangeInstances);
        compare("merged, moved", nullptr, false);
        scene.materials[0].alphaMode = ALPHA_MASK;
        perMesh.update(scene, RenderChangeMaterials);
        QCOMPARE(merged.update(scene, RenderChangeMaterials).mergedBuilt, std::size_t(1));
        QCOMPARE(merged.mergedTreeCount(), std::size_t(1));
        compare("merged, all see-through", nullptr, false);
    }

    void buildsAreDeterministic()
    {
        const RenderScene scene = syntheticScene(3);
        SceneBvh a, b({BvhQuality::High, 1});
        a.build(scene);
        b.build(scene);
        QCOMPARE(a.tlas().nodes.size(), b.tlas().nodes.size());
        QVERIFY(std::memcmp(a.tlas().nodes.data(), b.tlas().nodes.data(), a.tlas().nodes.size() * sizeof(shared::GpuBvhNode)) == 0);
        QVERIFY(a.tlas().triangleRefs == b.tlas().triangleRefs);
        for (std::size_t m = 0; m < a.blases().size(); ++m) {
            const Bvh &x = a.blases()[m].bvh, &y = b.blases()[m].bvh;
            QCOMPARE(x.nodes.size(), y.nodes.size());
            QVERIFY(std::memcmp(x.nodes.data(), y.nodes.data(), x.nodes.size() * sizeof(shared::GpuBvhNode)) == 0);
            QVERIFY(x.triangleRefs == y.triangleRefs);
        }
    }

    void movingInstancesRebuildsOnlyTheTlas()
    {
        RenderScene scene = syntheticScene(5);
        SceneBvh bvh;
        bvh.build(scene);
        std::mt19937 rng(2);
        std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
        for (std::size_t i = 0; i < scene.instances.size(); i += 3)
            scene.instances[i].world = glm::translate(glm::mat4(1.0f), glm::vec3(unit(rng), unit(rng), unit(rng)) * 3.0f) *
                                       scene.instances[i].world;
        std::swap(scene.instances[0], scene.instances[5]); // renumbered instances too
        const SceneBvhReport report = bvh.update(scene, RenderChangeInstances);
        QVERIFY(report.tlasBuilt);
        QCOMPARE(report.blasBuilt + report.blasRefitted, std::size_t(0));
        qInfo("TLAS rebuilt over %zu instances in %.3f ms", report.tlasInstances, report.tlasMilliseconds);
        // Materials or lights alone touch nothing.
        QVERIFY(!bvh.update(scene, RenderChangeMaterials | RenderChangeLights).tlasBuilt);

        SceneBvh fresh;
        fresh.build(scene);
        const std::vector<BvhRay> rays = sceneRays(scene, 4000, 21);
        const QString wrong = compareExactly(bvh, fresh, rays);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        checkScene("moved instances", bvh, scene, 3000, 22);
    }

    void manyInstances()
    {
        // 20,000 instances of two small meshes scattered in a cube: the TLAS does the work.
        RenderScene scene;
        const std::uint32_t a = addMesh(scene, closedSphere(1, glm::vec3(0.0f), 1.0f), 1);
        const std::uint32_t b = addMesh(scene, triangleSoup(40, glm::vec3(-1.0f), 2.0f, 8), 2);
        std::mt19937 rng(6);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (std::uint64_t i = 0; i < 20000; ++i) {
            glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(unit(rng), unit(rng), unit(rng)) * 200.0f);
            m = glm::rotate(m, 6.28f * unit(rng), glm::vec3(0.3f, 0.9f, 0.1f));
            scene.instances.push_back({glm::scale(m, glm::vec3(0.3f + unit(rng))), i % 2 ? a : b, i});
        }
        SceneBvh bvh;
        const SceneBvhReport built = bvh.build(scene);
        for (RenderInstance& inst : scene.instances)
            inst.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)) * inst.world;
        const SceneBvhReport moved = bvh.update(scene, RenderChangeInstances);
        qInfo("%zu instances, %zu BLAS: TLAS build %.2f ms, after moving them all %.2f ms (%zu TLAS nodes)",
              scene.instances.size(), bvh.builtBlasCount(), built.tlasMilliseconds, moved.tlasMilliseconds,
              bvh.tlas().nodes.size());
        QCOMPARE(moved.blasBuilt, std::size_t(0));
        QCOMPARE(bvh.tlas().nodes.size(), 2 * scene.instances.size()); // one instance per leaf
        checkScene("many instances", bvh, scene, 150, 80); // the brute force is the slow part
    }

    void geometryChangesRebuildOrRefitOnlyTheirMeshes()
    {
        RenderScene scene = syntheticScene(9);
        SceneBvh bvh;
        bvh.build(scene);
        deformMesh(scene, 1, 0.05f, 4); // a shared mesh: rebuilt
        deformMesh(scene, 4, 0.2f, 5);  // the node's deformed copy: refitted
        const SceneBvhReport report = bvh.update(scene, RenderChangeGeometry);
        QCOMPARE(report.blasBuilt, std::size_t(1));
        QCOMPARE(report.blasRefitted, std::size_t(1));
        QCOMPARE(report.blasKept, std::size_t(2));
        QVERIFY(report.tlasBuilt);
        QVERIFY2(checkTight(bvh.blases()[4].bvh, bvh.blases()[4].triangles).isEmpty(), "refitted boxes not tight");
        checkScene("deformed meshes", bvh, scene, 4000, 31);

        SceneBvh fresh;
        fresh.build(scene);
        std::size_t ties = 0;
        const QString wrong = compareTrees(bvh, fresh, scene, sceneRays(scene, 4000, 32), ties);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));

        // A copy whose triangle count changes (another mesh now) is rebuilt, not refitted.
        RenderScene fewer = scene;
        fewer.primitives[fewer.meshes[4].firstPrimitive].indexCount -= 3;
        const SceneBvhReport again = bvh.update(fewer, RenderChangeGeometry);
        QCOMPARE(again.blasRefitted, std::size_t(0));
        QCOMPARE(again.blasBuilt, std::size_t(1));
        checkScene("shrunk copy", bvh, fewer, 2000, 33);
    }

    void refitMatchesRebuildAndBruteForce()
    {
        const std::vector<std::vector<BvhTriangle>> meshes = {closedSphere(4, glm::vec3(0.0f), 2.0f),
                                                              triangleSoup(3000, glm::vec3(-5.0f), 10.0f, 3)};
        for (BvhQuality q : {BvhQuality::Fast, BvhQuality::Medium, BvhQuality::High}) {
            for (const std::vector<BvhTriangle>& rest : meshes) {
                BvhBuildOptions o;
                o.quality = q;
                o.allowSplits = false;
                Bvh tree = buildBvh(rest, o);
                const std::vector<BvhTriangle> moved = deformed(rest, 0.3f, 1 + int(q));
                const auto start = std::chrono::steady_clock::now();
                refitBvh(tree, moved);
                const double refitMs = msSince(start);
                BvhBuildReport r;
                const Bvh rebuilt = buildBvh(moved, o, &r);
                qInfo("quality %d, %zu triangles: refit %.3f ms, rebuild %.2f ms", int(q), rest.size(), refitMs,
                      r.buildMilliseconds);
                const QString tight = checkTight(tree, moved);
                QVERIFY2(tight.isEmpty(), qPrintable(tight));

                const std::vector<BvhRay> rays = randomRays(moved, 3000, 40);
                const std::vector<BvhHit> expected = bruteForceHits(moved, rays);
                std::size_t ties = 0;
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    BvhHit a, b;
                    const bool ha = intersectClosest(tree, moved, rays[i], a), hb = intersectClosest(rebuilt, moved, rays[i], b);
                    QCOMPARE(ha, expected[i].hit());
                    QCOMPARE(hb, expected[i].hit());
                    QCOMPARE(intersectAny(tree, moved, rays[i]), ha);
                    if (!ha)
                        continue;
                    // The same t as the brute force; another triangle only on an exact tie or
                    // (counted) a genuine hit a few ulps further on.
                    const float tol = 4e-6f * 20.0f;
                    for (const BvhHit* h : {&a, &b}) {
                        QVERIFY2(h->t >= expected[i].t && h->t - expected[i].t <= tol, qPrintable(QString::number(i)));
                        ties += h->t != expected[i].t || h->triangle != expected[i].triangle;
                    }
                }
                QVERIFY2(ties * 100 <= rays.size(), qPrintable(QStringLiteral("%1 ties").arg(ties)));
            }
        }
    }

    void instancingFromGltf()
    {
        // EXT_mesh_gpu_instancing through the importer: three instances, one shared BLAS.
        QTemporaryDir dir;
        const QString path = dir.filePath("instanced.gltf");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray::fromStdString(instancedGltf()));
        f.close();
        ImportResult r = GltfImporter::load(path.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        const RenderScene scene = RenderSceneBuilder::build(r.scene);
        QCOMPARE(scene.instances.size(), std::size_t(3));
        SceneBvh bvh;
        const SceneBvhReport report = bvh.build(scene);
        QCOMPARE(report.blasBuilt, std::size_t(1));
        QCOMPARE(report.tlasInstances, std::size_t(3));
        for (std::uint32_t i = 0; i < 3; ++i) {
            // Down onto the triangle (0,0,0)-(1,0,0)-(0,1,0) of instance i at (2i, 1, 0).
            SceneBvhHit hit;
            QVERIFY(bvh.intersectClosest({glm::vec3(2.0f * float(i) + 0.25f, 1.5f, 3.0f), glm::vec3(0, 0, -2)}, hit));
            QCOMPARE(hit.instance, i);
            QCOMPARE(hit.t, 1.5f);
            QCOMPARE(hit.position, glm::vec3(2.0f * float(i) + 0.25f, 1.5f, 0.0f));
            QCOMPARE(hit.normal, glm::vec3(0, 0, 1));
            QCOMPARE(hit.triangle, 0u);
        }
        checkScene("EXT_mesh_gpu_instancing", bvh, scene, 2000, 50);
    }

    void sharedScenes()
    {
        int found = 0;
        for (const char* file : {"cesium-man/CesiumMan.glb", "fox/Fox.glb", "iridescent-dish/IridescentDishWithOlives.glb"}) {
            const QString path = QStringLiteral(LUCENT_SCENES_DIR "/") + file;
            if (!QFileInfo::exists(path))
                continue;
            ImportResult r = GltfImporter::load(path.toStdString(), ImageDecoding::Deferred);
            QVERIFY2(r.ok, r.error.c_str());
            const RenderScene scene = RenderSceneBuilder::build(r.scene);
            SceneBvh bvh;
            const SceneBvhReport report = bvh.build(scene);
            qInfo("%s: %zu instances, %zu meshes, %zu BLAS built in %.1f ms, TLAS %.3f ms", file, scene.instances.size(),
                  scene.meshes.size(), report.blasBuilt, report.blasMilliseconds, report.tlasMilliseconds);
            checkScene(file, bvh, scene, 3000, 60);
            ++found;
        }
        if (!found)
            QSKIP("no shared scenes at " LUCENT_SCENES_DIR);
    }

    void skinnedScenesRefit()
    {
        int found = 0;
        for (const char* file : kSkinned) {
            SkinnedScene s = loadPosed(QStringLiteral(LUCENT_SCENES_DIR "/") + file);
            if (!s.loaded)
                continue;
            ++found;
            QVERIFY(!s.scene.nodeMeshes.empty());
            SceneBvh bvh;
            bvh.build(s.scene);
            pose(s, 1.0f);
            const SceneBvhReport report = bvh.update(s.scene, RenderChangeGeometry | RenderChangeInstances);
            SceneBvh fresh;
            const SceneBvhReport rebuilt = fresh.build(s.scene);
            qInfo("%s: %zu skinned copies refitted in %.3f ms (rebuilt: %.2f ms), %zu kept, TLAS %.3f ms", file,
                  report.blasRefitted, report.refitMilliseconds, rebuilt.blasMilliseconds, report.blasKept,
                  report.tlasMilliseconds);
            // Copies the pose moved are refitted, the others kept as they were; nothing rebuilt.
            QVERIFY(report.blasRefitted >= 1);
            QCOMPARE(report.blasBuilt, std::size_t(0));
            QCOMPARE(report.blasRefitted + report.blasKept, bvh.builtBlasCount());
            for (const auto& [node, mesh] : s.scene.nodeMeshes)
                QVERIFY(checkTight(bvh.blases()[mesh].bvh, bvh.blases()[mesh].triangles).isEmpty());
            // Brute-force tests per scene kept to about 3e8.
            const std::size_t rays = std::clamp<std::size_t>(std::size_t(3e8 / double(s.scene.triangleCount() + 1)), 500, 3000);
            checkScene(file, bvh, s.scene, rays, 70);
            std::size_t ties = 0;
            const QString wrong = compareTrees(bvh, fresh, s.scene, sceneRays(s.scene, rays, 71), ties);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        }
        if (!found)
            QSKIP("no skinned shared scenes at " LUCENT_SCENES_DIR);
    }

    void gpuRefitEqualsCpuRefit()
    {
        std::unique_ptr<EglContext> context;
        std::unique_ptr<BvhRefitPass> pass;
        try {
            context = std::make_unique<EglContext>();
            pass = std::make_unique<BvhRefitPass>(findShaderRoot());
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        qInfo("GL: %s", context->description().c_str());

        // The synthetic scene's deformed copy, plus a one-leaf tree and an empty one.
        RenderScene scene = syntheticScene(13);
        addMesh(scene, planeGrid(1, glm::vec3(0.0f), 1.0f), 1); // 2 triangles: one leaf
        addMesh(scene, std::vector<BvhTriangle>{}, 1);
        scene.nodeMeshes[100] = 5;
        scene.nodeMeshes[101] = 6;
        scene.instances.push_back({glm::mat4(1.0f), 5, 100});
        scene.instances.push_back({glm::mat4(1.0f), 6, 101});
        SceneBvh bvh;
        bvh.build(scene);
        QVERIFY(bvh.blases()[5].bvh.nodes[0].triangleCount > 0);
        std::vector<std::pair<std::uint32_t, GpuRefitTree>> trees;
        for (std::uint32_t m : {4u, 5u, 6u})
            trees.emplace_back(m, BvhRefitPass::upload(bvh.blases()[m].bvh, bvh.blases()[m].triangleVertices));
        for (std::uint32_t step = 0; step < 3; ++step) {
            for (std::uint32_t m : {4u, 5u})
                deformMesh(scene, m, 0.3f, 100 + step);
            // A vertex gone non-finite stays out of the boxes on both sides.
            if (step == 2)
                scene.vertices[std::size_t(scene.primitives[scene.meshes[4].firstPrimitive].baseVertex)].position.x = NAN;
            QCOMPARE(bvh.update(scene, RenderChangeGeometry).blasRefitted, std::size_t(2));
            gl::Buffer vertices;
            vertices.upload(scene.vertices);
            for (auto& [m, tree] : trees) {
                pass->refit(tree, vertices.id(), int(scene.vertices.size()), int(sizeof(RenderVertex) / sizeof(float)));
                const QString wrong = compareNodes(BvhRefitPass::download(tree), {bvh.blases()[m].bvh.nodes.data(), bvh.blases()[m].bvh.nodes.size()});
                QVERIFY2(wrong.isEmpty(), qPrintable(QStringLiteral("mesh %1 step %2: %3").arg(m).arg(step).arg(wrong)));
            }
        }
        QCOMPARE(glGetError(), GLenum(GL_NO_ERROR));

        // A large deforming mesh, for the timings.
        RenderScene big;
        const std::uint32_t sphere = addMesh(big, closedSphere(6, glm::vec3(0.0f), 1.0f), 1);
        big.nodeMeshes[1] = sphere;
        big.instances.push_back({glm::mat4(1.0f), sphere, 1});
        SceneBvh bigBvh;
        const double buildMs = bigBvh.build(big).blasMilliseconds;
        GpuRefitTree bigTree = BvhRefitPass::upload(bigBvh.blases()[sphere].bvh, bigBvh.blases()[sphere].triangleVertices);
        double cpuMs = 0, gpuMs = 0;
        for (std::uint32_t frame = 0; frame < 3; ++frame) {
            deformMesh(big, sphere, 0.01f, 200 + frame);
            cpuMs += bigBvh.update(big, RenderChangeGeometry).refitMilliseconds;
            gl::Buffer vertices;
            vertices.upload(big.vertices);
            glFinish();
            const auto start = std::chrono::steady_clock::now();
            pass->refit(bigTree, vertices.id(), int(big.vertices.size()), int(sizeof(RenderVertex) / sizeof(float)));
            glFinish();
            gpuMs += msSince(start);
            const Bvh& want = bigBvh.blases()[sphere].bvh;
            const QString wrong = compareNodes(BvhRefitPass::download(bigTree), {want.nodes.data(), want.nodes.size()});
            QVERIFY2(wrong.isEmpty(), qPrintable(QStringLiteral("large mesh frame %1: %2").arg(frame).arg(wrong)));
        }
        qInfo("%zu-triangle mesh: build %.1f ms, refit per frame: CPU %.3f ms, GPU %.3f ms",
              bigBvh.blases()[sphere].triangles.size(), buildMs, cpuMs / 3, gpuMs / 3);

        // Skinned shared scenes through an animation, with timings.
        for (const char* file : kSkinned) {
            SkinnedScene s = loadPosed(QStringLiteral(LUCENT_SCENES_DIR "/") + file);
            if (!s.loaded)
                continue;
            SceneBvh cpu;
            cpu.build(s.scene);
            std::vector<std::pair<std::uint32_t, GpuRefitTree>> gpuTrees;
            for (const auto& [node, mesh] : s.scene.nodeMeshes)
                gpuTrees.emplace_back(mesh, BvhRefitPass::upload(cpu.blases()[mesh].bvh, cpu.blases()[mesh].triangleVertices));
            double cpuMs = 0, gpuMs = 0;
            const int frames = 8;
            std::size_t triangles = 0;
            for (int frame = 1; frame <= frames; ++frame) {
                pose(s, 0.1f * float(frame));
                const SceneBvhReport report = cpu.update(s.scene, RenderChangeGeometry);
                QCOMPARE(report.blasBuilt, std::size_t(0));
                cpuMs += report.refitMilliseconds;
                gl::Buffer vertices;
                vertices.upload(s.scene.vertices);
                glFinish();
                const auto start = std::chrono::steady_clock::now();
                for (auto& [mesh, tree] : gpuTrees)
                    pass->refit(tree, vertices.id(), int(s.scene.vertices.size()), int(sizeof(RenderVertex) / sizeof(float)));
                glFinish();
                gpuMs += msSince(start);
                triangles = 0;
                for (auto& [mesh, tree] : gpuTrees) {
                    triangles += cpu.blases()[mesh].triangles.size();
                    const Bvh& want = cpu.blases()[mesh].bvh;
                    const QString wrong = compareNodes(BvhRefitPass::download(tree), {want.nodes.data(), want.nodes.size()});
                    QVERIFY2(wrong.isEmpty(), qPrintable(QStringLiteral("%1 frame %2: %3").arg(file).arg(frame).arg(wrong)));
                }
            }
            qInfo("%s: %zu skinned triangles, refit per frame: CPU %.3f ms, GPU (%s) %.3f ms", file, triangles,
                  cpuMs / frames, context->description().c_str(), gpuMs / frames);
        }
        QCOMPARE(glGetError(), GLenum(GL_NO_ERROR));
    }
};

QTEST_GUILESS_MAIN(SceneBvhTest)
#include "SceneBvhTest.moc"
