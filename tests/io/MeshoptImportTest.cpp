// EXT_meshopt_compression: gltfpack (Debian's) writes the same scene uncompressed, compressed
// (-c: lossless byte codecs) and highly compressed (-cc: adds lossy octahedral/quaternion/exponential
// filters). Lucent must read the -c file exactly as the uncompressed one, the -cc file within the
// filters' precision, keep every triangle of the original, and save it back plain.
#include "GltfWriterForTests.h"
#include "io/GlbContainer.h"
#include "io/GltfExporter.h"
#include "io/GltfImporter.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <glm/geometric.hpp>

#include <array>

using namespace lucent;

namespace {

QString scenePath(const QString& rel) { return QStringLiteral(LUCENT_SCENES_DIR "/") + rel; }

bool gltfpack(const QString& in, const QString& out, const QStringList& options, QString* log)
{
    QProcess p;
    p.start(QStringLiteral(LUCENT_GLTFPACK), QStringList{"-i", in, "-o", out} + options);
    const bool ok = p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
    *log = QString::fromLocal8Bit(p.readAllStandardError());
    return ok && QFile::exists(out);
}

ImportResult load(const QString& path) { return GltfImporter::load(path.toStdString()); }

/// Largest difference between two scenes' vertex data, mesh by mesh; -1 when the layouts differ.
struct Deviation
{
    float position = 0; ///< absolute, in scene units
    float normalDot = 1; ///< smallest dot product between matching normals
    float normal = 0;    ///< largest absolute difference of a normal component
    bool sameLayout = true;
};

/// One triangle's corners, rotated so the lexicographically smallest position comes first:
/// meshopt's index codec may rotate a triangle (b, c, a), which keeps its winding, and an
/// importer that unshares vertices (flat normals) then orders them differently.
/// Triangles are then sorted, as gltfpack -cc reorders them for its codec.
struct Corner
{
    glm::vec3 position;
    glm::vec3 normal;
};

std::vector<std::array<Corner, 3>> canonicalTriangles(const Primitive& p)
{
    std::vector<std::array<Corner, 3>> out;
    const std::size_t n = p.indices.empty() ? p.positions.size() : p.indices.size();
    auto corner = [&](std::size_t i) {
        const std::uint32_t v = p.indices.empty() ? std::uint32_t(i) : p.indices[i];
        return Corner{p.positions[v], v < p.normals.size() ? p.normals[v] : glm::vec3(0)};
    };
    auto less = [](const glm::vec3& a, const glm::vec3& b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    };
    auto lessTriangle = [&](const std::array<Corner, 3>& a, const std::array<Corner, 3>& b) {
        for (int c = 0; c < 3; ++c)
            if (a[c].position != b[c].position)
                return less(a[c].position, b[c].position);
        // Same positions (two-sided copies): order by normal, which filtering barely moves.
        for (int c = 0; c < 3; ++c)
            if (a[c].normal != b[c].normal)
                return less(a[c].normal, b[c].normal);
        return false;
    };
    for (std::size_t t = 0; t + 2 < n; t += 3) {
        // The smallest of the three rotations, comparing whole corner sequences so that
        // triangles with repeated positions (degenerate ones) have one form too.
        std::array<Corner, 3> best = {corner(t), corner(t + 1), corner(t + 2)};
        std::array<Corner, 3> tri = best;
        for (int r = 0; r < 2; ++r) {
            std::rotate(tri.begin(), tri.begin() + 1, tri.end());
            if (lessTriangle(tri, best))
                best = tri;
        }
        out.push_back(best);
    }
    // gltfpack -cc orders triangles for its strip-friendly codec: compare them as a sorted set.
    std::sort(out.begin(), out.end(), lessTriangle);
    return out;
}

/// Largest differences between two scenes' triangles, primitive by primitive.
Deviation compareMeshes(const Scene& a, const Scene& b)
{
    Deviation d;
    if (a.meshes.size() != b.meshes.size())
        return {0, 1, 0, false};
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        const auto& pa = a.meshes[m].primitives;
        const auto& pb = b.meshes[m].primitives;
        if (pa.size() != pb.size())
            return {0, 1, 0, false};
        for (std::size_t p = 0; p < pa.size(); ++p) {
            const auto ta = canonicalTriangles(pa[p]);
            const auto tb = canonicalTriangles(pb[p]);
            if (ta.size() != tb.size())
                return {0, 1, 0, false};
            for (std::size_t t = 0; t < ta.size(); ++t)
                for (int c = 0; c < 3; ++c) {
                    const glm::vec3 delta = glm::abs(ta[t][c].position - tb[t][c].position);
                    d.position = std::max({d.position, delta.x, delta.y, delta.z});
                    const glm::vec3 normalDelta = glm::abs(ta[t][c].normal - tb[t][c].normal);
                    d.normal = std::max({d.normal, normalDelta.x, normalDelta.y, normalDelta.z});
                    if (glm::length(ta[t][c].normal) > 0 || glm::length(tb[t][c].normal) > 0)
                        d.normalDot = std::min(d.normalDot, glm::dot(ta[t][c].normal, tb[t][c].normal));
                }
        }
    }
    return d;
}

/// Largest difference between matching animation sampler values, relative to their size
/// (translations in centimetres and quaternions alike); q and -q are the same rotation.
float animationDeviation(const Scene& a, const Scene& b)
{
    float worst = 0;
    for (std::size_t i = 0; i < std::min(a.animations.size(), b.animations.size()); ++i) {
        const Animation& aa = a.animations[i];
        const Animation& ab = b.animations[i];
        if (aa.samplers.size() != ab.samplers.size())
            return 1e9f;
        std::vector<bool> rotation(aa.samplers.size(), false);
        for (const AnimationChannel& c : aa.channels)
            if (c.sampler >= 0 && c.path == AnimationPath::Rotation)
                rotation[std::size_t(c.sampler)] = true;
        for (std::size_t s = 0; s < aa.samplers.size(); ++s) {
            const auto& va = aa.samplers[s].values;
            const auto& vb = ab.samplers[s].values;
            if (va.size() != vb.size())
                return 1e9f;
            const std::size_t group = rotation[s] ? 4 : 1;
            for (std::size_t k = 0; k + group <= va.size(); k += group) {
                float same = 0, flipped = 0;
                for (std::size_t c = k; c < k + group; ++c) {
                    same = std::max(same, std::abs(va[c] - vb[c]) / std::max(1.0f, std::abs(va[c])));
                    flipped = std::max(flipped, std::abs(va[c] + vb[c]) / std::max(1.0f, std::abs(va[c])));
                }
                worst = std::max(worst, rotation[s] ? std::min(same, flipped) : same);
            }
        }
    }
    return worst;
}

/// The compressed test file with its JSON changed by `edit`.
QString editedGlb(const QString& source, const QString& target, const std::function<void(QJsonObject&)>& edit)
{
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly))
        return {};
    const QByteArray bytes = in.readAll();
    std::vector<unsigned char> glbBytes(bytes.begin(), bytes.end());
    GlbContainer glb;
    std::string error;
    if (!glb.parse(glbBytes, &error))
        return {};
    QJsonObject json = QJsonDocument::fromJson(QByteArray::fromStdString(glb.json())).object();
    edit(json);
    const std::vector<unsigned char> out = glb.withJson(QJsonDocument(json).toJson(QJsonDocument::Compact).toStdString());
    QFile f(target);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(reinterpret_cast<const char*>(out.data()), qint64(out.size()));
    return target;
}

} // namespace

class MeshoptImportTest : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_dishCompressed; ///< written by the first test, mutated by the hostile ones

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        if (QString(LUCENT_GLTFPACK).isEmpty())
            QFAIL("gltfpack is not installed (scripts/install-deps.sh installs it)");
    }

    void compressedEqualsPlain_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("iridescent-dish") << "iridescent-dish/IridescentDishWithOlives.glb";
        QTest::newRow("littlest-tokyo") << "littlest-tokyo/LittlestTokyo.glb";
        QTest::newRow("cesium-man") << "cesium-man/CesiumMan.glb";
        QTest::newRow("fox") << "fox/Fox.glb";
    }

    void compressedEqualsPlain()
    {
        QFETCH(QString, file);
        const QString original = scenePath(file);
        if (!QFile::exists(original))
            QSKIP(qPrintable("shared scene not present: " + original));
        const QString tag = QTest::currentDataTag();
        // Unquantized (-noq) files carry the original floats: -c must decode them bit for bit.
        const QString plainPath = m_dir.filePath(tag + ".noq.glb");
        const QString fastPath = m_dir.filePath(tag + ".noq.c.glb");
        // Quantized (KHR_mesh_quantization) and -cc: the lossy filters, in the .gltf + .bin container.
        const QString packedPath = m_dir.filePath(tag + ".q.glb");
        const QString smallPath = m_dir.filePath(tag + ".q.cc.gltf");
        QString log;
        QVERIFY2(gltfpack(original, plainPath, {"-noq"}, &log), qPrintable(log));
        QVERIFY2(gltfpack(original, fastPath, {"-noq", "-c"}, &log), qPrintable(log));
        QVERIFY2(gltfpack(original, packedPath, {}, &log), qPrintable(log));
        QVERIFY2(gltfpack(original, smallPath, {"-cc"}, &log), qPrintable(log));
        if (tag == "iridescent-dish")
            m_dishCompressed = fastPath;

        const ImportResult source = load(original);
        const ImportResult plain = load(plainPath);
        const ImportResult fast = load(fastPath);
        const ImportResult packed = load(packedPath);
        const ImportResult small = load(smallPath);
        for (const ImportResult* r : {&source, &plain, &fast, &packed, &small})
            QVERIFY2(r->ok, r->error.c_str());
        for (const ImportResult* r : {&fast, &small})
            QVERIFY(std::find(r->scene.extensionsUsed.begin(), r->scene.extensionsUsed.end(),
                              "EXT_meshopt_compression") != r->scene.extensionsUsed.end());

        // Every triangle of the original survives packing and decoding.
        const std::size_t triangles = source.scene.worldTriangleCount();
        for (const ImportResult* r : {&plain, &fast, &packed, &small})
            QCOMPARE(r->scene.worldTriangleCount(), triangles);

        // The byte codecs are lossless: the same triangles, normals and key frames exactly.
        const Deviation exact = compareMeshes(fast.scene, plain.scene);
        QVERIFY(exact.sameLayout);
        QCOMPARE(exact.position, 0.0f);
        QCOMPARE(exact.normal, 0.0f);
        QCOMPARE(animationDeviation(fast.scene, plain.scene), 0.0f);
        QVERIFY(fast.scene.skins == plain.scene.skins);

        // The filters are lossy within their bit depth (8-bit octahedral normals, 12-bit
        // quaternions, exponential floats); quantized positions use no filter and stay exact.
        const Deviation lossy = compareMeshes(small.scene, packed.scene);
        QVERIFY(lossy.sameLayout);
        QCOMPARE(lossy.position, 0.0f);
        QVERIFY2(lossy.normalDot > 0.98f, qPrintable(QString::number(lossy.normalDot)));
        const float keyError = animationDeviation(small.scene, packed.scene);
        QVERIFY2(keyError < 0.01f, qPrintable(QString::number(keyError)));

        // Saved back plain: no meshopt in the file, same scene when reopened.
        const QString saved = m_dir.filePath(tag + ".saved.glb");
        QCOMPARE(QString::fromStdString(GltfExporter::save(fast.scene, saved.toStdString())), QString());
        const ImportResult reopened = load(saved);
        QVERIFY2(reopened.ok, reopened.error.c_str());
        QVERIFY(std::find(reopened.scene.extensionsUsed.begin(), reopened.scene.extensionsUsed.end(),
                          "EXT_meshopt_compression") == reopened.scene.extensionsUsed.end());
        QCOMPARE(reopened.scene.worldTriangleCount(), triangles);
        QVERIFY(reopened.scene.meshes.size() == fast.scene.meshes.size());
    }

    void hostileCompressedFiles()
    {
        if (m_dishCompressed.isEmpty())
            QSKIP("needs the iridescent-dish file packed by compressedEqualsPlain");
        auto views = [](QJsonObject& json, const std::function<void(QJsonObject&)>& onExtension) {
            QJsonArray list = json["bufferViews"].toArray();
            for (int i = 0; i < list.size(); ++i) {
                QJsonObject view = list[i].toObject();
                QJsonObject exts = view["extensions"].toObject();
                if (!exts.contains("EXT_meshopt_compression"))
                    continue;
                QJsonObject ext = exts["EXT_meshopt_compression"].toObject();
                onExtension(ext);
                exts["EXT_meshopt_compression"] = ext;
                view["extensions"] = exts;
                list[i] = view;
                break; // the first compressed view is enough
            }
            json["bufferViews"] = list;
        };
        struct Case
        {
            const char* name;
            std::function<void(QJsonObject&)> edit;
            const char* expected;
        };
        const std::vector<Case> cases = {
            {"huge fallback", [](QJsonObject& j) {
                 QJsonArray b = j["buffers"].toArray();
                 QJsonObject fallback = b[1].toObject();
                 fallback["byteLength"] = 1.0e12;
                 b[1] = fallback;
                 j["buffers"] = b;
             }, "buffers[1]"},
            {"truncated stream", [&](QJsonObject& j) { views(j, [](QJsonObject& e) { e["byteLength"] = 7; }); },
             "cannot be decoded"},
            {"source outside buffer", [&](QJsonObject& j) { views(j, [](QJsonObject& e) { e["byteOffset"] = 1.0e9; }); },
             "exceed buffers["},
            {"bad stride", [&](QJsonObject& j) { views(j, [](QJsonObject& e) { e["byteStride"] = 6; }); },
             "bufferViews["},
            {"count overflows view", [&](QJsonObject& j) { views(j, [](QJsonObject& e) { e["count"] = 1.0e9; }); },
             "does not fit the buffer view"},
            {"unknown mode", [&](QJsonObject& j) { views(j, [](QJsonObject& e) { e["mode"] = "FANCY"; }); },
             "unknown mode"},
            {"negative count", [&](QJsonObject& j) { views(j, [](QJsonObject& e) { e["count"] = -3; }); },
             "bad count"},
        };
        for (const Case& c : cases) {
            const QString path = editedGlb(m_dishCompressed, m_dir.filePath(QString("hostile-%1.glb").arg(c.name)), c.edit);
            QVERIFY(!path.isEmpty());
            // The rewritten container is well formed: its header length is the file's size.
            QFile written(path);
            QVERIFY(written.open(QIODevice::ReadOnly));
            const QByteArray bytes = written.readAll();
            const quint32 length = quint32(quint8(bytes[8])) | quint32(quint8(bytes[9])) << 8 |
                                   quint32(quint8(bytes[10])) << 16 | quint32(quint8(bytes[11])) << 24;
            QCOMPARE(qint64(length), qint64(bytes.size()));
            const ImportResult r = load(path);
            QVERIFY2(!r.ok, c.name);
            QVERIFY2(QString::fromStdString(r.error).contains(c.expected),
                     qPrintable(QString("%1: %2").arg(c.name, QString::fromStdString(r.error))));
        }
    }
};

QTEST_GUILESS_MAIN(MeshoptImportTest)
#include "MeshoptImportTest.moc"
