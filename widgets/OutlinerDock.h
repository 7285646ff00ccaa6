#pragma once
// Dock with the node tree. Selection follows the Document both ways; names edit in place
// (double-click or F2) and nodes reparent by drag and drop.

#include "document/Document.h"

#include <QDockWidget>

class QTreeView;

namespace lucent {

class OutlinerModel;

class OutlinerDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit OutlinerDock(Document* document, QWidget* parent = nullptr);

    OutlinerModel* model() const { return m_model; }
    QTreeView* treeView() const { return m_view; }

private:
    void selectInView(NodeId id);
    void onViewSelectionChanged();
    void beginStructureChange() { m_structureChanging = true; }
    void endStructureChange();

    Document* m_document;
    OutlinerModel* m_model;
    QTreeView* m_view;
    /// While rows are removed or moved the view picks a neighbour as its new current item;
    /// the Document, not the view, decides the selection then.
    bool m_structureChanging = false;
};

} // namespace lucent
