#include "SceneSnapshot.h"

#include "io/GltfExporter.h"

#include <glm/gtc/quaternion.hpp>

namespace lucent {

std::string SceneSnapshot::freeCameraName(const Scene& scene, const std::string& base)
{
    auto taken = [&](const std::string& name) {
        for (const auto& [id, node] : scene.nodes)
            if (node.name == name)
                return true;
        for (const Camera& c : scene.cameras)
            if (c.name == name)
                return true;
        return false;
    };
    std::string name = base;
    for (int n = 2; taken(name); ++n)
        name = base + " " + std::to_string(n);
    return name;
}

void SceneSnapshot::addViewCamera(Scene& scene, const RenderCamera& view, const std::string& name)
{
    Camera camera;
    camera.name = name;
    camera.type = view.orthographic ? Camera::Type::Orthographic : Camera::Type::Perspective;
    camera.yfov = view.yfov;
    camera.ymag = view.ymag;
    camera.znear = view.znear;
    camera.zfar = view.zfar;
    const glm::mat4 world = glm::inverse(view.view);
    Node node;
    node.id = scene.nextNodeId++;
    node.name = name;
    node.transform.translation = glm::vec3(world[3]);
    node.transform.rotation = glm::normalize(glm::quat_cast(glm::mat3(world)));
    node.camera = int(scene.cameras.size());
    scene.cameras.push_back(camera);
    scene.roots.push_back(node.id);
    scene.nodes.emplace(node.id, node);
}

std::string SceneSnapshot::write(const Scene& scene, const std::string& path)
{
    return GltfExporter::save(scene, path);
}

} // namespace lucent
