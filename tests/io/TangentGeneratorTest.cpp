// Generated tangents: along +u on a plain layout, analytic on a sphere, handedness -1 and a vertex
// split where UVs are mirrored, and no NaN from degenerate UVs.
#include "document/MeshShapes.h"
#include "io/TangentGenerator.h"

#include <QTest>

using namespace lucent;

class TangentGeneratorTest : public QObject
{
    Q_OBJECT
private slots:
    void planeTangentFollowsU()
    {
        Primitive p = shapes::plane({2.0f, 2.0f});
        p.tangents.clear();
        QVERIFY(TangentGenerator::generate(p));
        QCOMPARE(p.tangents.size(), p.positions.size());
        for (const glm::vec4& t : p.tangents) {
            QVERIFY(glm::length(glm::vec3(t) - glm::vec3(1, 0, 0)) < 1e-5f);
            QCOMPARE(t.w, 1.0f);
        }
    }

    void sphereMatchesAnalyticTangents()
    {
        Primitive p = shapes::sphere(1.0f, 32, 16);
        const std::vector<glm::vec4> analytic = p.tangents;
        p.tangents.clear();
        QVERIFY(TangentGenerator::generate(p));
        QCOMPARE(p.tangents.size(), analytic.size()); // no split: one handedness everywhere
        int checked = 0;
        for (std::size_t v = 0; v < analytic.size(); ++v) {
            if (std::abs(p.normals[v].y) > 0.95f)
                continue; // the poles have no well-defined u direction
            float cosAngle = glm::dot(glm::vec3(p.tangents[v]), glm::vec3(analytic[v]));
            QVERIFY2(cosAngle > 0.99f, qPrintable(QString("vertex %1: cos %2").arg(v).arg(cosAngle)));
            QCOMPARE(p.tangents[v].w, analytic[v].w);
            ++checked;
        }
        QVERIFY(checked > 300);
    }

    void mirroredUvsSplitAndFlipHandedness()
    {
        // Two triangles sharing an edge; the right one has its U mirrored.
        Primitive p;
        p.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
        p.normals.assign(6, glm::vec3(0, 0, 1));
        p.texcoords0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}, {0, 1}, {0, 0}};
        p.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
        QVERIFY(TangentGenerator::generate(p));
        QVERIFY(p.positions.size() > 6); // vertices 1 and 2 serve both sides: split
        for (std::size_t c = 0; c < 6; ++c)
            QCOMPARE(p.tangents[p.indices[c]].w, 1.0f);
        for (std::size_t c = 6; c < 12; ++c)
            QCOMPARE(p.tangents[p.indices[c]].w, -1.0f);
        // Both halves point their tangent along +U of their own mapping.
        QVERIFY(p.tangents[p.indices[0]].x > 0.99f);
        QVERIFY(p.tangents[p.indices[7]].x < -0.99f);
    }

    void splitKeepsSkinAndMorphAttributesInStep()
    {
        Primitive p;
        p.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
        p.normals.assign(6, glm::vec3(0, 0, 1));
        p.texcoords0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}, {0, 1}, {0, 0}};
        p.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
        for (unsigned v = 0; v < 6; ++v) {
            p.joints0.push_back(glm::uvec4(v, 0, 0, 0));
            p.weights0.push_back(glm::vec4(1, 0, 0, 0));
        }
        MorphTarget t;
        for (int v = 0; v < 6; ++v)
            t.positions.push_back(glm::vec3(0, 0, float(v)));
        p.targets.push_back(t);
        QVERIFY(TangentGenerator::generate(p));
        QVERIFY(p.positions.size() > 6);
        QCOMPARE(p.joints0.size(), p.positions.size());
        QCOMPARE(p.weights0.size(), p.positions.size());
        QCOMPARE(p.targets[0].positions.size(), p.positions.size());
        // A split vertex is a copy of the one it splits: same joint, same morph offset.
        for (std::size_t c = 0; c < p.indices.size(); ++c) {
            const std::uint32_t v = p.indices[c];
            QCOMPARE(p.targets[0].positions[v].z, float(p.joints0[v].x));
            QCOMPARE(p.positions[v], p.positions[p.joints0[v].x]);
        }
    }

    void degenerateUvsGiveFiniteTangents()
    {
        Primitive p;
        p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        p.normals.assign(3, glm::vec3(0, 0, 1));
        p.texcoords0.assign(3, glm::vec2(0.5f)); // all corners on one UV point
        p.indices = {0, 1, 2};
        QVERIFY(TangentGenerator::generate(p));
        for (const glm::vec4& t : p.tangents) {
            QVERIFY(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
            QVERIFY(std::abs(glm::length(glm::vec3(t)) - 1.0f) < 1e-4f);
            QVERIFY(std::abs(t.z) < 1e-4f); // perpendicular to the normal
        }
        Primitive noUv = p;
        noUv.texcoords0.clear();
        noUv.tangents.clear();
        QVERIFY(!TangentGenerator::generate(noUv));
        QVERIFY(noUv.tangents.empty());
    }
};

QTEST_GUILESS_MAIN(TangentGeneratorTest)
#include "TangentGeneratorTest.moc"
