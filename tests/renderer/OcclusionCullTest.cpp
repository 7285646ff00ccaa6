// Hi-Z occlusion culling (CullPass's two phases, HiZPass) and the multi-draw batches on headless
// EGL (Mesa llvmpipe in CI). A wall hides a grid of boxes inside a room: once the culling has a
// frame of history the hidden boxes are not drawn, and every image is the same as without
// occlusion culling, bit for bit: on the first frame, on a still view, on the frame the camera
// moves to uncover boxes (drawn by the second phase that same frame, none a frame late) and
// after a box is moved into view. The pyramid itself is checked texel by texel against a CPU
// reference on an odd-sized depth buffer. The batches draw the same image as one draw per
// record in a handful of calls. With ARB_indirect_parameters (llvmpipe has it) each batch's draw
// count is its size where any record is drawn and 0 where none is (a still view's second phase:
// all 0), and the image is the same as the whole batches' (the fallback) bit for bit.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "gl/Texture.h"
#include "passes/CullPass.h"
#include "passes/HiZPass.h"
#include "CullRecord.h"
#include "scene/RenderSceneShapes.h"

#include <QTest>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>

using namespace lucent;

namespace {

constexpr int kWidth = 160, kHeight = 96;
constexpr int kGridBoxes = 16;
// shapes::addBox makes each face a mesh and instance of its own: six instances a box.
constexpr int kFaces = 6;
constexpr int kRoom = 0, kWall = 1, kFirstGridBox = 2, kSideBox = kFirstGridBox + kGridBoxes, kBoxes = kSideBox + 1;

/// A room (an inward-facing box around the camera), a wall 5 m ahead, 16 boxes behind it and
/// one beside it (boxes kRoom .. kSideBox, in that order), in five materials (five batches).
RenderScene wallScene()
{
    RenderScene s;
    s.skyAmbient = glm::vec3(1.0f);
    s.groundAmbient = glm::vec3(0.4f);
    for (glm::vec3 c : {glm::vec3(0.7f), glm::vec3(0.8f, 0.2f, 0.2f), glm::vec3(0.2f, 0.8f, 0.2f), glm::vec3(0.2f, 0.2f, 0.8f),
                        glm::vec3(0.5f, 0.4f, 0.3f)})
        s.materials.push_back(shapes::lambert(c));
    shapes::addBox(s, {-12.0f, -6.0f, -14.0f}, {12.0f, 6.0f, 6.0f}, 4, true);  // the room
    shapes::addBox(s, {-2.0f, -2.0f, -5.2f}, {2.0f, 2.0f, -5.0f}, 0, false);   // the wall
    for (int i = 0; i < kGridBoxes; ++i) {                                      // hidden behind it
        const glm::vec3 c(-1.5f + float(i % 4), -1.5f + float(i / 4), -9.0f);
        shapes::addBox(s, c - 0.3f, c + 0.3f, 1 + i % 2, false);
    }
    shapes::addBox(s, {3.2f, -0.4f, -8.4f}, {4.0f, 0.4f, -7.6f}, 3, false); // beside the wall
    return s;
}

const RenderCamera kAhead = shapes::lookAt({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, {0, 1, 0}, 0.8f);
// Stepped 4 m to the right: the grid's right half shows past the wall's edge.
const RenderCamera kStepped = shapes::lookAt({4.0f, 0.0f, 0.0f}, {4.0f, 0.0f, -1.0f}, {0, 1, 0}, 0.8f);

/// Which boxes have a face the cull left drawn (its commands after the last frame).
std::vector<bool> drawnBoxes(const Renderer& r)
{
    const CullPass& cull = r.cameraCull();
    std::vector<shared::GpuDrawCommand> commands(std::size_t(cull.recordCount()));
    glGetNamedBufferSubData(cull.commands(), 0, GLsizeiptr(commands.size() * sizeof(shared::GpuDrawCommand)), commands.data());
    std::vector<bool> drawn(kBoxes, false);
    CullPass::forEachRecord(r.scene(), [&](std::uint32_t record, const RenderInstance& inst, const RenderPrimitive&) {
        if (commands[cull.slot(record)].instanceCount != 0)
            drawn[std::size_t(&inst - r.scene().instances.data()) / kFaces] = true;
    });
    return drawn;
}

/// Per batch, the draw count the cull should have left: the batch's size where any of its
/// commands in `commands` draws, else 0.
std::vector<std::uint32_t> expectedDrawCounts(const CullPass& cull, GLuint commands)
{
    std::vector<shared::GpuDrawCommand> c(std::size_t(cull.recordCount()));
    glGetNamedBufferSubData(commands, 0, GLsizeiptr(c.size() * sizeof(shared::GpuDrawCommand)), c.data());
    std::vector<std::uint32_t> counts;
    for (const CullPass::Batch& b : cull.batches()) {
        bool any = false;
        for (std::uint32_t k = b.firstSlot; k < b.firstSlot + b.count; ++k)
            any = any || c[k].instanceCount != 0;
        counts.push_back(any ? b.count : 0u);
    }
    return counts;
}

int drawnGridBoxes(const Renderer& r)
{
    const std::vector<bool> d = drawnBoxes(r);
    return int(std::count(d.begin() + kFirstGridBox, d.begin() + kSideBox, true));
}

/// Moves box `box` (all its faces) by `offset`.
void moveBox(RenderScene& s, int box, glm::vec3 offset)
{
    for (int f = 0; f < kFaces; ++f)
        s.instances[std::size_t(box * kFaces + f)].world = glm::translate(glm::mat4(1.0f), offset);
}

} // namespace

class OcclusionCullTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;

    static std::unique_ptr<Renderer> renderer(bool occlusion, const RenderScene& scene)
    {
        auto r = std::make_unique<Renderer>(findShaderRoot());
        r->settings().highlightSelection = false;
        r->settings().occlusionCulling = occlusion;
        r->updateScene(scene, RenderChangeAll);
        return r;
    }

    static std::vector<float> frame(Renderer& r, const RenderCamera& camera)
    {
        r.render(camera, kWidth, kHeight);
        return r.readLinear();
    }

    static int differing(const std::vector<float>& a, const std::vector<float>& b)
    {
        int n = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
            n += a[i] != b[i];
        return n;
    }

private slots:
    void initTestCase() { m_context = std::make_unique<EglContext>(); }
    void cleanupTestCase() { m_context.reset(); }

    void hiddenBoxesAreNotDrawnAndTheImageIsUnchanged()
    {
        const RenderScene scene = wallScene();
        auto reference = renderer(false, scene);
        auto culled = renderer(true, scene);
        const std::vector<float> expected = frame(*reference, kAhead);
        const int records = reference->cameraCull().recordCount();
        const int inFrustum = reference->cameraCull().visibleCount();
        QCOMPARE(records, kBoxes * kFaces);
        QCOMPARE(drawnGridBoxes(*reference), kGridBoxes); // the frustum alone keeps the whole grid
        // Frame 1 has no history: the first phase draws nothing, the pyramid is empty and the
        // second phase draws all the frustum keeps.
        QCOMPARE(differing(frame(*culled, kAhead), expected), 0);
        QCOMPARE(culled->cameraCull().secondPhaseCount(), inFrustum);
        // Frame 2 draws those first (all were visible) and finds the grid hidden; from frame 3
        // on the grid is drawn in neither phase.
        QCOMPARE(differing(frame(*culled, kAhead), expected), 0);
        QCOMPARE(culled->cameraCull().secondPhaseCount(), 0);
        for (int f = 0; f < 2; ++f) {
            QCOMPARE(differing(frame(*culled, kAhead), expected), 0);
            QCOMPARE(culled->cameraCull().secondPhaseCount(), 0);
            QCOMPARE(drawnGridBoxes(*culled), 0);
            const std::vector<bool> drawn = drawnBoxes(*culled);
            QVERIFY(drawn[kRoom] && drawn[kWall] && drawn[kSideBox]);
        }
        qInfo("still view: %d of %d draws left after occlusion culling, %d after frustum culling alone",
              culled->cameraCull().visibleCount(), records, inFrustum);
        QVERIFY(culled->cameraCull().visibleCount() <= inFrustum - kGridBoxes * kFaces);
        QCOMPARE(glGetError(), GLenum(GL_NO_ERROR));
    }

    void uncoveredBoxesAppearOnTheFrameTheyAreUncovered()
    {
        const RenderScene scene = wallScene();
        auto reference = renderer(false, scene);
        auto culled = renderer(true, scene);
        for (int f = 0; f < 3; ++f)
            frame(*culled, kAhead);
        QCOMPARE(drawnGridBoxes(*culled), 0);
        // The camera steps aside: last frame's visible set misses the uncovered boxes, the
        // second phase finds and draws them in this same frame.
        const std::vector<float> expected = frame(*reference, kStepped);
        const std::vector<float> stepped = frame(*culled, kStepped);
        const int uncovered = drawnGridBoxes(*culled);
        qInfo("stepping aside: %d grid boxes uncovered (%d draws), drawn by the second phase", uncovered,
              culled->cameraCull().secondPhaseCount());
        QVERIFY2(uncovered >= 8, "the grid's two right columns show past the wall");
        QVERIFY2(uncovered < kGridBoxes, "its left columns stay hidden");
        QVERIFY(culled->cameraCull().secondPhaseCount() >= uncovered);
        QCOMPARE(differing(stepped, expected), 0);
        // And back: the boxes hidden again drop out a frame later; the image never differs.
        const std::vector<float> back = frame(*reference, kAhead);
        for (int f = 0; f < 2; ++f)
            QCOMPARE(differing(frame(*culled, kAhead), back), 0);
        QCOMPARE(drawnGridBoxes(*culled), 0);
    }

    void aMovedBoxIsDrawnWhereItGoes()
    {
        const RenderScene scene = wallScene();
        auto reference = renderer(false, scene);
        auto culled = renderer(true, scene);
        for (int f = 0; f < 3; ++f)
            frame(*culled, kAhead);
        // A hidden box moves out past the wall's left edge, from (-1.5, -1.5, -9) to (-4, 0, -8):
        // the table is rebuilt (same slots, so last frame's visibility stays), the box was
        // hidden, the second phase draws it.
        auto move = [](RenderScene& s) { moveBox(s, kFirstGridBox, {-2.5f, 1.5f, 1.0f}); };
        reference->editScene(move, RenderChangeInstances);
        culled->editScene(move, RenderChangeInstances);
        QCOMPARE(differing(frame(*culled, kAhead), frame(*reference, kAhead)), 0);
        QVERIFY(culled->cameraCull().secondPhaseCount() >= 1);
        QCOMPARE(drawnGridBoxes(*culled), 1);
        QVERIFY(drawnBoxes(*culled)[kFirstGridBox]);
        QCOMPARE(glGetError(), GLenum(GL_NO_ERROR)); // the renderers of the tests before are gone
    }

    void drawCountsSkipTheBatchesNothingIsDrawnFrom()
    {
        const RenderScene scene = wallScene();
        auto reference = renderer(false, scene);
        auto counted = renderer(true, scene);
        auto whole = renderer(true, scene); // the fallback: every batch's commands drawn whole
        whole->cameraCull().setDrawCounts(false);
        QVERIFY(!whole->cameraCull().drawCounts());
        QCOMPARE(counted->cameraCull().drawCounts(), counted->capabilities().indirectParameters);
        const RenderCamera path[] = {kAhead, kAhead, kAhead, kAhead, kStepped, kAhead, kAhead, kAhead};
        for (std::size_t f = 0; f < std::size(path); ++f) {
            const std::vector<float> expected = frame(*reference, path[f]);
            QCOMPARE(differing(frame(*whole, path[f]), expected), 0);
            QCOMPARE(differing(frame(*counted, path[f]), expected), 0);
            const CullPass& cull = counted->cameraCull();
            if (!cull.drawCounts())
                continue;
            // The counts as the commands imply them, for the final commands and the second phase's.
            const std::vector<std::uint32_t> counts = cull.readDrawCounts();
            const std::size_t batches = cull.batches().size();
            std::vector<std::uint32_t> final(counts.begin(), counts.begin() + std::ptrdiff_t(batches));
            std::vector<std::uint32_t> second(counts.begin() + std::ptrdiff_t(batches), counts.end());
            QCOMPARE(final, expectedDrawCounts(cull, cull.commands()));
            QCOMPARE(second, expectedDrawCounts(cull, cull.secondPhaseCommands()));
            const long long secondTotal = std::accumulate(second.begin(), second.end(), 0LL);
            if (f == 3 || f == 7) {
                // A still view: the second phase uncovers nothing, so it has nothing to draw, and
                // the two grid materials' batches (all hidden) are empty in the final commands too.
                QCOMPARE(secondTotal, 0LL);
                QCOMPARE(int(std::count(final.begin(), final.end(), 0u)), 2);
            }
            if (f == 4) // stepping aside uncovers grid boxes in both grid materials
                QVERIFY(std::count_if(second.begin(), second.end(), [](std::uint32_t c) { return c > 0; }) >= 2);
        }
        if (!counted->cameraCull().drawCounts())
            QSKIP("no GL_ARB_indirect_parameters: only the fallback was drawn");
        QCOMPARE(glGetError(), GLenum(GL_NO_ERROR));
    }

    void batchesDrawTheSameImageInFewerCalls()
    {
        const RenderScene scene = wallScene();
        auto batched = renderer(false, scene);
        auto oneByOne = renderer(false, scene);
        oneByOne->settings().multiDrawIndirect = false;
        const std::vector<float> a = frame(*batched, kStepped), b = frame(*oneByOne, kStepped);
        QCOMPARE(differing(a, b), 0);
        const int batchCalls = batched->stats().drawCalls, singleCalls = oneByOne->stats().drawCalls;
        qInfo("G-buffer draw calls: %d batched (one per material), %d one per record", batchCalls, singleCalls);
        QCOMPARE(batchCalls, 5);
        QCOMPARE(singleCalls, kBoxes * kFaces);
        // Mirrored instances flip the winding: their own batch, their faces kept. Every third
        // grid box is mirrored in z through the grid's plane (onto itself, each face onto the
        // opposite one), so both grid materials have mirrored boxes.
        RenderScene mirrored = scene;
        const glm::mat4 mirror = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -9.0f)) *
                                 glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.0f, -1.0f)) *
                                 glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 9.0f));
        for (int box = kFirstGridBox; box < kSideBox; box += 3)
            for (int f = 0; f < kFaces; ++f)
                mirrored.instances[std::size_t(box * kFaces + f)].world = mirror;
        batched->updateScene(mirrored, RenderChangeAll);
        oneByOne->updateScene(mirrored, RenderChangeAll);
        const std::vector<float> mirroredImage = frame(*batched, kStepped);
        QCOMPARE(differing(mirroredImage, frame(*oneByOne, kStepped)), 0);
        QCOMPARE(batched->stats().drawCalls, 7);
        // A box mirrored onto itself looks as it did: within rounding of the mirrored vertices.
        float largest = 0.0f;
        for (std::size_t i = 0; i < a.size(); ++i)
            largest = std::max(largest, std::abs(mirroredImage[i] - a[i]));
        QVERIFY2(largest < 1e-3f, qPrintable(QString("largest difference %1").arg(largest))); // both grid materials gain a mirrored batch
    }

    void pyramidHoldsTheFarthestDepthUnderEachTexel()
    {
        // An odd-sized depth buffer (37 x 23), every level against the CPU's maximum over the
        // level-0 pixels each texel covers: [x << L, (x + 1) << L), the last texel to the edge.
        constexpr int w = 37, h = 23;
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> depth(0.0f, 1.0f);
        std::vector<float> d(std::size_t(w) * h);
        for (float& v : d)
            v = depth(rng);
        gl::Texture source;
        source.create2D(GL_DEPTH_COMPONENT32F, w, h, 1);
        source.upload(0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
        HiZPass hiz(findShaderRoot());
        hiz.build(source);
        const gl::Texture& p = hiz.pyramid();
        QCOMPARE(p.levels(), 6); // 37 x 23 down to 1 x 1
        int checked = 0;
        for (int level = 0; level < p.levels(); ++level) {
            const int lw = std::max(w >> level, 1), lh = std::max(h >> level, 1);
            std::vector<float> got(std::size_t(lw) * lh);
            glGetTextureImage(p.id(), level, GL_RED, GL_FLOAT, GLsizei(got.size() * sizeof(float)), got.data());
            for (int y = 0; y < lh; ++y)
                for (int x = 0; x < lw; ++x) {
                    const int x1 = x == lw - 1 ? w : (x + 1) << level, y1 = y == lh - 1 ? h : (y + 1) << level;
                    float expected = 0.0f;
                    for (int py = y << level; py < y1; ++py)
                        for (int px = x << level; px < x1; ++px)
                            expected = std::max(expected, d[std::size_t(py) * w + px]);
                    if (got[std::size_t(y) * lw + x] != expected)
                        QFAIL(qPrintable(QString("level %1 texel (%2, %3): %4, expected %5")
                                             .arg(level).arg(x).arg(y).arg(got[std::size_t(y) * lw + x]).arg(expected)));
                    ++checked;
                }
        }
        QCOMPARE(checked, 37 * 23 + 18 * 11 + 9 * 5 + 4 * 2 + 2 * 1 + 1);
    }

    void pyramidIsGivenBackWhenOff()
    {
        auto r = renderer(true, wallScene());
        frame(*r, kAhead);
        const std::size_t on = r->memoryReport()[MemorySubsystem::RenderTargets].gpuBytes;
        r->settings().occlusionCulling = false;
        frame(*r, kAhead);
        const std::size_t off = r->memoryReport()[MemorySubsystem::RenderTargets].gpuBytes;
        // R32F with its mips: 160 x 96 + 80 x 48 + ... about 4/3 of level 0.
        QVERIFY2(on - off >= std::size_t(kWidth) * kHeight * 4, "the pyramid is counted while on");
        QVERIFY(on - off < std::size_t(kWidth) * kHeight * 4 * 3 / 2);
    }
};

QTEST_GUILESS_MAIN(OcclusionCullTest)
#include "OcclusionCullTest.moc"
