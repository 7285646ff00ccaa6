// Bones from other formats (FBX, X, MD5, Collada through Assimp) become glTF skins. The check is
// independent of Lucent's skinning code: the skeleton is bent (every bone node rotated), then
// each vertex's world position is computed from Assimp's own data by Assimp's definition
// (sum over bones of weight * bone global * offset matrix * vertex; a vertex no bone moves follows
// its mesh's node) and compared with what Lucent draws. In the bind pose every bone's
// global * offset is the mesh node's transform, so an unbent skeleton would hide wrong weights.
#include "GltfWriterForTests.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfExporter.h"
#include "io/SceneImporter.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <QTemporaryDir>
#include <QTest>

#include <functional>
#include <map>

using namespace lucent;

namespace {
const QString kModels = QStringLiteral("/usr/share/assimp/models/");

glm::mat4 toGlm(const aiMatrix4x4& m) { return glm::transpose(glm::make_mat4(&m.a1)); }

/// The bend applied to bone k (in depth-first order): a few degrees about a tilted axis.
glm::quat bend(int k) { return glm::angleAxis(0.15f + 0.05f * float(k % 5), glm::normalize(glm::vec3(1, 2, 3))); }

/// Assimp's nodes in depth-first order, which is the order Lucent gives them ids.
void depthFirst(const aiNode* n, std::vector<const aiNode*>& out)
{
    out.push_back(n);
    for (unsigned i = 0; i < n->mNumChildren; ++i)
        depthFirst(n->mChildren[i], out);
}
} // namespace

class AssimpSkinTest : public QObject
{
    Q_OBJECT
private slots:
    void bonesBecomeASkinThatBendsLikeAssimpSays_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("fbx huesitos") << "FBX/huesitos.fbx";
        QTest::newRow("fbx animation_with_skeleton") << "FBX/animation_with_skeleton.fbx";
        QTest::newRow("x BCN_Epileptic (3 meshes)") << "X/BCN_Epileptic.X";
        QTest::newRow("md5 SimpleCube") << "MD5/SimpleCube.md5mesh";
    }

    void bonesBecomeASkinThatBendsLikeAssimpSays()
    {
        QFETCH(QString, file);
        const std::string path = (kModels + file).toStdString();
        ImportResult r = SceneImporter::load(path);
        QVERIFY2(r.ok, r.error.c_str());
        Scene& scene = r.scene;
        QVERIFY(!scene.skins.empty());

        // Same file, same post-processing as the importer: vertices in the same order.
        Assimp::Importer importer;
        const aiScene* ai = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                        aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                                                        aiProcess_FlipUVs | aiProcess_ValidateDataStructure |
                                                        aiProcess_FindInvalidData);
        QVERIFY(ai && ai->mRootNode);
        std::vector<const aiNode*> aiNodes;
        depthFirst(ai->mRootNode, aiNodes);
        const std::vector<NodeId> ids = scene.depthFirst();
        QCOMPARE(ids.size(), aiNodes.size());

        // Bend: every node some bone names is rotated, on both sides alike. The reference uses the
        // node transforms as Lucent decomposed them (node import is tested elsewhere).
        std::map<std::string, int> boneIndex;
        for (unsigned m = 0; m < ai->mNumMeshes; ++m)
            for (unsigned b = 0; b < ai->mMeshes[m]->mNumBones; ++b)
                boneIndex.emplace(ai->mMeshes[m]->mBones[b]->mName.C_Str(), 0);
        std::map<const aiNode*, glm::mat4> local;
        int bent = 0;
        for (std::size_t k = 0; k < aiNodes.size(); ++k) {
            Node& n = scene.nodes.at(ids[k]);
            QCOMPARE(n.name.empty() ? std::string() : n.name, std::string(aiNodes[k]->mName.length ? aiNodes[k]->mName.C_Str() : n.name));
            if (boneIndex.count(aiNodes[k]->mName.C_Str())) {
                n.transform.rotation = bend(bent) * n.transform.rotation;
                ++bent;
            }
            local[aiNodes[k]] = n.transform.matrix();
        }
        QVERIFY(bent > 0);
        std::function<glm::mat4(const aiNode*)> global = [&](const aiNode* n) {
            return n->mParent ? global(n->mParent) * local[n] : local[n];
        };
        std::map<std::string, const aiNode*> byName;
        for (const aiNode* n : aiNodes)
            byName.emplace(n->mName.C_Str(), n);

        const RenderScene rs = RenderSceneBuilder::build(scene);
        std::size_t compared = 0;
        float worst = 0.0f;
        for (std::size_t k = 0; k < aiNodes.size(); ++k) {
            const aiNode* an = aiNodes[k];
            if (an->mNumMeshes == 0)
                continue;
            const bool skinned = std::any_of(an->mMeshes, an->mMeshes + an->mNumMeshes,
                                             [&](unsigned i) { return ai->mMeshes[i]->mNumBones > 0; });
            if (!skinned)
                continue;
            auto copy = rs.nodeMeshes.find(ids[k]);
            QVERIFY2(copy != rs.nodeMeshes.end(), an->mName.C_Str());
            const RenderMesh& mesh = rs.meshes[copy->second];
            QCOMPARE(mesh.primitiveCount, an->mNumMeshes);
            for (unsigned p = 0; p < an->mNumMeshes; ++p) {
                const aiMesh& am = *ai->mMeshes[an->mMeshes[p]];
                std::vector<glm::vec3> expected(am.mNumVertices, glm::vec3(0.0f));
                std::vector<float> weight(am.mNumVertices, 0.0f);
                for (unsigned b = 0; b < am.mNumBones; ++b) {
                    const aiBone& bone = *am.mBones[b];
                    const glm::mat4 m = global(byName.at(bone.mName.C_Str())) * toGlm(bone.mOffsetMatrix);
                    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
                        const aiVertexWeight& vw = bone.mWeights[w];
                        const aiVector3D& v = am.mVertices[vw.mVertexId];
                        expected[vw.mVertexId] += vw.mWeight * glm::vec3(m * glm::vec4(v.x, v.y, v.z, 1.0f));
                        weight[vw.mVertexId] += vw.mWeight;
                    }
                }
                const glm::mat4 meshNode = global(an);
                const RenderPrimitive& prim = rs.primitives[mesh.firstPrimitive + p];
                float scale = 1e-3f;
                for (unsigned v = 0; v < am.mNumVertices; ++v) {
                    const aiVector3D& src = am.mVertices[v];
                    expected[v] = weight[v] > 0.0f ? expected[v] / weight[v]
                                                   : glm::vec3(meshNode * glm::vec4(src.x, src.y, src.z, 1.0f));
                    scale = std::max(scale, glm::length(expected[v]));
                }
                for (unsigned v = 0; v < am.mNumVertices; ++v) {
                    const glm::vec3 got = rs.vertices[std::size_t(prim.baseVertex) + v].position;
                    worst = std::max(worst, glm::length(got - expected[v]) / scale);
                    ++compared;
                }
            }
        }
        QVERIFY(compared > 0);
        QVERIFY2(worst < 1e-4f, qPrintable(QString("worst relative vertex error %1 over %2 vertices").arg(worst).arg(compared)));

        // Valid glTF skins: weights sum to one, joints inside the skin; saved and reopened equal.
        for (const Mesh& m : r.scene.meshes)
            for (const Primitive& p : m.primitives)
                for (std::size_t v = 0; v < p.weights0.size(); ++v) {
                    float sum = p.weights0[v].x + p.weights0[v].y + p.weights0[v].z + p.weights0[v].w;
                    if (!p.weights1.empty())
                        sum += p.weights1[v].x + p.weights1[v].y + p.weights1[v].z + p.weights1[v].w;
                    QVERIFY(std::abs(sum - 1.0f) < 1e-5f);
                }
        QTemporaryDir dir;
        const std::string out = dir.filePath("skinned.glb").toStdString();
        std::string err = GltfExporter::save(r.scene, out);
        QVERIFY2(err.empty(), err.c_str());
        ImportResult again = SceneImporter::load(out);
        QVERIFY2(again.ok, again.error.c_str());
        QVERIFY2(again.scene.equivalent(r.scene), firstDifference(r.scene, again.scene).c_str());
    }
};

QTEST_GUILESS_MAIN(AssimpSkinTest)
#include "AssimpSkinTest.moc"
