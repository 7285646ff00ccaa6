#include "DefaultScene.h"

#include "MeshShapes.h"

#include "io/ImageDecoder.h"

#include <glm/gtc/quaternion.hpp>

namespace lucent {

namespace {

/// A soft two-tone checker, encoded as PNG so the scene saves like any imported one.
Image checkerImage()
{
    auto px = std::make_shared<ImagePixels>();
    px->width = px->height = 256;
    px->rgba.resize(256 * 256 * 4);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            bool dark = ((x / 32) + (y / 32)) % 2 == 1;
            std::uint8_t v = dark ? 150 : 225;
            std::uint8_t* p = &px->rgba[std::size_t(y * 256 + x) * 4];
            p[0] = v;
            p[1] = std::uint8_t(v * 0.96f);
            p[2] = std::uint8_t(v * 0.9f);
            p[3] = 255;
        }
    Image img;
    img.name = "checker";
    img.uri = "checker.png";
    img.mimeType = "image/png";
    img.encoded = encodePng(*px);
    img.pixels = px;
    return img;
}

Material material(const char* name, glm::vec3 color, float metallic, float roughness)
{
    Material m;
    m.name = name;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.metallicFactor = metallic;
    m.roughnessFactor = roughness;
    return m;
}

} // namespace

Scene makeDefaultScene()
{
    Scene s;
    s.images.push_back(checkerImage());
    s.samplers.push_back(Sampler{9729, 9987, 10497, 10497}); // linear, trilinear, repeat
    s.textures.push_back(Texture{"checker", 0, 0, -1});

    Material floor = material("Floor", {1.0f, 1.0f, 1.0f}, 0.0f, 0.8f);
    floor.baseColorTexture = TextureRef{0, 0};
    s.materials = {floor,
                   material("Plaster", {0.8f, 0.78f, 0.74f}, 0.0f, 0.9f),
                   material("Terracotta", {0.75f, 0.28f, 0.18f}, 0.0f, 0.7f),
                   material("Sage", {0.35f, 0.55f, 0.38f}, 0.0f, 0.7f),
                   material("Gold", {1.0f, 0.78f, 0.34f}, 1.0f, 0.25f),
                   material("Blue plastic", {0.12f, 0.25f, 0.7f}, 0.0f, 0.35f),
                   material("Marble", {0.9f, 0.9f, 0.88f}, 0.0f, 0.15f)};
    Material lamp = material("Lamp", {1.0f, 0.9f, 0.7f}, 0.0f, 0.5f);
    lamp.emissiveFactor = glm::vec3(1.0f, 0.85f, 0.6f);
    lamp.emissiveStrength = 4.0f;
    s.materials.push_back(lamp);

    auto addMesh = [&](const char* name, Primitive p, int materialIndex) {
        p.material = materialIndex;
        Mesh m;
        m.name = name;
        m.primitives.push_back(std::move(p));
        s.meshes.push_back(std::move(m));
        return int(s.meshes.size()) - 1;
    };
    int floorMesh = addMesh("Floor", shapes::plane({8.0f, 8.0f}, 4.0f), 0);
    int backWall = addMesh("Back wall", shapes::box({8.0f, 4.0f, 0.2f}), 1);
    int leftWall = addMesh("Left wall", shapes::box({0.2f, 4.0f, 8.0f}), 2);
    int rightWall = addMesh("Right wall", shapes::box({0.2f, 4.0f, 8.0f}), 3);
    int ball = addMesh("Sphere", shapes::sphere(0.7f, 48, 24), 4);
    int cube = addMesh("Box", shapes::box({1.2f, 1.2f, 1.2f}), 5);
    int pillar = addMesh("Pillar", shapes::box({0.6f, 2.4f, 0.6f}), 6);
    int bulb = addMesh("Lamp", shapes::sphere(0.15f, 24, 12), 7);

    s.cameras.push_back(Camera{"Main camera", Camera::Type::Perspective, 0.75f, 0.0f, 0.05f, 100.0f});
    s.lights.push_back(Light{"Sun", Light::Type::Directional, {1.0f, 0.95f, 0.88f}, 4.0f});
    s.lights.push_back(Light{"Warm bulb", Light::Type::Point, {1.0f, 0.8f, 0.55f}, 6.0f, 0.0f});
    s.lights.push_back(Light{"Spot", Light::Type::Spot, {0.7f, 0.8f, 1.0f}, 30.0f, 0.0f, 0.2f, 0.45f});

    NodeId room = 0;
    auto addNode = [&](const char* name, NodeId parent, glm::vec3 t, glm::quat r = glm::quat(1, 0, 0, 0)) {
        Node n;
        n.id = s.nextNodeId++;
        n.name = name;
        n.transform.translation = t;
        n.transform.rotation = r;
        n.parent = parent;
        s.nodes[n.id] = n;
        (parent == kNoNode ? s.roots : s.nodes[parent].children).push_back(n.id);
        return n.id;
    };
    auto withMesh = [&](NodeId id, int mesh) { s.nodes[id].mesh = mesh; return id; };

    room = addNode("Room", kNoNode, {0, 0, 0});
    withMesh(addNode("Floor", room, {0, 0, 0}), floorMesh);
    withMesh(addNode("Back wall", room, {0, 2.0f, -4.1f}), backWall);
    withMesh(addNode("Left wall", room, {-4.1f, 2.0f, 0}), leftWall);
    withMesh(addNode("Right wall", room, {4.1f, 2.0f, 0}), rightWall);
    NodeId props = addNode("Props", kNoNode, {0, 0, 0});
    withMesh(addNode("Gold sphere", props, {-1.4f, 0.7f, 0.4f}), ball);
    withMesh(addNode("Blue box", props, {1.3f, 0.6f, -0.6f}, glm::angleAxis(glm::radians(25.0f), glm::vec3(0, 1, 0))), cube);
    withMesh(addNode("Marble pillar", props, {0.2f, 1.2f, -2.4f}), pillar);
    NodeId bulbNode = withMesh(addNode("Lamp", props, {2.2f, 2.6f, 1.2f}), bulb);
    s.nodes[bulbNode].light = 1;

    // The sun comes in from above, front left; the spot lights the pillar from the front right.
    NodeId sun = addNode("Sun", kNoNode, {0, 8, 0},
                         glm::quatLookAtRH(glm::normalize(glm::vec3(0.45f, -1.0f, -0.35f)), glm::vec3(0, 0, -1)));
    s.nodes[sun].light = 0;
    glm::vec3 spotPos(2.8f, 3.2f, 2.5f);
    NodeId spot = addNode("Spot", kNoNode, spotPos,
                          glm::quatLookAtRH(glm::normalize(glm::vec3(0.2f, 1.2f, -2.4f) - spotPos), glm::vec3(0, 1, 0)));
    s.nodes[spot].light = 2;
    glm::vec3 camPos(2.6f, 2.4f, 7.6f);
    NodeId cam = addNode("Camera", kNoNode, camPos,
                         glm::quatLookAtRH(glm::normalize(glm::vec3(0.0f, 1.0f, -0.8f) - camPos), glm::vec3(0, 1, 0)));
    s.nodes[cam].camera = 0;
    s.extensionsUsed = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};
    return s;
}

} // namespace lucent
