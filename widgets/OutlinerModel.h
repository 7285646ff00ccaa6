#pragma once
// The node tree as a QAbstractItemModel: column 0 is the (editable) name, column 1 what the node
// carries. Renames and drag-and-drop moves become undoable commands. The model keeps a mirror
// of the tree it has announced to views and, after each Document change, emits the exact
// removes, inserts and moves that turn the mirror into the new tree, so views keep their
// expansion and selection.

#include "document/Document.h"

#include <QAbstractItemModel>

#include <unordered_map>
#include <vector>

namespace lucent {

class OutlinerModel : public QAbstractItemModel
{
    Q_OBJECT
public:
    enum Column { NameColumn, KindColumn, ColumnCount };
    /// Drag payload: node ids, only understood inside this application.
    static const QString kMimeType;

    explicit OutlinerModel(Document* document, QObject* parent = nullptr);

    QModelIndex indexOf(NodeId id, int column = NameColumn) const;
    NodeId nodeAt(const QModelIndex& index) const;

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    Qt::DropActions supportedDragActions() const override { return Qt::MoveAction; }
    Qt::DropActions supportedDropActions() const override { return Qt::MoveAction; }
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    bool canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                         const QModelIndex& parent) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;

private:
    struct Entry
    {
        NodeId parent = kNoNode;
        int row = 0;
        std::vector<NodeId> children;
    };

    void rebuild();
    /// Brings the mirror in line with the scene, announcing every step.
    void sync();
    bool placeChildren(NodeId parent, const std::vector<NodeId>& wanted);
    void eraseSubtree(NodeId id);
    std::vector<NodeId>& mirrorChildren(NodeId parent);
    const std::vector<NodeId>& mirrorChildren(NodeId parent) const;
    void renumber(NodeId parent);
    std::vector<NodeId> decode(const QMimeData* data) const;

    Document* m_document;
    std::unordered_map<NodeId, Entry> m_entries;
    std::vector<NodeId> m_roots;
};

} // namespace lucent
