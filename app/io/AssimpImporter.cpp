#include "AssimpImporter.h"

#include "ConfinedIOSystem.h"
#include "ImageDecoder.h"
#include "SceneImages.h"
#include "GltfConformance.h"
#include "TangentGenerator.h"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>

namespace lucent {

namespace fs = std::filesystem;

namespace {

/// Converts one aiScene; owns the texture cache so each file is decoded once.
class Converter
{
public:
    Converter(const aiScene& ai, const fs::path& folder, ConfinedIOSystem& io, ImportResult& out)
        : m_ai(ai), m_folder(folder), m_io(io), m_out(out), m_scene(out.scene)
    {
    }

    void run()
    {
        for (unsigned i = 0; i < m_ai.mNumMaterials; ++i)
            m_scene.materials.push_back(convertMaterial(*m_ai.mMaterials[i]));
        for (unsigned i = 0; i < m_ai.mNumMeshes; ++i)
            m_meshPrimitives.push_back(convertMesh(*m_ai.mMeshes[i]));
        for (unsigned i = 0; i < m_ai.mNumLights; ++i)
            m_lightsByNode[m_ai.mLights[i]->mName.C_Str()] = convertLight(*m_ai.mLights[i]);
        for (unsigned i = 0; i < m_ai.mNumCameras; ++i)
            m_camerasByNode[m_ai.mCameras[i]->mName.C_Str()] = convertCamera(*m_ai.mCameras[i]);
        if (m_ai.mRootNode)
            addNode(*m_ai.mRootNode, kNoNode);
        for (const auto& [node, list] : m_boneMeshLists)
            convertSkin(node, list);
        for (unsigned i = 0; i < m_ai.mNumAnimations; ++i)
            convertAnimation(*m_ai.mAnimations[i]);
    }

    /// Node animations (translation, rotation, scale keys) become glTF LINEAR samplers in seconds.
    /// Channels name nodes; a name that is not in the scene is skipped with a warning.
    void convertAnimation(const aiAnimation& src)
    {
        Animation anim;
        anim.name = src.mName.length ? src.mName.C_Str() : "Animation " + std::to_string(m_scene.animations.size());
        // Assimp leaves the rate 0 where the file has none; 25 ticks a second is its own default.
        const double ticksPerSecond = src.mTicksPerSecond > 0.0 ? src.mTicksPerSecond : 25.0;
        auto addSampler = [&](NodeId node, AnimationPath path, int components, unsigned count, auto&& key) {
            AnimationSampler sampler;
            sampler.components = components;
            double last = -1.0;
            for (unsigned k = 0; k < count; ++k) {
                const auto [time, value] = key(k);
                const double t = time / ticksPerSecond;
                if (!std::isfinite(t) || t <= last) // keys must increase; repeated ones are dropped
                    continue;
                last = t;
                sampler.times.push_back(float(t));
                sampler.values.insert(sampler.values.end(), value.begin(), value.begin() + components);
            }
            if (sampler.times.empty())
                return;
            anim.samplers.push_back(std::move(sampler));
            anim.channels.push_back(AnimationChannel{int(anim.samplers.size()) - 1, node, path});
        };
        for (unsigned c = 0; c < src.mNumChannels; ++c) {
            const aiNodeAnim& ch = *src.mChannels[c];
            const auto it = m_nodeByName.find(ch.mNodeName.C_Str());
            if (it == m_nodeByName.end()) {
                m_out.warnings.push_back("animation \"" + anim.name + "\" names node \"" + ch.mNodeName.C_Str() +
                                         "\", which is not in the scene: channel skipped");
                continue;
            }
            using Value = std::array<float, 4>;
            addSampler(it->second, AnimationPath::Translation, 3, ch.mNumPositionKeys, [&](unsigned k) {
                const aiVectorKey& key = ch.mPositionKeys[k];
                return std::pair{key.mTime, Value{key.mValue.x, key.mValue.y, key.mValue.z, 0.0f}};
            });
            addSampler(it->second, AnimationPath::Rotation, 4, ch.mNumRotationKeys, [&](unsigned k) {
                const aiQuatKey& key = ch.mRotationKeys[k];
                glm::quat q = glm::normalize(glm::quat(key.mValue.w, key.mValue.x, key.mValue.y, key.mValue.z));
                return std::pair{key.mTime, Value{q.x, q.y, q.z, q.w}}; // glTF order: x, y, z, w
            });
            addSampler(it->second, AnimationPath::Scale, 3, ch.mNumScalingKeys, [&](unsigned k) {
                const aiVectorKey& key = ch.mScalingKeys[k];
                return std::pair{key.mTime, Value{key.mValue.x, key.mValue.y, key.mValue.z, 0.0f}};
            });
        }
        if (src.mNumMorphMeshChannels > 0 || src.mNumMeshChannels > 0)
            m_out.warnings.push_back("animation \"" + anim.name + "\": morph and mesh channels are not imported");
        if (!anim.channels.empty())
            m_scene.animations.push_back(std::move(anim));
    }

private:
    // ---- materials and textures --------------------------------------------------------------

    int texture(const aiMaterial& m, aiTextureType type)
    {
        aiString path;
        if (m.GetTexture(type, 0, &path) != AI_SUCCESS || path.length == 0)
            return -1;
        std::string key = path.C_Str();
        if (auto it = m_textureByPath.find(key); it != m_textureByPath.end())
            return it->second;
        Image img;
        std::vector<std::uint8_t> bytes;
        if (const aiTexture* embedded = m_ai.GetEmbeddedTexture(path.C_Str())) {
            if (embedded->mHeight != 0) {
                m_out.warnings.push_back("embedded uncompressed texture " + key + " skipped");
                return -1;
            }
            const auto* p = reinterpret_cast<const std::uint8_t*>(embedded->pcData);
            bytes.assign(p, p + embedded->mWidth);
            img.name = embedded->mFilename.C_Str();
        } else {
            std::string rel = key;
            std::replace(rel.begin(), rel.end(), '\\', '/');
            fs::path file = m_folder / rel;
            if (!m_io.Exists(file.string().c_str())) {
                m_out.warnings.push_back("texture \"" + key + "\" is missing or outside the scene's folder");
                m_textureByPath[key] = -1;
                return -1;
            }
            std::ifstream in(file, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
            img.uri = rel;
            img.name = file.stem().string();
        }
        const std::string format = imageFormat(bytes.data(), bytes.size(), fs::path(key).extension().string());
        const bool jpeg = format == "jpeg", png = format == "png";
        if (!jpeg && !png) {
            // Decoded now, not with the other images: it must become a PNG to be savable.
            std::string error;
            img.pixels = decodeImage(bytes.data(), bytes.size(), &error, format);
            if (!img.pixels)
                m_out.warnings.push_back("texture \"" + key + "\" cannot be decoded: " + error);
        }
        if (!jpeg && !png && img.pixels) {
            // glTF allows PNG and JPEG only: other formats (TGA, BMP, ...) are re-encoded as PNG.
            m_out.warnings.push_back("texture \"" + key + "\" is not PNG or JPEG: it will be saved as PNG");
            img.uri = fs::path(img.uri).replace_extension(".png").string();
            img.mimeType = "image/png";
            img.encoded = encodePng(*img.pixels);
        } else {
            img.mimeType = jpeg ? "image/jpeg" : "image/png";
            img.encoded = std::make_shared<const std::vector<std::uint8_t>>(std::move(bytes));
        }
        m_scene.images.push_back(std::move(img));
        m_scene.textures.push_back(Texture{key, int(m_scene.images.size()) - 1, -1, -1});
        int index = int(m_scene.textures.size()) - 1;
        m_textureByPath[key] = index;
        return index;
    }

    Material convertMaterial(const aiMaterial& src)
    {
        Material m;
        aiString name;
        if (src.Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
            m.name = name.C_Str();
        aiColor4D c;
        if (src.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS || src.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
            m.baseColorFactor = glm::vec4(c.r, c.g, c.b, 1.0f);
        float opacity = 1.0f;
        if (src.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity < 1.0f) {
            m.baseColorFactor.a = opacity;
            m.alphaMode = AlphaMode::Blend;
        }
        float metallic = 0.0f, roughness = 0.0f, shininess = 0.0f;
        m.metallicFactor = src.Get(AI_MATKEY_METALLIC_FACTOR, metallic) == AI_SUCCESS ? metallic : 0.0f;
        if (src.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness) == AI_SUCCESS)
            m.roughnessFactor = roughness;
        else if (src.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && shininess > 0.0f)
            // Phong exponent to GGX roughness: alpha^2 = 2 / (n + 2), roughness = sqrt(alpha).
            m.roughnessFactor = std::clamp(std::pow(2.0f / (shininess + 2.0f), 0.25f), 0.0f, 1.0f);
        else
            m.roughnessFactor = 0.8f;
        aiColor3D e;
        if (src.Get(AI_MATKEY_COLOR_EMISSIVE, e) == AI_SUCCESS)
            m.emissiveFactor = glm::vec3(e.r, e.g, e.b);
        int twoSided = 0;
        if (src.Get(AI_MATKEY_TWOSIDED, twoSided) == AI_SUCCESS)
            m.doubleSided = twoSided != 0;
        int base = texture(src, aiTextureType_BASE_COLOR);
        if (base < 0)
            base = texture(src, aiTextureType_DIFFUSE);
        m.baseColorTexture = TextureRef{base, 0};
        if (base >= 0 && m.baseColorFactor == glm::vec4(0, 0, 0, 1))
            m.baseColorFactor = glm::vec4(1.0f); // a black diffuse with a texture means "use the texture"
        int normal = texture(src, aiTextureType_NORMALS);
        m.normalTexture = TextureRef{normal, 0};
        m.emissiveTexture = TextureRef{texture(src, aiTextureType_EMISSIVE), 0};
        if (m.emissiveTexture.valid() && m.emissiveFactor == glm::vec3(0.0f))
            m.emissiveFactor = glm::vec3(1.0f);
        return m;
    }

    // ---- meshes, lights, cameras -------------------------------------------------------------

    Primitive convertMesh(const aiMesh& src)
    {
        Primitive p;
        p.positions.resize(src.mNumVertices);
        for (unsigned i = 0; i < src.mNumVertices; ++i)
            p.positions[i] = glm::vec3(src.mVertices[i].x, src.mVertices[i].y, src.mVertices[i].z);
        if (src.HasNormals()) {
            p.normals.resize(src.mNumVertices);
            for (unsigned i = 0; i < src.mNumVertices; ++i)
                p.normals[i] = glm::vec3(src.mNormals[i].x, src.mNormals[i].y, src.mNormals[i].z);
        }
        for (int set = 0; set < 2; ++set) {
            if (!src.HasTextureCoords(unsigned(set)))
                continue;
            auto& uv = set == 0 ? p.texcoords0 : p.texcoords1;
            uv.resize(src.mNumVertices);
            for (unsigned i = 0; i < src.mNumVertices; ++i)
                uv[i] = glm::vec2(src.mTextureCoords[set][i].x, src.mTextureCoords[set][i].y);
        }
        if (src.HasVertexColors(0)) {
            p.colors0.resize(src.mNumVertices);
            for (unsigned i = 0; i < src.mNumVertices; ++i) {
                const aiColor4D& c = src.mColors[0][i];
                p.colors0[i] = glm::vec4(c.r, c.g, c.b, c.a);
            }
        }
        const bool triangles = src.mPrimitiveTypes & aiPrimitiveType_TRIANGLE;
        p.mode = triangles ? PrimitiveMode::Triangles
                 : (src.mPrimitiveTypes & aiPrimitiveType_LINE) ? PrimitiveMode::Lines : PrimitiveMode::Points;
        const unsigned corners = triangles ? 3 : p.mode == PrimitiveMode::Lines ? 2 : 1;
        for (unsigned f = 0; f < src.mNumFaces; ++f) {
            const aiFace& face = src.mFaces[f];
            if (face.mNumIndices != corners)
                continue; // SortByPType leaves one kind per mesh; stray faces are dropped
            for (unsigned k = 0; k < corners; ++k)
                p.indices.push_back(face.mIndices[k]);
        }
        if (!triangles)
            m_out.warnings.push_back("mesh \"" + std::string(src.mName.C_Str()) + "\" has point or line primitives: kept, not rendered");
        p.material = int(src.mMaterialIndex) < int(m_scene.materials.size()) ? int(src.mMaterialIndex) : -1;
        return p;
    }

    int convertLight(const aiLight& src)
    {
        Light l;
        l.name = src.mName.C_Str();
        l.type = src.mType == aiLightSource_DIRECTIONAL ? Light::Type::Directional
                 : src.mType == aiLightSource_SPOT        ? Light::Type::Spot
                                                          : Light::Type::Point;
        glm::vec3 c(src.mColorDiffuse.r, src.mColorDiffuse.g, src.mColorDiffuse.b);
        float peak = std::max({c.r, c.g, c.b});
        l.intensity = peak > 0.0f ? peak : 1.0f;
        l.color = peak > 0.0f ? c / peak : glm::vec3(1.0f);
        if (l.type == Light::Type::Spot) {
            // Assimp stores full cone angles; glTF wants half angles, outer within (0, pi/2].
            l.outerConeAngle = std::clamp(0.5f * src.mAngleOuterCone, 1e-3f, 1.5707963f);
            l.innerConeAngle = std::clamp(0.5f * src.mAngleInnerCone, 0.0f, l.outerConeAngle);
        }
        m_scene.lights.push_back(l);
        return int(m_scene.lights.size()) - 1;
    }

    int convertCamera(const aiCamera& src)
    {
        Camera c;
        c.name = src.mName.C_Str();
        float aspect = src.mAspect > 0.0f ? src.mAspect : 1.0f;
        c.yfov = 2.0f * std::atan(std::tan(0.5f * src.mHorizontalFOV) / aspect);
        c.aspectRatio = src.mAspect;
        c.znear = src.mClipPlaneNear > 0.0f ? src.mClipPlaneNear : 0.05f;
        c.zfar = src.mClipPlaneFar;
        m_scene.cameras.push_back(c);
        return int(m_scene.cameras.size()) - 1;
    }

    // ---- skins -------------------------------------------------------------------------------

    /// Assimp's bones as a glTF skin. A bone's offset matrix takes mesh space to bone space in
    /// the bind pose, which is what an inverse bind matrix is; its name is the joint node. A node
    /// of several Assimp meshes gets one skin over all their bones, so the primitives of its one
    /// glTF mesh index the same joints. Vertices no bone moves follow the mesh's node: that node
    /// becomes a joint with an identity inverse bind matrix.
    void convertSkin(NodeId nodeId, const std::vector<unsigned>& list)
    {
        Node& node = m_scene.nodes[nodeId];
        if (auto it = m_skinByList.find(list); it != m_skinByList.end()) {
            node.skin = it->second;
            return;
        }
        Skin skin;
        skin.name = node.name;
        std::map<std::string, std::uint32_t> jointByBone;
        struct Influence { std::uint32_t joint; float weight; };
        std::vector<std::vector<std::vector<Influence>>> influences(list.size());
        std::optional<std::uint32_t> meshNodeJoint;
        for (std::size_t k = 0; k < list.size(); ++k) {
            const aiMesh& mesh = *m_ai.mMeshes[list[k]];
            influences[k].resize(mesh.mNumVertices);
            for (unsigned b = 0; b < mesh.mNumBones; ++b) {
                const aiBone& bone = *mesh.mBones[b];
                const std::string name = bone.mName.C_Str();
                auto joint = jointByBone.find(name);
                if (joint == jointByBone.end()) {
                    auto found = m_nodeByName.find(name);
                    if (found == m_nodeByName.end()) {
                        m_out.warnings.push_back("mesh \"" + std::string(mesh.mName.C_Str()) + "\": bone \"" + name +
                                                 "\" names no node; its weights are dropped");
                        continue;
                    }
                    joint = jointByBone.emplace(name, std::uint32_t(skin.joints.size())).first;
                    skin.joints.push_back(found->second);
                    skin.inverseBindMatrices.push_back(glm::transpose(glm::make_mat4(&bone.mOffsetMatrix.a1)));
                }
                for (unsigned w = 0; w < bone.mNumWeights; ++w) {
                    const aiVertexWeight& vw = bone.mWeights[w];
                    if (vw.mVertexId < mesh.mNumVertices && vw.mWeight > 0.0f && std::isfinite(vw.mWeight))
                        influences[k][vw.mVertexId].push_back({joint->second, vw.mWeight});
                }
            }
        }
        if (skin.joints.empty())
            return;
        Mesh& target = m_scene.meshes[std::size_t(node.mesh)];
        bool dropped = false;
        for (std::size_t k = 0; k < list.size() && k < target.primitives.size(); ++k) {
            Primitive& p = target.primitives[k];
            const std::size_t count = p.positions.size();
            const bool eight = std::any_of(influences[k].begin(), influences[k].end(),
                                           [](const auto& v) { return v.size() > 4; });
            p.joints0.assign(count, glm::uvec4(0));
            p.weights0.assign(count, glm::vec4(0.0f));
            p.joints1.assign(eight ? count : 0, glm::uvec4(0));
            p.weights1.assign(eight ? count : 0, glm::vec4(0.0f));
            for (std::size_t v = 0; v < count && v < influences[k].size(); ++v) {
                auto& inf = influences[k][v];
                if (inf.empty()) {
                    if (!meshNodeJoint) {
                        meshNodeJoint = std::uint32_t(skin.joints.size());
                        skin.joints.push_back(nodeId);
                        skin.inverseBindMatrices.push_back(glm::mat4(1.0f));
                    }
                    inf.push_back({*meshNodeJoint, 1.0f});
                }
                // The strongest eight, normalised: glTF wants weights that sum to one.
                std::stable_sort(inf.begin(), inf.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
                dropped |= inf.size() > 8;
                inf.resize(std::min<std::size_t>(inf.size(), 8));
                float sum = 0.0f;
                for (const Influence& i : inf)
                    sum += i.weight;
                for (std::size_t i = 0; i < inf.size(); ++i) {
                    auto& joints = i < 4 ? p.joints0[v] : p.joints1[v];
                    auto& weights = i < 4 ? p.weights0[v] : p.weights1[v];
                    joints[int(i % 4)] = inf[i].joint;
                    weights[int(i % 4)] = inf[i].weight / sum;
                }
            }
        }
        if (dropped)
            m_out.warnings.push_back("mesh \"" + target.name + "\": vertices with more than 8 bone influences keep the strongest 8");
        m_scene.skins.push_back(std::move(skin));
        node.skin = int(m_scene.skins.size()) - 1;
        m_skinByList[list] = node.skin;
    }

    // ---- nodes -------------------------------------------------------------------------------

    /// glTF nodes carry one mesh: a node with several Assimp meshes gets one Mesh of several
    /// primitives, shared by every node with the same list.
    int meshFor(const aiNode& n)
    {
        std::vector<unsigned> list(n.mMeshes, n.mMeshes + n.mNumMeshes);
        if (list.empty())
            return -1;
        if (auto it = m_meshByList.find(list); it != m_meshByList.end())
            return it->second;
        Mesh mesh;
        mesh.name = n.mNumMeshes == 1 ? m_ai.mMeshes[list[0]]->mName.C_Str() : n.mName.C_Str();
        for (unsigned i : list)
            if (i < m_meshPrimitives.size())
                mesh.primitives.push_back(m_meshPrimitives[i]);
        m_scene.meshes.push_back(std::move(mesh));
        int index = int(m_scene.meshes.size()) - 1;
        m_meshByList[list] = index;
        return index;
    }

    void addNode(const aiNode& src, NodeId parent)
    {
        Node n;
        n.id = m_scene.nextNodeId++;
        n.name = src.mName.length ? src.mName.C_Str() : "Node " + std::to_string(n.id);
        glm::mat4 m = glm::transpose(glm::make_mat4(&src.mTransformation.a1)); // aiMatrix4x4 is row-major
        glm::vec3 skew;
        glm::vec4 persp;
        if (!glm::decompose(m, n.transform.scale, n.transform.rotation, n.transform.translation, skew, persp)) {
            m_out.warnings.push_back("node \"" + n.name + "\" has a singular transform; using identity");
            n.transform = Transform{};
        }
        n.transform.rotation = glm::normalize(n.transform.rotation);
        n.mesh = meshFor(src);
        if (n.mesh >= 0 && std::any_of(src.mMeshes, src.mMeshes + src.mNumMeshes,
                                       [&](unsigned i) { return i < m_ai.mNumMeshes && m_ai.mMeshes[i]->mNumBones > 0; }))
            m_boneMeshLists.emplace_back(n.id, std::vector<unsigned>(src.mMeshes, src.mMeshes + src.mNumMeshes));
        if (auto it = m_lightsByNode.find(src.mName.C_Str()); it != m_lightsByNode.end())
            n.light = it->second;
        if (auto it = m_camerasByNode.find(src.mName.C_Str()); it != m_camerasByNode.end())
            n.camera = it->second;
        n.parent = parent;
        m_scene.nodes[n.id] = n;
        m_nodeByName.emplace(src.mName.C_Str(), n.id); // the first of equal names, as animations find them
        (parent == kNoNode ? m_scene.roots : m_scene.nodes[parent].children).push_back(n.id);
        for (unsigned i = 0; i < src.mNumChildren; ++i)
            addNode(*src.mChildren[i], n.id);
    }

    const aiScene& m_ai;
    fs::path m_folder;
    ConfinedIOSystem& m_io;
    ImportResult& m_out;
    Scene& m_scene;
    std::vector<Primitive> m_meshPrimitives;
    std::map<std::vector<unsigned>, int> m_meshByList;
    std::map<std::string, int> m_textureByPath;
    std::map<std::string, int> m_lightsByNode, m_camerasByNode;
    std::map<std::string, NodeId> m_nodeByName;
    std::vector<std::pair<NodeId, std::vector<unsigned>>> m_boneMeshLists; ///< skinned nodes, their meshes
    std::map<std::vector<unsigned>, int> m_skinByList;
};

} // namespace

bool AssimpImporter::canRead(const std::string& path)
{
    Assimp::Importer importer;
    return importer.IsExtensionSupported(fs::path(path).extension().string());
}

ImportResult AssimpImporter::load(const std::string& path, ImageDecoding images)
{
    ImportResult result;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        result.error = "\"" + path + "\" does not exist or is not a file";
        return result;
    }
    const fs::path folder = fs::absolute(path).parent_path();
    Assimp::Importer importer;
    auto* io = new ConfinedIOSystem(folder, fs::absolute(path).string()); // the importer owns it
    importer.SetIOHandler(io);
    // glTF's conventions: triangles, UV origin top left, one primitive kind per mesh.
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                           aiProcess_SortByPType | aiProcess_FlipUVs | aiProcess_ValidateDataStructure |
                           aiProcess_FindInvalidData;
    const aiScene* ai = importer.ReadFile(fs::absolute(path).string(), flags);
    if (!ai || !ai->mRootNode || (ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
        result.error = "cannot open \"" + fs::path(path).filename().string() + "\": " + importer.GetErrorString();
        for (const std::string& r : io->refused())
            result.error += "\nrefused to read \"" + r + "\": outside the scene's folder";
        return result;
    }
    Converter(*ai, folder, *io, result).run();
    for (Mesh& m : result.scene.meshes)
        for (Primitive& p : m.primitives)
            if (p.tangents.empty() && p.material >= 0 && result.scene.materials[p.material].normalTexture.valid())
                TangentGenerator::generate(p);
    GltfConformance::repair(result.scene); // as the glTF importer does
    for (const std::string& r : io->refused())
        result.warnings.push_back("refused to read \"" + r + "\": outside the scene's folder");
    if (images == ImageDecoding::Now)
        SceneImages::decodeAll(result.scene, &result.warnings);
    result.ok = true;
    return result;
}

} // namespace lucent
