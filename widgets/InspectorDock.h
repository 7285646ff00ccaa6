#pragma once
// Dock with two tabs: Selection shows the selected node (its name, transform and the material of
// its mesh's first primitive), Render the document's render settings. Edits push commands; the
// panels re-read the Document after every change.

#include "document/Document.h"

#include <QDockWidget>

class QLabel;
class QLineEdit;
class QStackedWidget;
class QTabWidget;

namespace lucent {

class MaterialPanel;
class RenderSettingsPanel;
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
    RenderSettingsPanel* renderSettingsPanel() const { return m_render; }
    /// The Selection and Render tabs (objectName "inspectorTabs").
    QTabWidget* tabs() const { return m_tabs; }
    /// Brings the Render tab forward.
    void showRenderSettings();

private:
    void showNode(NodeId id);
    void refreshName();
    void commitName();
    /// Material of the node's mesh's first primitive, or -1.
    int materialOf(NodeId id) const;

    Document* m_document;
    NodeId m_node = kNoNode;
    QTabWidget* m_tabs;
    QStackedWidget* m_pages;
    QLabel* m_kind;
    QLineEdit* m_name;
    TransformPanel* m_transform;
    MaterialPanel* m_material;
    RenderSettingsPanel* m_render;
};

} // namespace lucent
