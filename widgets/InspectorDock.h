#pragma once
// Dock showing the selected node: its name, transform and the material of its mesh's first
// primitive. Edits push commands; the panels re-read the Document after every change.

#include "document/Document.h"

#include <QDockWidget>

class QLabel;
class QLineEdit;
class QStackedWidget;

namespace lucent {

class MaterialPanel;
class TransformPanel;

class InspectorDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit InspectorDock(Document* document, QWidget* parent = nullptr);

    NodeId node() const { return m_node; }
    QLineEdit* nameEdit() const { return m_name; }
    TransformPanel* transformPanel() const { return m_transform; }
    MaterialPanel* materialPanel() const { return m_material; }

private:
    void showNode(NodeId id);
    void refreshName();
    void commitName();
    /// Material of the node's mesh's first primitive, or -1.
    int materialOf(NodeId id) const;

    Document* m_document;
    NodeId m_node = kNoNode;
    QStackedWidget* m_pages;
    QLabel* m_kind;
    QLineEdit* m_name;
    TransformPanel* m_transform;
    MaterialPanel* m_material;
};

} // namespace lucent
