// The repairs behind "every saved file passes the glTF-Validator", checked without the validator:
// each broken value comes out conforming, and conforming data is left exactly as it was.
#include "document/MeshShapes.h"
#include "io/GltfConformance.h"

#include <QTest>

#include <cmath>

using namespace lucent;

namespace {
Primitive triangle()
{
    Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    p.normals.assign(3, glm::vec3(0, 0, 1));
    p.indices = {0, 1, 2};
    return p;
}
} // namespace

class GltfConformanceTest : public QObject
{
    Q_OBJECT
private slots:
    void conformingDataIsLeftAlone()
    {
        Primitive p = shapes::sphere(1.0f, 16, 8);
        QVERIFY(!GltfConformance::repaired(p, nullptr).has_value());
        const std::vector<float> times = {0.0f, 0.5f, 1.0f};
        QCOMPARE(GltfConformance::increasingTimes(times), times);
    }

    void zeroNormalTakesTheFaceNormalAndLongOnesAreShortened()
    {
        Primitive p = triangle();
        p.normals[0] = glm::vec3(0.0f);
        p.normals[1] = glm::vec3(0, 0, 3);
        p.normals[2] = glm::vec3(NAN, 0, 0);
        std::optional<Primitive> r = GltfConformance::repaired(p, nullptr);
        QVERIFY(r.has_value());
        for (const glm::vec3& n : r->normals)
            QCOMPARE(n, glm::vec3(0, 0, 1));
        QVERIFY(!GltfConformance::repaired(*r, nullptr).has_value()); // a second pass changes nothing
    }

    void tangentsBecomeUnitWithASign()
    {
        Primitive p = triangle();
        p.tangents = {{0.0004f, 0, 0, 1}, {0, 0, 0, 0}, {2, 0, 0, -0.5f}};
        std::optional<Primitive> r = GltfConformance::repaired(p, nullptr);
        QVERIFY(r.has_value());
        for (const glm::vec4& t : r->tangents) {
            QVERIFY(std::abs(glm::length(glm::vec3(t)) - 1.0f) < 1e-6f);
            QVERIFY(std::abs(glm::dot(glm::vec3(t), r->normals[0])) < 1e-6f);
        }
        QCOMPARE(r->tangents[0].w, 1.0f);
        QCOMPARE(r->tangents[1].w, 1.0f);
        QCOMPARE(r->tangents[2].w, -1.0f);
    }

    void weightsSumToOneAndUnusedJointsAreZero()
    {
        Primitive p = triangle();
        p.joints0 = {{1, 2, 3, 4}, {5, 6, 0, 0}, {7, 0, 0, 0}};
        p.weights0 = {{0.5f, 0.3f, 0.2001f, 0.0f}, {0.0f, 0.0f, 0.0f, 0.0f}, {0.25f, 0.25f, 0.0f, 0.0f}};
        std::optional<Primitive> r = GltfConformance::repaired(p, nullptr);
        QVERIFY(r.has_value());
        for (const glm::vec4& w : r->weights0) {
            // The validator sums in float and allows 2e-7 per weight.
            float sum = 0.0f;
            for (int c = 0; c < 4; ++c)
                sum += w[c];
            QVERIFY2(std::abs(double(sum) - 1.0) <= 8e-7, qPrintable(QString::number(double(sum), 'g', 10)));
        }
        QCOMPARE(r->joints0[0], glm::uvec4(1, 2, 3, 0)); // the zero weight no longer names joint 4
        QCOMPARE(r->weights0[1], glm::vec4(1, 0, 0, 0)); // no influence at all: the first joint
        QCOMPARE(r->weights0[2], glm::vec4(0.5f, 0.5f, 0, 0));
        QVERIFY(!GltfConformance::repaired(*r, nullptr).has_value());
    }

    void clearcoatNormalMapGetsTangents()
    {
        Primitive p = shapes::plane({1.0f, 1.0f});
        p.tangents.clear();
        Material m;
        m.clearcoat = MaterialClearcoat{};
        QVERIFY(!GltfConformance::repaired(p, &m).has_value()); // no map: no tangent space needed
        m.clearcoat->normalTexture.texture = 0;
        std::optional<Primitive> r = GltfConformance::repaired(p, &m);
        QVERIFY(r.has_value());
        QCOMPARE(r->tangents.size(), r->positions.size());
    }

    void repeatedKeyTimesMoveUpByTheSmallestStep()
    {
        const std::vector<float> t = GltfConformance::increasingTimes({0.0f, 1.0f, 1.0f, 1.0f, 2.0f});
        QCOMPARE(t.size(), std::size_t(5));
        QVERIFY(t[1] < t[2] && t[2] < t[3] && t[3] < t[4]);
        QCOMPARE(t[2], std::nextafter(1.0f, 2.0f));
        QCOMPARE(GltfConformance::increasingTimes(t), t);
    }
};

QTEST_GUILESS_MAIN(GltfConformanceTest)
#include "GltfConformanceTest.moc"
