#include "ReparentNodeCommand.h"

#include <QCoreApplication>

#include <algorithm>
#include <glm/gtx/matrix_decompose.hpp>

namespace lucent {

namespace {
Transform decompose(const glm::mat4& m, const Transform& fallback)
{
    Transform t;
    glm::vec3 skew;
    glm::vec4 perspective;
    if (!glm::decompose(m, t.scale, t.rotation, t.translation, skew, perspective))
        return fallback;
    t.rotation = glm::normalize(t.rotation);
    return t;
}
} // namespace

ReparentNodeCommand::ReparentNodeCommand(Document* doc, NodeId id, NodeId newParent, int index,
                                         QUndoCommand* parent)
    : QUndoCommand(parent), m_doc(doc), m_node(id), m_newParent(newParent), m_newIndex(index)
{
    const Scene& s = doc->scene();
    const Node* n = s.node(id);
    m_valid = n && id != newParent && (newParent == kNoNode || s.node(newParent)) &&
              !s.isAncestor(id, newParent);
    if (!m_valid) {
        setObsolete(true);
        return;
    }
    m_oldParent = n->parent;
    const auto& sib = s.siblings(id);
    m_oldIndex = int(std::find(sib.begin(), sib.end(), id) - sib.begin());
    m_oldLocal = n->transform;
    // Index among the new siblings once the node has left its old place.
    const auto& target = newParent == kNoNode ? s.roots : s.node(newParent)->children;
    int count = int(target.size()) - (newParent == m_oldParent ? 1 : 0);
    if (m_newIndex < 0 || m_newIndex > count)
        m_newIndex = count;
    if (newParent == m_oldParent) {
        m_newLocal = m_oldLocal;
    } else {
        glm::mat4 world = s.worldMatrix(id);
        glm::mat4 parentWorld = newParent == kNoNode ? glm::mat4(1.0f) : s.worldMatrix(newParent);
        m_newLocal = decompose(glm::inverse(parentWorld) * world, m_oldLocal);
    }
    setText(QCoreApplication::translate("Commands", "Reparent \"%1\"").arg(QString::fromStdString(n->name)));
}

void ReparentNodeCommand::redo()
{
    if (m_valid)
        m_doc->moveNode(m_node, m_newParent, m_newIndex, m_newLocal);
}

void ReparentNodeCommand::undo()
{
    if (m_valid)
        m_doc->moveNode(m_node, m_oldParent, m_oldIndex, m_oldLocal);
}

} // namespace lucent
