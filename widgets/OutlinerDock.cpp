#include "OutlinerDock.h"

#include "OutlinerModel.h"

#include <QHeaderView>
#include <QTreeView>

namespace lucent {

OutlinerDock::OutlinerDock(Document* document, QWidget* parent)
    : QDockWidget(tr("Outliner"), parent), m_document(document),
      m_model(new OutlinerModel(document, this)), m_view(new QTreeView(this))
{
    setObjectName(QStringLiteral("outlinerDock"));
    m_view->setObjectName(QStringLiteral("outlinerView"));
    m_view->setModel(m_model);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setDragDropMode(QAbstractItemView::InternalMove);
    m_view->setDefaultDropAction(Qt::MoveAction);
    m_view->setDropIndicatorShown(true);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_view->setUniformRowHeights(true);
    m_view->header()->setStretchLastSection(false);
    m_view->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_view->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    setWidget(m_view);

    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &OutlinerDock::onViewSelectionChanged);
    connect(document, &Document::selectionChanged, this, &OutlinerDock::selectInView);
    connect(m_model, &QAbstractItemModel::modelReset, this, [this] {
        m_view->expandToDepth(0);
        selectInView(m_document->selectedNode());
    });
    connect(m_model, &QAbstractItemModel::rowsAboutToBeRemoved, this,
            &OutlinerDock::beginStructureChange);
    connect(m_model, &QAbstractItemModel::rowsRemoved, this, &OutlinerDock::endStructureChange);
    connect(m_model, &QAbstractItemModel::rowsAboutToBeMoved, this,
            &OutlinerDock::beginStructureChange);
    connect(m_model, &QAbstractItemModel::rowsMoved, this, &OutlinerDock::endStructureChange);
    m_view->expandToDepth(0);
}

void OutlinerDock::endStructureChange()
{
    m_structureChanging = false;
    selectInView(m_document->selectedNode());
}

void OutlinerDock::onViewSelectionChanged()
{
    if (m_structureChanging)
        return;
    const QModelIndexList rows = m_view->selectionModel()->selectedRows();
    m_document->setSelectedNode(rows.isEmpty() ? kNoNode : m_model->nodeAt(rows.front()));
}

void OutlinerDock::selectInView(NodeId id)
{
    QModelIndex index = m_model->indexOf(id);
    QItemSelectionModel* selection = m_view->selectionModel();
    if (!index.isValid()) {
        selection->clear(); // the current item too, or the view re-selects it on removal
        return;
    }
    if (selection->isRowSelected(index.row(), index.parent()))
        return;
    selection->setCurrentIndex(index,
                               QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    m_view->scrollTo(index);
}

} // namespace lucent
