#include "InspectorDock.h"

#include "MaterialPanel.h"
#include "RenderSettingsPanel.h"
#include "TransformPanel.h"
#include "commands/RenameNodeCommand.h"

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>

namespace lucent {

InspectorDock::InspectorDock(Document* document, QWidget* parent)
    : QDockWidget(tr("Inspector"), parent), m_document(document), m_tabs(new QTabWidget(this)),
      m_pages(new QStackedWidget(m_tabs))
{
    setObjectName(QStringLiteral("inspectorDock"));
    m_tabs->setObjectName(QStringLiteral("inspectorTabs"));
    m_tabs->setDocumentMode(true);

    auto* empty = new QLabel(tr("Select a node in the viewport or the outliner."), m_pages);
    empty->setAlignment(Qt::AlignCenter);
    empty->setWordWrap(true);
    empty->setEnabled(false);
    m_pages->addWidget(empty);

    auto* content = new QWidget;
    auto* column = new QVBoxLayout(content);
    auto* header = new QFormLayout;
    m_name = new QLineEdit(content);
    m_name->setObjectName(QStringLiteral("nodeName"));
    m_kind = new QLabel(content);
    header->addRow(tr("Name"), m_name);
    header->addRow(tr("Contents"), m_kind);
    column->addLayout(header);
    m_transform = new TransformPanel(document, content);
    m_material = new MaterialPanel(document, content);
    column->addWidget(m_transform);
    column->addWidget(m_material);
    column->addStretch(1);
    auto* scroll = new QScrollArea(m_pages);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    m_pages->addWidget(scroll);
    m_tabs->addTab(m_pages, tr("Selection"));

    m_render = new RenderSettingsPanel(document);
    m_render->setObjectName(QStringLiteral("renderSettingsPanel"));
    auto* renderScroll = new QScrollArea(m_tabs);
    renderScroll->setWidget(m_render);
    renderScroll->setWidgetResizable(true);
    renderScroll->setFrameShape(QFrame::NoFrame);
    m_tabs->addTab(renderScroll, tr("Render"));
    setWidget(m_tabs);

    connect(m_name, &QLineEdit::editingFinished, this, &InspectorDock::commitName);
    connect(document, &Document::selectionChanged, this, &InspectorDock::showNode);
    connect(document, &Document::sceneReset, this,
            [this] { showNode(m_document->selectedNode()); });
    connect(document, &Document::structureChanged, this,
            [this] { showNode(m_document->selectedNode()); });
    connect(document, &Document::nodeChanged, this, [this](NodeId id, ChangeFlags what) {
        if (id != m_node)
            return;
        if (what & ChangeNames)
            refreshName();
        if (what & ChangeTransforms)
            m_transform->refresh();
    });
    connect(document, &Document::materialChanged, this, [this](int index) {
        if (index == m_material->material())
            m_material->refresh();
    });
    showNode(document->selectedNode());
}

void InspectorDock::showRenderSettings()
{
    m_tabs->setCurrentIndex(1);
}

int InspectorDock::materialOf(NodeId id) const
{
    const Scene& scene = m_document->scene();
    const Node* n = scene.node(id);
    if (!n || n->mesh < 0 || n->mesh >= int(scene.meshes.size()))
        return -1;
    const Mesh& mesh = scene.meshes[n->mesh];
    return mesh.primitives.empty() ? -1 : mesh.primitives.front().material;
}

void InspectorDock::showNode(NodeId id)
{
    const Scene& scene = m_document->scene();
    const Node* n = scene.node(id);
    const bool changed = id != m_node;
    m_node = n ? id : kNoNode;
    m_pages->setCurrentIndex(n ? 1 : 0);
    if (changed)
        m_name->setModified(false);
    m_transform->setNode(m_node);
    m_material->setMaterial(materialOf(m_node));
    if (!n)
        return;
    refreshName();
    QStringList parts;
    if (n->mesh >= 0 && n->mesh < int(scene.meshes.size()))
        parts << tr("Mesh \"%1\"").arg(QString::fromStdString(scene.meshes[n->mesh].name));
    if (n->light >= 0)
        parts << tr("Light");
    if (n->camera >= 0)
        parts << tr("Camera");
    if (!n->children.empty())
        parts << tr("Children: %1").arg(n->children.size());
    m_kind->setText(parts.isEmpty() ? tr("Empty") : parts.join(QStringLiteral(", ")));
}

void InspectorDock::refreshName()
{
    const Node* n = m_document->scene().node(m_node);
    // Keep what the user is typing; a rename from elsewhere wins only once they are done.
    if (n && !m_name->isModified())
        m_name->setText(QString::fromStdString(n->name));
}

void InspectorDock::commitName()
{
    const Node* n = m_document->scene().node(m_node);
    m_name->setModified(false);
    if (!n)
        return;
    std::string name = m_name->text().toStdString();
    if (name != n->name)
        m_document->undoStack()->push(new RenameNodeCommand(m_document, m_node, std::move(name)));
}

} // namespace lucent
