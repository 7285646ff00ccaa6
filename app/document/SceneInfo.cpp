#include "SceneInfo.h"

#include <QJsonArray>

namespace lucent {

QJsonObject sceneInfo(const Scene& scene)
{
    QJsonObject o;
    o["nodes"] = qint64(scene.nodes.size());
    o["meshes"] = qint64(scene.meshes.size());
    o["triangles"] = qint64(scene.worldTriangleCount());
    o["materials"] = qint64(scene.materials.size());
    o["textures"] = qint64(scene.textures.size());
    o["cameras"] = qint64(scene.cameras.size());
    o["lights"] = qint64(scene.lights.size());
    o["animations"] = qint64(scene.animations.size());
    // A file's glTF scenes: the one shown (its triangles are counted above) and the others kept.
    o["scenes"] = qint64(1 + scene.otherScenes.size());
    o["scene"] = QString::fromStdString(scene.sceneName);
    QJsonArray ext;
    for (const std::string& e : scene.extensionsUsed)
        ext.append(QString::fromStdString(e));
    o["extensionsUsed"] = ext;
    return o;
}

} // namespace lucent
