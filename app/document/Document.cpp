#include "Document.h"

#include <cmath>

namespace lucent {

Document::Document(QObject* parent) : QObject(parent)
{
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, &Document::announceModified);
}

void Document::announceModified()
{
    // The undo stack's clean state is only half of isModified(): announce the combination, and
    // only when it really changed (undoing back to the clean index of a restored scene does not).
    const bool modified = isModified();
    if (modified == m_announcedModified)
        return;
    m_announcedModified = modified;
    emit modifiedChanged(modified);
}

void Document::markSaved()
{
    m_modifiedWithoutUndo = false;
    m_undoStack.setClean();
    announceModified();
}

void Document::markModified()
{
    m_modifiedWithoutUndo = true;
    announceModified();
}

void Document::setFilePath(const QString& path)
{
    if (path == m_filePath)
        return;
    m_filePath = path;
    emit filePathChanged(path);
}

void Document::reset(Scene scene, const QString& filePath, const QString& importedFrom)
{
    m_modifiedWithoutUndo = false;
    m_undoStack.clear();
    m_scene = std::move(scene);
    m_selected = kNoNode;
    // A clip index means nothing in another scene.
    m_animation = -1;
    m_animationTime = 0.0;
    m_pose = Pose();
    m_importedFrom = importedFrom;
    setFilePath(filePath);
    m_undoStack.setClean();
    announceModified();
    ++m_version;
    emit sceneReset();
    emit selectionChanged(kNoNode);
    emit changed(ChangeAll);
}

bool Document::setImagePixels(int index, const std::shared_ptr<const std::vector<std::uint8_t>>& encoded,
                              std::shared_ptr<const ImagePixels> pixels)
{
    if (index < 0 || index >= int(m_scene.images.size()) || !pixels)
        return false;
    Image& img = m_scene.images[std::size_t(index)];
    if (img.encoded != encoded || img.pixels)
        return false;
    img.pixels = std::move(pixels);
    emit changed(ChangeTextures);
    return true;
}

void Document::setSelectedNode(NodeId id)
{
    if (id != kNoNode && !m_scene.node(id))
        id = kNoNode;
    if (id == m_selected)
        return;
    m_selected = id;
    emit selectionChanged(id);
}

void Document::setAnimation(int index)
{
    if (index < 0 || index >= int(m_scene.animations.size()))
        index = -1;
    if (index == m_animation)
        return;
    m_animation = index;
    touch(ChangePose);
}

void Document::setAnimationTime(double seconds)
{
    if (!std::isfinite(seconds) || seconds == m_animationTime)
        return;
    m_animationTime = seconds;
    touch(ChangePose);
}

void Document::updatePose()
{
    m_pose = m_animation < 0
                 ? Pose()
                 : AnimationEvaluator::evaluate(m_scene, m_scene.animations[m_animation],
                                                float(m_animationTime));
}

void Document::touch(ChangeFlags what)
{
    // A pose change is render-relevant (a progressive render restarts) but no edit: version()
    // moves, the undo stack and isModified() do not.
    if (what & ~ChangeNames)
        ++m_version;
    // The pose starts from the nodes' own transforms, so moving or deleting nodes re-evaluates
    // it (an edit of an animated node shows only in the parts its channels do not set).
    if (what & (ChangePose | ChangeTransforms | ChangeStructure))
        updatePose();
    emit changed(what);
}

void Document::appendCamera(const Camera& camera)
{
    m_scene.cameras.push_back(camera);
    touch(ChangeCameras);
}

void Document::removeLastCamera()
{
    if (m_scene.cameras.empty())
        return;
    m_scene.cameras.pop_back();
    touch(ChangeCameras);
}

void Document::appendAnimation(const Animation& animation)
{
    m_scene.animations.push_back(animation);
    emit animationsChanged();
}

void Document::removeLastAnimation()
{
    if (m_scene.animations.empty())
        return;
    // The clip shown goes with it: the scene then shows its own transforms.
    if (m_animation == int(m_scene.animations.size()) - 1)
        setAnimation(-1);
    m_scene.animations.pop_back();
    emit animationsChanged();
}

void Document::replaceAnimation(int index, const Animation& animation)
{
    if (index < 0 || index >= int(m_scene.animations.size()))
        return;
    m_scene.animations[std::size_t(index)] = animation;
    emit animationEdited(index);
    if (index == m_animation)
        touch(ChangePose);
}

void Document::setVoxelGrid(const VoxelGridSettings& grid)
{
    if (m_scene.editor.render.voxels == grid)
        return;
    m_scene.editor.render.voxels = grid;
    emit voxelGridChanged();
}

void Document::setRenderSettings(const RenderSettings& settings)
{
    RenderSettings next = settings;
    next.voxels = m_scene.editor.render.voxels; // the grid is SetVoxelGridCommand's to change
    if (m_scene.editor.render == next)
        return;
    m_scene.editor.render = next;
    emit renderSettingsChanged();
}

void Document::setNodeName(NodeId id, const std::string& name)
{
    Node* n = m_scene.node(id);
    if (!n)
        return;
    n->name = name;
    emit nodeChanged(id, ChangeNames);
    touch(ChangeNames);
}

void Document::setNodeTransform(NodeId id, const Transform& t)
{
    Node* n = m_scene.node(id);
    if (!n)
        return;
    n->transform = t;
    emit nodeChanged(id, ChangeTransforms);
    touch(ChangeTransforms | ChangeLights | ChangeCameras);
}

NodeSubtree Document::removeSubtree(NodeId id, NodeId* parent, int* index)
{
    const Node* n = m_scene.node(id);
    if (parent)
        *parent = n ? n->parent : kNoNode;
    NodeSubtree s = m_scene.removeSubtree(id, index);
    if (m_selected != kNoNode && !m_scene.node(m_selected)) {
        m_selected = kNoNode;
        emit selectionChanged(kNoNode);
    }
    emit structureChanged();
    touch(ChangeStructure | ChangeTransforms | ChangeLights | ChangeCameras);
    return s;
}

void Document::insertSubtree(const NodeSubtree& subtree, NodeId parent, int index)
{
    m_scene.insertSubtree(subtree, parent, index);
    emit structureChanged();
    touch(ChangeStructure | ChangeTransforms | ChangeLights | ChangeCameras);
}

void Document::moveNode(NodeId id, NodeId newParent, int index, const Transform& newLocal)
{
    NodeSubtree s = m_scene.removeSubtree(id, nullptr);
    s.nodes.front().transform = newLocal;
    m_scene.insertSubtree(s, newParent, index);
    emit structureChanged();
    touch(ChangeStructure | ChangeTransforms | ChangeLights | ChangeCameras);
}

void Document::setMaterial(int index, const Material& m)
{
    if (index < 0 || index >= int(m_scene.materials.size()))
        return;
    m_scene.materials[index] = m;
    emit materialChanged(index);
    touch(ChangeMaterials);
}

} // namespace lucent
