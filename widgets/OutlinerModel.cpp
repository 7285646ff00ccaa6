#include "OutlinerModel.h"

#include "commands/RenameNodeCommand.h"
#include "commands/ReparentNodeCommand.h"

#include <QDataStream>
#include <QFont>
#include <QIODevice>
#include <QLocale>
#include <QMimeData>

#include <algorithm>
#include <unordered_set>

namespace lucent {

const QString OutlinerModel::kMimeType = QStringLiteral("application/x-lucent-node-ids");

OutlinerModel::OutlinerModel(Document* document, QObject* parent)
    : QAbstractItemModel(parent), m_document(document)
{
    rebuild();
    connect(document, &Document::sceneReset, this, [this] {
        beginResetModel();
        rebuild();
        endResetModel();
    });
    connect(document, &Document::structureChanged, this, &OutlinerModel::sync);
    connect(document, &Document::nodeChanged, this, [this](NodeId id, ChangeFlags what) {
        if (what & ChangeNames)
            emit dataChanged(indexOf(id, NameColumn), indexOf(id, KindColumn));
    });
}

// ---- mirror ----------------------------------------------------------------------------------

std::vector<NodeId>& OutlinerModel::mirrorChildren(NodeId parent)
{
    return parent == kNoNode ? m_roots : m_entries.at(parent).children;
}

const std::vector<NodeId>& OutlinerModel::mirrorChildren(NodeId parent) const
{
    return parent == kNoNode ? m_roots : m_entries.at(parent).children;
}

void OutlinerModel::renumber(NodeId parent)
{
    const std::vector<NodeId>& children = mirrorChildren(parent);
    for (int i = 0; i < int(children.size()); ++i)
        m_entries[children[i]].row = i;
}

void OutlinerModel::rebuild()
{
    const Scene& scene = m_document->scene();
    m_entries.clear();
    m_roots = scene.roots;
    for (int i = 0; i < int(m_roots.size()); ++i)
        m_entries[m_roots[i]] = Entry{kNoNode, i, {}};
    for (NodeId id : scene.depthFirst()) {
        const Node* n = scene.node(id);
        Entry& e = m_entries[id];
        e.parent = n->parent;
        e.children = n->children;
        for (int i = 0; i < int(n->children.size()); ++i)
            m_entries[n->children[i]].row = i;
    }
}

void OutlinerModel::eraseSubtree(NodeId id)
{
    auto it = m_entries.find(id);
    if (it == m_entries.end())
        return;
    std::vector<NodeId> children = std::move(it->second.children);
    m_entries.erase(it);
    for (NodeId c : children)
        eraseSubtree(c);
}

void OutlinerModel::sync()
{
    const Scene& scene = m_document->scene();

    // 1. Removed nodes: announce each topmost removed subtree once.
    std::unordered_set<NodeId> removed;
    for (const auto& [id, entry] : m_entries)
        if (!scene.node(id))
            removed.insert(id);
    for (NodeId id : removed) {
        auto it = m_entries.find(id);
        if (it == m_entries.end() || removed.count(it->second.parent))
            continue; // gone with an ancestor, or the ancestor's turn comes
        const NodeId parent = it->second.parent;
        const int row = it->second.row;
        beginRemoveRows(indexOf(parent), row, row);
        std::vector<NodeId>& siblings = mirrorChildren(parent);
        siblings.erase(siblings.begin() + row);
        eraseSubtree(id);
        renumber(parent);
        endRemoveRows();
    }

    // 2. Parents in depth-first order of the new tree: every parent is in its final place by
    //    the time its children are placed, so a move never goes under its own descendant.
    //    Afterwards each parent's list is exactly the scene's: its wanted children in order,
    //    and whatever else was there has moved to its own new parent.
    bool ok = placeChildren(kNoNode, scene.roots);
    for (NodeId id : scene.depthFirst())
        if (ok)
            ok = placeChildren(id, scene.node(id)->children);
    if (!ok || m_entries.size() != scene.nodes.size()) {
        // Cannot happen with consistent signals; recover rather than show a wrong tree.
        beginResetModel();
        rebuild();
        endResetModel();
    }
}

namespace {
/// Indices into `rows` of one longest strictly increasing subsequence (patience sorting).
std::vector<bool> longestIncreasing(const std::vector<int>& rows)
{
    std::vector<int> tails, tailIndex, previous(rows.size(), -1);
    for (int i = 0; i < int(rows.size()); ++i) {
        if (rows[i] < 0)
            continue; // not among the parent's current children
        int k = int(std::lower_bound(tails.begin(), tails.end(), rows[i]) - tails.begin());
        if (k == int(tails.size())) {
            tails.push_back(rows[i]);
            tailIndex.push_back(i);
        } else {
            tails[k] = rows[i];
            tailIndex[k] = i;
        }
        previous[i] = k > 0 ? tailIndex[k - 1] : -1;
    }
    std::vector<bool> keep(rows.size(), false);
    for (int i = tailIndex.empty() ? -1 : tailIndex.back(); i >= 0; i = previous[i])
        keep[i] = true;
    return keep;
}
} // namespace

bool OutlinerModel::placeChildren(NodeId parent, const std::vector<NodeId>& wanted)
{
    // The children already here in the right relative order (a longest increasing run of their
    // rows) stay; every other wanted child is moved or inserted right after its predecessor.
    // Children that belong elsewhere now may sit in between: they leave when their new parent
    // is placed. One move or insert per changed child, never more.
    std::vector<int> rows(wanted.size(), -1);
    for (int i = 0; i < int(wanted.size()); ++i) {
        auto it = m_entries.find(wanted[i]);
        if (it != m_entries.end() && it->second.parent == parent)
            rows[i] = it->second.row;
    }
    const std::vector<bool> keep = longestIncreasing(rows);
    int previousRow = -1;
    for (int i = 0; i < int(wanted.size()); ++i) {
        const NodeId child = wanted[i];
        auto it = m_entries.find(child);
        if (keep[i]) {
            previousRow = it->second.row;
            continue;
        }
        const QModelIndex parentIndex = indexOf(parent);
        if (it == m_entries.end()) {
            beginInsertRows(parentIndex, previousRow + 1, previousRow + 1);
            std::vector<NodeId>& target = mirrorChildren(parent);
            target.insert(target.begin() + previousRow + 1, child);
            m_entries[child] = Entry{parent, previousRow + 1, {}};
            renumber(parent);
            endInsertRows();
            ++previousRow;
            continue;
        }
        const NodeId from = it->second.parent;
        const int row = it->second.row;
        // Qt counts the destination in the list before the move.
        if (!beginMoveRows(indexOf(from), row, row, parentIndex, previousRow + 1))
            return false;
        std::vector<NodeId>& source = mirrorChildren(from);
        source.erase(source.begin() + row);
        const int finalRow =
            (from == parent && row < previousRow + 1) ? previousRow : previousRow + 1;
        std::vector<NodeId>& target = mirrorChildren(parent);
        target.insert(target.begin() + finalRow, child);
        m_entries[child].parent = parent;
        renumber(from);
        renumber(parent);
        endMoveRows();
        previousRow = finalRow;
    }
    return true;
}

// ---- QAbstractItemModel ----------------------------------------------------------------------

QModelIndex OutlinerModel::indexOf(NodeId id, int column) const
{
    auto it = m_entries.find(id);
    if (it == m_entries.end())
        return {};
    return createIndex(it->second.row, column, quintptr(id));
}

NodeId OutlinerModel::nodeAt(const QModelIndex& index) const
{
    return index.isValid() ? NodeId(index.internalId()) : kNoNode;
}

QModelIndex OutlinerModel::index(int row, int column, const QModelIndex& parent) const
{
    if (!hasIndex(row, column, parent))
        return {};
    return createIndex(row, column, quintptr(mirrorChildren(nodeAt(parent))[row]));
}

QModelIndex OutlinerModel::parent(const QModelIndex& child) const
{
    auto it = m_entries.find(nodeAt(child));
    if (it == m_entries.end() || it->second.parent == kNoNode)
        return {};
    return indexOf(it->second.parent, NameColumn);
}

int OutlinerModel::rowCount(const QModelIndex& parent) const
{
    if (parent.column() > 0)
        return 0;
    if (!parent.isValid())
        return int(m_roots.size());
    auto it = m_entries.find(nodeAt(parent));
    return it == m_entries.end() ? 0 : int(it->second.children.size());
}

int OutlinerModel::columnCount(const QModelIndex&) const
{
    return ColumnCount;
}

QVariant OutlinerModel::data(const QModelIndex& index, int role) const
{
    const Scene& scene = m_document->scene();
    const Node* n = scene.node(nodeAt(index));
    if (!n)
        return {};
    if (index.column() == NameColumn) {
        switch (role) {
        case Qt::DisplayRole:
            return n->name.empty() ? tr("(unnamed)") : QString::fromStdString(n->name);
        case Qt::EditRole:
            return QString::fromStdString(n->name);
        case Qt::FontRole:
            if (n->name.empty()) {
                QFont font;
                font.setItalic(true);
                return font;
            }
            return {};
        default:
            return {};
        }
    }
    const bool hasMesh = n->mesh >= 0 && n->mesh < int(scene.meshes.size());
    if (index.column() == KindColumn && role == Qt::ToolTipRole && hasMesh)
        return tr("Triangles: %1")
            .arg(QLocale().toString(qulonglong(scene.meshes[n->mesh].triangleCount())));
    if (index.column() == KindColumn && role == Qt::DisplayRole) {
        if (hasMesh)
            return tr("Mesh");
        if (n->light >= 0)
            return tr("Light");
        if (n->camera >= 0)
            return tr("Camera");
        return n->children.empty() ? tr("Empty") : tr("Group");
    }
    return {};
}

bool OutlinerModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const Node* n = m_document->scene().node(nodeAt(index));
    if (!n || role != Qt::EditRole || index.column() != NameColumn)
        return false;
    std::string name = value.toString().toStdString();
    if (name != n->name)
        m_document->undoStack()->push(new RenameNodeCommand(m_document, n->id, std::move(name)));
    return true;
}

Qt::ItemFlags OutlinerModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::ItemIsDropEnabled; // dropping on empty space makes a root
    Qt::ItemFlags f =
        Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled;
    if (index.column() == NameColumn)
        f |= Qt::ItemIsEditable;
    return f;
}

QVariant OutlinerModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    return section == NameColumn ? tr("Name") : tr("Type");
}

// ---- drag and drop ---------------------------------------------------------------------------

QStringList OutlinerModel::mimeTypes() const
{
    return {kMimeType};
}

QMimeData* OutlinerModel::mimeData(const QModelIndexList& indexes) const
{
    QByteArray bytes;
    QDataStream out(&bytes, QIODevice::WriteOnly);
    std::vector<NodeId> ids;
    for (const QModelIndex& index : indexes) {
        NodeId id = nodeAt(index);
        if (id != kNoNode && std::find(ids.begin(), ids.end(), id) == ids.end())
            ids.push_back(id);
    }
    for (NodeId id : ids)
        out << quint64(id);
    auto* mime = new QMimeData;
    mime->setData(kMimeType, bytes);
    return mime;
}

std::vector<NodeId> OutlinerModel::decode(const QMimeData* data) const
{
    std::vector<NodeId> ids;
    if (!data || !data->hasFormat(kMimeType))
        return ids;
    QDataStream in(data->data(kMimeType));
    while (!in.atEnd()) {
        quint64 id = 0;
        in >> id;
        if (in.status() != QDataStream::Ok)
            break;
        if (m_document->scene().node(id))
            ids.push_back(id);
    }
    return ids;
}

bool OutlinerModel::canDropMimeData(const QMimeData* data, Qt::DropAction action, int, int,
                                    const QModelIndex& parent) const
{
    if (action != Qt::MoveAction)
        return false;
    const std::vector<NodeId> ids = decode(data);
    const NodeId target = nodeAt(parent);
    const Scene& scene = m_document->scene();
    for (NodeId id : ids)
        if (id == target || scene.isAncestor(id, target))
            return false; // a node cannot go under itself
    return !ids.empty();
}

bool OutlinerModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                                 const QModelIndex& parent)
{
    if (action == Qt::IgnoreAction)
        return true;
    if (!canDropMimeData(data, action, row, column, parent))
        return false;
    const std::vector<NodeId> ids = decode(data);
    const NodeId target = nodeAt(parent);
    QUndoStack* stack = m_document->undoStack();
    if (ids.size() > 1)
        stack->beginMacro(tr("Move nodes"));
    int insertAt = row; // -1: dropped onto the parent itself, append
    for (NodeId id : ids) {
        const Scene& scene = m_document->scene();
        int index = insertAt;
        if (index >= 0 && scene.node(id)->parent == target) {
            // The view's row counts the node in its old place; the command counts without it.
            const auto& siblings = scene.siblings(id);
            int oldRow = int(std::find(siblings.begin(), siblings.end(), id) - siblings.begin());
            if (oldRow < index)
                --index;
        }
        auto* command = new ReparentNodeCommand(m_document, id, target, index);
        if (command->isValid()) {
            stack->push(command);
            if (insertAt >= 0) {
                const auto& siblings = m_document->scene().siblings(id);
                insertAt =
                    int(std::find(siblings.begin(), siblings.end(), id) - siblings.begin()) + 1;
            }
        } else {
            delete command;
        }
    }
    if (ids.size() > 1)
        stack->endMacro();
    return true;
}

} // namespace lucent
