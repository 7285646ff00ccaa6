// The voxel-grid dock on the default scene under Xvfb: its pictures of the grid (ray marched,
// slices, levels, channels) are real and change with the choice, its figures match the grid,
// grid edits are undoable commands the renderer follows, the grid's box is drawn in the
// viewport; and VoxelGridImage's pictures of a hand-made grid put each voxel where it belongs.
#include "Renderer.h"
#include "Viewport.h"
#include "VoxelBoundsHandles.h"
#include "VoxelGridDock.h"
#include "VoxelGridImage.h"
#include "commands/SetRenderSettingsCommand.h"
#include "document/DefaultScene.h"
#include "document/Document.h"
#include "passes/VoxelGridLayout.h"

#include <QCheckBox>
#include <QComboBox>
#include <QSet>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <memory>

using namespace lucent;

namespace {

int distinctColours(const QImage& img)
{
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            colours.insert(img.pixel(x, y));
    return int(colours.size());
}

/// An 8^3 grid over [0, 8]^3 with one voxel: red radiance 2, opaque, at (5, 2, 6).
VoxelLevel oneVoxel()
{
    VoxelLevel l;
    l.size = glm::ivec3(8);
    l.min = glm::vec3(0.0f);
    l.max = glm::vec3(8.0f);
    l.rgba.assign(8 * 8 * 8 * 4, 0.0f);
    const std::size_t i = ((6u * 8 + 2) * 8 + 5) * 4;
    l.rgba[i] = 2.0f;
    l.rgba[i + 3] = 1.0f;
    return l;
}

} // namespace

class VoxelGridDockTest : public QObject
{
    Q_OBJECT
    Document m_doc;
    std::unique_ptr<Viewport> m_viewport;
    std::unique_ptr<VoxelGridDock> m_dock;

    /// Renders a viewport frame (which voxelizes what changed).
    bool frame()
    {
        QSignalSpy swapped(m_viewport.get(), &QOpenGLWidget::frameSwapped);
        m_viewport->update();
        return swapped.wait(60000);
    }

private slots:
    void imagesOfAHandMadeGrid()
    {
        const VoxelLevel l = oneVoxel();
        QCOMPARE(l.occupancy(), 1.0 / 512.0);
        // Across z the picture is (x, y) with +y up: the voxel at x 5, row 7 - 2.
        const QImage slice = VoxelGridImage::slice(l, 2, 6, VoxelChannel::Radiance);
        QCOMPARE(slice.size(), QSize(8, 8));
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                const QRgb p = slice.pixel(x, y);
                if (x == 5 && y == 5)
                    QVERIFY(qRed(p) > 200 && qGreen(p) < 40);
                else
                    QVERIFY(qRed(p) == qGreen(p) && qRed(p) < 100); // the grey checkerboard of empty space
            }
        // Another slice misses it; the opacity channel shows it white.
        QVERIFY(VoxelGridImage::slice(l, 2, 5, VoxelChannel::Radiance).pixel(5, 5) != slice.pixel(5, 5));
        const QRgb white = VoxelGridImage::slice(l, 2, 6, VoxelChannel::Opacity).pixel(5, 5);
        QVERIFY(qRed(white) > 250 && qGreen(white) > 250 && qBlue(white) > 250);
        // Seen from the front along -z through its centre, the voxel fills the middle of the picture.
        RenderCamera c;
        c.view = glm::lookAt(glm::vec3(5.5f, 2.5f, 30.0f), glm::vec3(5.5f, 2.5f, 0.0f), glm::vec3(0, 1, 0));
        c.yfov = 0.1f;
        const QImage marched = VoxelGridImage::rayMarch(l, c, 33, 33, VoxelChannel::Radiance);
        QVERIFY(qRed(marched.pixel(16, 16)) > 200);
        QVERIFY(qRed(marched.pixel(0, 0)) == qGreen(marched.pixel(0, 0)));
    }

    void faceHandlesMoveOneFaceUndoably()
    {
        Document doc;
        doc.reset(makeDefaultScene(), QString());
        VoxelBoundsHandles handles(&doc);
        handles.setBox(glm::vec3(-1.0f), glm::vec3(1.0f));
        const ScreenProjection view(glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0)),
                                    glm::perspective(0.6f, 1.0f, 0.1f, 100.0f), QSizeF(400, 400));
        QPointF face;
        QVERIFY(view.project(glm::vec3(1, 0, 0), &face)); // the +x face's centre
        QVERIFY(!handles.beginDrag(view, QPointF(5, 5)));
        QVERIFY(handles.beginDrag(view, face + QPointF(3, 0)));
        const int before = doc.undoStack()->count();
        handles.drag(view, face + QPointF(40, 0));
        handles.drag(view, face + QPointF(60, 0));
        handles.endDrag();
        QCOMPARE(doc.undoStack()->count(), before + 1); // one drag, one undo step
        const VoxelGridSettings& g = doc.scene().editor.render.voxels;
        QVERIFY(!g.automaticBounds);
        QVERIFY(g.max.x > 1.2f);
        QCOMPARE(g.min, glm::vec3(-1.0f)); // only that face moved
        QCOMPARE(g.max.y, 1.0f);
        QCOMPARE(g.max.z, 1.0f);
        // Dragging the -x face past the +x one stops short of it: the box never turns inside out.
        QPointF minFace;
        QVERIFY(view.project(glm::vec3(-1, 0, 0), &minFace));
        QVERIFY(handles.beginDrag(view, minFace));
        handles.drag(view, minFace + QPointF(400, 0));
        handles.endDrag();
        QVERIFY(doc.scene().editor.render.voxels.min.x < doc.scene().editor.render.voxels.max.x);
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().editor.render.voxels, VoxelGridSettings{});
        QCOMPARE(handles.lines(view).size(), std::size_t(6 * 8)); // a square per face
    }

    void initTestCase()
    {
        m_doc.reset(makeDefaultScene(), QString());
        m_viewport = std::make_unique<Viewport>(&m_doc);
        m_viewport->resize(320, 240);
        m_viewport->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_viewport.get()));
        QTRY_VERIFY_WITH_TIMEOUT(m_viewport->renderer() != nullptr, 30000);
        m_dock = std::make_unique<VoxelGridDock>(m_viewport.get(), &m_doc);
        m_dock->resize(360, 640);
        m_dock->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_dock.get()));
        // Before VXGI runs there is nothing to show, and the dock says how to turn it on.
        m_dock->refresh();
        QVERIFY(m_dock->image().isNull());
        QVERIFY(m_dock->figures().contains("Ctrl+Shift+G"));
        RenderSettings withVxgi = m_doc.scene().editor.render;
        withVxgi.vxgi = true; // as View > Global Illumination does
        m_doc.undoStack()->push(new SetRenderSettingsCommand(&m_doc, withVxgi));
        QVERIFY(frame());
    }

    void picturesChangeWithTheChoice()
    {
        m_dock->refresh();
        const QImage level0 = m_dock->image();
        QVERIFY(!level0.isNull());
        QVERIFY2(distinctColours(level0) > 50, "a lit scene, not one flat colour");
        const VoxelGridLayout& g = m_viewport->renderer()->voxelLayout();
        QVERIFY(m_dock->figures().contains(QStringLiteral("%1 x %2 x %3 voxels").arg(g.size.x).arg(g.size.y).arg(g.size.z)));
        QVERIFY(m_dock->figures().contains("MiB"));
        auto* level = m_dock->findChild<QSpinBox*>("voxelLevel");
        level->setValue(3);
        QVERIFY(m_dock->image() != level0);
        level->setValue(0);
        m_dock->findChild<QComboBox*>("voxelChannel")->setCurrentIndex(1); // opacity
        QVERIFY(m_dock->image() != level0);
        m_dock->findChild<QComboBox*>("voxelChannel")->setCurrentIndex(0);
        m_dock->findChild<QComboBox*>("voxelViewMode")->setCurrentIndex(1); // slices across y
        auto* slice = m_dock->findChild<QSlider*>("voxelSlice");
        QCOMPARE(slice->maximum(), g.size.y - 1);
        slice->setValue(1); // the floor's layer (a voxel of margin below it)
        const QImage floor = m_dock->image();
        QCOMPARE(floor.size(), QSize(g.size.x, g.size.z));
        slice->setValue(g.size.y / 2);
        QVERIFY(m_dock->image() != floor);
        m_dock->findChild<QComboBox*>("voxelViewMode")->setCurrentIndex(0);
    }

    void gridEditsAreUndoableAndFollowed()
    {
        QUndoStack* undo = m_doc.undoStack();
        const int before = undo->count();
        m_dock->findChild<QSpinBox*>("voxelResolution")->setValue(96);
        QCOMPARE(undo->count(), before + 1);
        QCOMPARE(m_doc.scene().editor.render.voxels.resolution, 96);
        QCOMPARE(m_viewport->renderer()->settings().voxels.resolution, 96);
        QVERIFY(frame());
        const glm::ivec3 n = m_viewport->renderer()->voxelLayout().size;
        QCOMPARE(std::max({n.x, n.y, n.z}), 96);
        m_dock->findChild<QCheckBox*>("voxelAnisotropic")->setChecked(false);
        QCOMPARE(undo->count(), before + 2);
        undo->undo();
        undo->undo();
        QCOMPARE(m_doc.scene().editor.render.voxels, VoxelGridSettings{});
        QCOMPARE(m_viewport->renderer()->settings().voxels, VoxelGridSettings{});
        QCOMPARE(m_dock->findChild<QSpinBox*>("voxelResolution")->value(), 128);
        QVERIFY(m_dock->findChild<QCheckBox*>("voxelAnisotropic")->isChecked());
        undo->redo();
        QCOMPARE(m_doc.scene().editor.render.voxels.resolution, 96);
        undo->undo();
    }

    void gridBoxIsDrawnWhileShown()
    {
        QVERIFY(frame());
        m_dock->refresh();
        const std::vector<OverlayVertex> lines = m_viewport->overlayLines("voxelGrid");
        QCOMPARE(lines.size(), std::size_t(24)); // 12 edges
        const VoxelGridLayout& g = m_viewport->renderer()->voxelLayout();
        for (const OverlayVertex& v : lines)
            for (int a = 0; a < 3; ++a)
                QVERIFY(v.position[a] == g.min[a] || v.position[a] == g.max[a]);
        m_dock->hide();
        QVERIFY(m_viewport->overlayLines("voxelGrid").empty());
        m_dock->show();
    }

    void cleanupTestCase()
    {
        m_dock.reset();
        m_viewport.reset();
    }
};

QTEST_MAIN(VoxelGridDockTest)
#include "VoxelGridDockTest.moc"
