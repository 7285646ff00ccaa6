#pragma once
// Small helpers shared by the widget tests.
#include "document/Scene.h"

#include <string>

namespace lucent::test {

inline NodeId findNode(const Scene& scene, const std::string& name)
{
    for (const auto& [id, node] : scene.nodes)
        if (node.name == name)
            return id;
    return kNoNode;
}

/// Adds a node under `parent` (kNoNode: a root) and returns its id.
inline NodeId addNode(Scene& scene, const std::string& name, NodeId parent, const Transform& t = {},
                      int mesh = -1)
{
    Node n;
    n.id = scene.nextNodeId++;
    n.name = name;
    n.transform = t;
    n.parent = parent;
    n.mesh = mesh;
    scene.nodes[n.id] = n;
    (parent == kNoNode ? scene.roots : scene.nodes[parent].children).push_back(n.id);
    return n.id;
}

} // namespace lucent::test
