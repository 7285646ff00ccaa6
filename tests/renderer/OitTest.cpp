// Order-independent transparency (OitPass, RenderSettings::oit) on headless EGL. Scenes of flat
// panels with unlit materials (forward.frag outputs an unlit material's base colour and alpha as
// they are), so the expected image is the "over" composite of the panels a pixel's ray meets,
// sorted by distance, over what the opaque scene alone shows there, worked out on the CPU by
// intersecting each pixel's ray with the panels. Tolerance 2e-3: each layer's premultiplied
// colour is stored as half floats and the target is RGBA16F (a relative step of 2^-11 each).
//  1. Three overlapping panels at different depths give the same image in every submission
//     order (within 1e-4) and match the composite; pixels no blended panel covers, or covered
//     only behind an opaque one, are the opaque image bit for bit.
//  2. Two panels that cross each other: OIT is right on both sides of the line they cross on;
//     the sorted forward pass (one order per object) is wrong on one side.
//  3. Six layers, two more than OitPass keeps: the nearest four exact, the two beyond averaged
//     into one layer behind them: exact where the two agree, otherwise within
//     T4 x tail alpha x their colours' spread (T4: the light the four let through); the same in
//     every submission order.
//  4. OIT off is the sorted pass bit for bit before and after OIT was on; the layers take
//     72 bytes a pixel while on with blended surfaces, none without them or when off; no NaN.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "passes/OitPass.h"
#include "scene/RenderSceneShapes.h"

#include "OitLayers.h"

#include <QTest>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <numeric>

using namespace lucent;

namespace {

constexpr int kWidth = 128, kHeight = 96;
constexpr float kTolerance = 2e-3f;

/// A rectangle c +- u*hu +- v*hv (u, v unit and perpendicular; it faces u x v).
struct Panel
{
    glm::vec3 centre, u, v;
    float hu, hv;
    glm::vec3 colour;
    float alpha; ///< 1 and opaque: an emitter of `colour`
    bool opaque = false;
};

Panel facing(glm::vec3 centre, float half, glm::vec3 colour, float alpha)
{
    return {centre, {1, 0, 0}, {0, 1, 0}, half, half, colour, alpha, false};
}

Panel wall(glm::vec3 centre, float half, glm::vec3 radiance)
{
    return {centre, {1, 0, 0}, {0, 1, 0}, half, half, radiance, 1.0f, true};
}

/// Adds the panels in the order given: each is one mesh, primitive and instance.
RenderScene sceneOf(const std::vector<Panel>& panels)
{
    RenderScene s;
    s.skyAmbient = s.groundAmbient = glm::vec3(0.0f);
    for (const Panel& p : panels) {
        shared::GpuMaterial m;
        if (p.opaque) {
            m = shapes::emitter(p.colour);
        } else {
            m = shapes::plainMaterial(p.colour, 0.0f, 1.0f);
            m.baseColorFactor.a = p.alpha;
            m.alphaMode = ALPHA_BLEND;
            m.unlit = 1;
            m.doubleSided = 1;
        }
        s.materials.push_back(m);
        const int material = int(s.materials.size()) - 1;
        const glm::vec3 du = p.u * p.hu, dv = p.v * p.hv;
        shapes::addQuad(s, p.centre - du - dv, p.centre + du - dv, p.centre + du + dv, p.centre - du + dv, material);
    }
    return s;
}

std::vector<Panel> opaqueOnly(const std::vector<Panel>& panels)
{
    std::vector<Panel> out;
    std::copy_if(panels.begin(), panels.end(), std::back_inserter(out), [](const Panel& p) { return p.opaque; });
    return out;
}

int nonFinite(const std::vector<float>& img)
{
    return int(std::count_if(img.begin(), img.end(), [](float f) { return !std::isfinite(f); }));
}

float maxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
    float d = 0.0f;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

/// What the CPU expects of one pixel: the blended panels its ray meets in front of the nearest
/// opaque one, nearest first; `valid` false near an edge or where two panels' depths are close
/// (sampling there depends on rasterization rules, not on blending).
struct PixelLayers
{
    bool valid = true;
    std::vector<const Panel*> layers; ///< nearest first
    float nearestBlendedX = 0.0f;     ///< the world x where the ray meets its nearest blended panel
    int hiddenBlended = 0;            ///< blended panels behind the nearest opaque one
};

PixelLayers layersAt(const std::vector<Panel>& panels, const glm::mat4& viewProj, int x, int y)
{
    const glm::mat4 inv = glm::inverse(viewProj);
    const glm::vec2 ndc((x + 0.5f) / kWidth * 2.0f - 1.0f, (y + 0.5f) / kHeight * 2.0f - 1.0f);
    // Two points on the pixel's ray (the far plane may be at infinity, so not z = 1).
    const glm::vec4 n = inv * glm::vec4(ndc, -1.0f, 1.0f), f = inv * glm::vec4(ndc, 0.5f, 1.0f);
    const glm::vec3 origin = glm::vec3(n) / n.w, dir = glm::normalize(glm::vec3(f) / f.w - origin);
    struct Hit { float t; const Panel* panel; float x; };
    std::vector<Hit> hits;
    PixelLayers out;
    for (const Panel& p : panels) {
        const glm::vec3 normal = glm::cross(p.u, p.v);
        const float denom = glm::dot(dir, normal);
        if (std::abs(denom) < 1e-6f)
            continue;
        const float t = glm::dot(p.centre - origin, normal) / denom;
        if (t <= 0.0f)
            continue;
        const glm::vec3 hit = origin + t * dir;
        const float a = std::abs(glm::dot(hit - p.centre, p.u)), b = std::abs(glm::dot(hit - p.centre, p.v));
        // Two pixels' width at that distance (the field of view is 0.8 rad over kHeight pixels).
        const float margin = 2.0f * t * 2.0f * std::tan(0.4f) / kHeight;
        const bool nearEdge = a < p.hu + margin && b < p.hv + margin && !(a < p.hu - margin && b < p.hv - margin);
        if (nearEdge)
            out.valid = false;
        if (a <= p.hu && b <= p.hv)
            hits.push_back({t, &p, hit.x});
    }
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
    for (std::size_t i = 0; i + 1 < hits.size(); ++i)
        if (hits[i + 1].t - hits[i].t < 0.05f)
            out.valid = false;
    bool behindOpaque = false;
    for (const Hit& h : hits) {
        behindOpaque = behindOpaque || h.panel->opaque;
        if (behindOpaque) {
            out.hiddenBlended += !h.panel->opaque;
            continue;
        }
        if (out.layers.empty())
            out.nearestBlendedX = h.x;
        out.layers.push_back(h.panel);
    }
    return out;
}

/// "Over" with premultiplied alpha from back to front: what blending in sorted order gives.
glm::vec3 composite(const std::vector<const Panel*>& nearestFirst, glm::vec3 behind)
{
    glm::vec3 c = behind;
    for (auto it = nearestFirst.rbegin(); it != nearestFirst.rend(); ++it)
        c = (*it)->colour * (*it)->alpha + (1.0f - (*it)->alpha) * c;
    return c;
}

glm::vec3 pixel(const std::vector<float>& img, int x, int y)
{
    const float* p = &img[(std::size_t(y) * kWidth + x) * 4];
    return {p[0], p[1], p[2]};
}

float channelError(glm::vec3 a, glm::vec3 b)
{
    const glm::vec3 d = glm::abs(a - b);
    return std::max(d.x, std::max(d.y, d.z));
}

} // namespace


class OitTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;
    const RenderCamera m_camera = shapes::lookAt({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, {0, 1, 0}, 0.8f);

    std::vector<float> render(const std::vector<Panel>& panels, bool oit)
    {
        m_renderer->updateScene(sceneOf(panels), RenderChangeAll);
        m_renderer->settings().oit = oit;
        m_renderer->render(m_camera, kWidth, kHeight);
        return m_renderer->readLinear();
    }

    std::size_t targetBytes() const { return m_renderer->memoryReport()[MemorySubsystem::RenderTargets].gpuBytes; }

    /// Three blended panels at 3, 4 and 5 m in front of a glowing wall, and an opaque square in
    /// front of part of them.
    static std::vector<Panel> threePanels()
    {
        return {
            wall({0.0f, 0.0f, -8.0f}, 20.0f, {0.30f, 0.25f, 0.20f}),
            facing({-0.35f, 0.1f, -3.0f}, 0.6f, {0.9f, 0.1f, 0.1f}, 0.5f),
            facing({0.0f, -0.1f, -4.0f}, 0.8f, {0.1f, 0.8f, 0.2f}, 0.4f),
            facing({0.4f, 0.05f, -5.0f}, 1.0f, {0.2f, 0.3f, 0.9f}, 0.6f),
            wall({0.7f, 0.5f, -2.5f}, 0.35f, {0.05f, 0.6f, 0.6f}),
        };
    }

    struct Errors
    {
        float all = 0.0f, left = 0.0f, right = 0.0f; ///< left/right: by the nearest blended panel's world x
        int blendedPixels = 0, layersHistogram[8] = {};
        float byDepth[8] = {}; ///< the largest error of pixels with that many layers
    };

    /// The image against the CPU composite over `opaque` (the opaque scene alone) at every valid
    /// pixel a blended panel covers.
    Errors compare(const std::vector<float>& img, const std::vector<float>& opaque, const std::vector<Panel>& panels) const
    {
        Errors e;
        const glm::mat4 vp = m_renderer->viewProj();
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const PixelLayers l = layersAt(panels, vp, x, y);
                if (!l.valid || l.layers.empty())
                    continue;
                const float err = channelError(pixel(img, x, y), composite(l.layers, pixel(opaque, x, y)));
                e.all = std::max(e.all, err);
                float& side = l.nearestBlendedX < 0.0f ? e.left : e.right;
                side = std::max(side, err);
                const std::size_t n = std::min<std::size_t>(l.layers.size(), 7);
                e.byDepth[n] = std::max(e.byDepth[n], err);
                ++e.layersHistogram[n];
                ++e.blendedPixels;
            }
        return e;
    }

private slots:
    void initTestCase()
    {
        m_context = std::make_unique<EglContext>();
        m_renderer = std::make_unique<Renderer>(findShaderRoot());
        m_renderer->settings().highlightSelection = false;
    }

    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    // First: the sorted pass before any OIT frame.
    void offIsTheSortedPassAndLayersAreGivenBack()
    {
        const std::vector<Panel> panels = threePanels();
        const std::vector<float> before = render(panels, false);
        const std::size_t offBytes = targetBytes();
        const std::vector<float> on = render(panels, true);
        const std::size_t onBytes = targetBytes();
        const std::vector<float> after = render(panels, false);
        const std::size_t afterBytes = targetBytes();
        // Independently of OitPass's arithmetic: keys, claims, four tail sums, half-float colours, a count.
        const std::size_t perPixel = OIT_LAYERS * 4 + 4 + 4 * 4 + OIT_LAYERS * 8 + 4;
        qInfo("OIT layers: %zu bytes at %dx%d (%zu a pixel); render targets %zu off, %zu on, %zu off again", onBytes - offBytes,
              kWidth, kHeight, perPixel, offBytes, onBytes, afterBytes);
        QCOMPARE(perPixel, std::size_t(72));
        QCOMPARE(onBytes - offBytes, perPixel * kWidth * kHeight);
        QCOMPARE(afterBytes, offBytes);
        QVERIFY2(std::memcmp(before.data(), after.data(), before.size() * sizeof(float)) == 0,
                 "OIT off renders bit for bit as before OIT was on");
        qInfo("largest difference between the sorted pass and OIT where no panels cross: %.2e", maxDifference(before, on));
        QCOMPARE(nonFinite(before), 0);
        QCOMPARE(nonFinite(on), 0);

        // On, without a blended surface: no layers, and the image of the opaque pass.
        const std::vector<float> opaqueOff = render(opaqueOnly(panels), false);
        const std::vector<float> opaqueOn = render(opaqueOnly(panels), true);
        QCOMPARE(targetBytes(), offBytes);
        QVERIFY(std::memcmp(opaqueOff.data(), opaqueOn.data(), opaqueOn.size() * sizeof(float)) == 0);
        m_renderer->settings().oit = false;
    }

    void anyOrderGivesTheSortedComposite()
    {
        const std::vector<Panel> base = threePanels();
        const std::vector<float> opaque = render(opaqueOnly(base), false);
        std::vector<int> order = {1, 2, 3};
        std::vector<float> first;
        float orderSpread = 0.0f, worst = 0.0f, forwardWorst = 0.0f;
        int permutations = 0;
        Errors e;
        do {
            std::vector<Panel> panels = {base[0], base[4]};
            for (int i : order)
                panels.push_back(base[std::size_t(i)]);
            const std::vector<float> img = render(panels, true);
            QCOMPARE(nonFinite(img), 0);
            if (first.empty())
                first = img;
            orderSpread = std::max(orderSpread, maxDifference(first, img));
            e = compare(img, opaque, base);
            worst = std::max(worst, e.all);
            // The panels do not cross: the forward pass's per-object sort is right here too.
            forwardWorst = std::max(forwardWorst, compare(render(panels, false), opaque, base).all);
            ++permutations;
        } while (std::next_permutation(order.begin(), order.end()));
        qInfo("%d submission orders: largest difference between their OIT images %.2e; largest error against the "
              "composite %.2e over %d pixels (1/2/3 layers: %d/%d/%d); sorted forward pass %.2e",
              permutations, orderSpread, worst, e.blendedPixels, e.layersHistogram[1], e.layersHistogram[2],
              e.layersHistogram[3], forwardWorst);
        QCOMPARE(permutations, 6);
        QVERIFY(e.layersHistogram[1] > 50 && e.layersHistogram[2] > 50 && e.layersHistogram[3] > 50);
        QVERIFY2(orderSpread <= 1e-4f, "the same image in every order");
        QVERIFY2(worst <= kTolerance, "the composite of the layers sorted by depth");
        QVERIFY2(forwardWorst <= kTolerance, "the CPU composite is the one sorted blending gives");

        // Pixels without a blended panel in front of the nearest opaque surface: untouched.
        const std::vector<float> img = render(base, true);
        int untouched = 0, changed = 0, behindOpaque = 0;
        const glm::mat4 vp = m_renderer->viewProj();
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const PixelLayers l = layersAt(base, vp, x, y);
                if (!l.valid || !l.layers.empty())
                    continue;
                const std::size_t i = (std::size_t(y) * kWidth + x) * 4;
                const bool same = std::memcmp(&img[i], &opaque[i], 4 * sizeof(float)) == 0;
                untouched += same;
                changed += !same;
                // Behind the opaque square: blended panels there fail the depth test.
                behindOpaque += l.hiddenBlended > 0;
            }
        qInfo("pixels with no blended panel in front: %d bit for bit the opaque image (%d behind the opaque "
              "square), %d changed",
              untouched, behindOpaque, changed);
        QCOMPARE(changed, 0);
        QVERIFY(untouched > 1000 && behindOpaque > 50);
    }

    void crossingPanelsAreRightOnBothSides()
    {
        const glm::vec3 ua = glm::normalize(glm::vec3(1.0f, 0.0f, 0.5f)), ub = glm::normalize(glm::vec3(1.0f, 0.0f, -0.5f));
        const std::vector<Panel> panels = {
            wall({0.0f, 0.0f, -8.0f}, 20.0f, {0.2f, 0.2f, 0.2f}),
            // z = -4 + x / 2 and z = -4 - x / 2: they cross along x = 0, and share their centre,
            // so sorting by object distance puts one of them wrong on one side.
            {{0.0f, 0.0f, -4.0f}, ua, {0, 1, 0}, 1.2f, 0.9f, {1.0f, 0.15f, 0.1f}, 0.6f},
            {{0.0f, 0.0f, -4.0f}, ub, {0, 1, 0}, 1.2f, 0.9f, {0.1f, 0.3f, 1.0f}, 0.6f},
        };
        const std::vector<float> opaque = render(opaqueOnly(panels), false);
        const std::vector<float> oit = render(panels, true), sorted = render(panels, false);
        QCOMPARE(nonFinite(oit), 0);
        const Errors o = compare(oit, opaque, panels), f = compare(sorted, opaque, panels);
        qInfo("crossing panels: OIT error left %.2e right %.2e (%d pixels); sorted forward pass left %.4f right %.4f",
              o.left, o.right, o.blendedPixels, f.left, f.right);
        QVERIFY(o.layersHistogram[2] > 500);
        QVERIFY2(o.left <= kTolerance && o.right <= kTolerance, "OIT is right on both sides of the crossing");
        QVERIFY2(std::min(f.left, f.right) <= kTolerance, "the sorted pass is right on one side");
        QVERIFY2(std::max(f.left, f.right) >= 0.05f, "and wrong on the other: no order per object is right everywhere");
    }

    void layersBeyondTheKeptOnesAreAveragedBehindThem()
    {
        static_assert(OIT_LAYERS == 4, "six panels give two more than the layers kept");
        const glm::vec3 kept[4] = {{0.9f, 0.2f, 0.1f}, {0.1f, 0.8f, 0.3f}, {0.2f, 0.3f, 0.9f}, {0.8f, 0.8f, 0.8f}};
        auto stack = [&](glm::vec3 fifth, glm::vec3 sixth) {
            std::vector<Panel> p = {wall({0.0f, 0.0f, -10.0f}, 30.0f, {0.25f, 0.2f, 0.15f})};
            // At 2..7 m, each larger on screen than the one before: pixels with 1 to 6 layers.
            for (int i = 0; i < 6; ++i) {
                const float distance = 2.0f + float(i), angularHalf = 0.12f + 0.08f * float(i);
                p.push_back(facing({0.0f, 0.0f, -distance}, angularHalf * distance, i < 4 ? kept[i] : i == 4 ? fifth : sixth, 0.5f));
            }
            return p;
        };
        const std::vector<float> opaque = render(opaqueOnly(stack({}, {})), false);

        // The tail agrees in colour and alpha: the average is exact.
        const std::vector<Panel> alike = stack({0.9f, 0.9f, 0.1f}, {0.9f, 0.9f, 0.1f});
        const Errors a = compare(render(alike, true), opaque, alike);
        // It does not: within the light left behind four layers of 0.5 (1/16), times the tail's
        // alpha (two layers of 0.5: 0.75), times the spread of its colours (0.8 per channel).
        const std::vector<Panel> unlike = stack({0.9f, 0.1f, 0.1f}, {0.1f, 0.9f, 0.9f});
        const std::vector<float> unlikeImage = render(unlike, true);
        const Errors u = compare(unlikeImage, opaque, unlike);
        const float bound = kTolerance + (1.0f / 16.0f) * 0.75f * 0.8f;
        qInfo("six layers, four kept: error by layers 1..6: %.1e %.1e %.1e %.1e %.1e %.1e (tail alike), %.1e %.1e (tail "
              "unlike: 5, 6 layers; bound %.4f)",
              a.byDepth[1], a.byDepth[2], a.byDepth[3], a.byDepth[4], a.byDepth[5], a.byDepth[6], u.byDepth[5], u.byDepth[6],
              bound);
        for (int n = 1; n <= 6; ++n)
            QVERIFY2(a.layersHistogram[n] > 20, qPrintable(QString::number(n)));
        QVERIFY2(a.all <= kTolerance, "the nearest four exact, an alike tail exact behind them");
        for (int n = 1; n <= 4; ++n)
            QVERIFY2(u.byDepth[n] <= kTolerance, "up to four layers exact");
        QVERIFY2(u.all <= bound, "an unlike tail within the stated bound");
        QCOMPARE(nonFinite(unlikeImage), 0);

        // Overflow depends on no order either.
        std::vector<Panel> reversed = unlike;
        std::reverse(reversed.begin() + 1, reversed.end());
        std::vector<Panel> shuffled = {unlike[0], unlike[3], unlike[6], unlike[1], unlike[5], unlike[2], unlike[4]};
        const float spread = std::max(maxDifference(unlikeImage, render(reversed, true)),
                                      maxDifference(unlikeImage, render(shuffled, true)));
        qInfo("six layers in three submission orders: largest difference %.2e", spread);
        QVERIFY(spread <= 1e-4f);
        m_renderer->settings().oit = false;
    }
};

QTEST_GUILESS_MAIN(OitTest)
#include "OitTest.moc"
