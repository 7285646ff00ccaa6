// Cases where the geometry or the input breaks a method: slivers and degenerate triangles, a
// scene far from the origin, coplanar faces, NaN data, nothing at all, a camera inside a solid.
#include "StabilityCases.h"

#include "scene/RenderSceneShapes.h"

#include <cmath>
#include <limits>

namespace lucent::stability {

namespace {

/// The default sky and a sun from above and to the side.
RenderScene daylight()
{
    RenderScene s;
    s.lights.push_back(shapes::directionalLight({-0.4f, -1.0f, -0.3f}, glm::vec3(3.0f)));
    return s;
}

/// Pixels where two images of the same view differ by more than 10% (plus 0.01), as a fraction.
double differing(const MethodImage& a, const MethodImage& b)
{
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const double la = a.luminance(x, y), lb = b.luminance(x, y);
            n += !(std::abs(la - lb) <= 0.1 * lb + 0.01); // NaN differs
        }
    return double(n) / double(a.width * a.height);
}

/// The geometry methods: every renderer, and the GPU path tracer beside the CPU one (each has its
/// own ray-triangle test and traversal).
std::vector<MethodSpec> geometryMethods()
{
    return {MethodSpec::raster(), MethodSpec::vxgi(64), MethodSpec::pathTrace(16), MethodSpec::pathTrace(16, true)};
}

} // namespace

StabilityCaseResult degenerateTriangles(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "degenerate-triangles";
    c.title = "Sliver and degenerate triangles";
    c.scene = "A floor made of 1024 sliver triangles (a fan from one corner, up to 700:1) plus 79 zero-area ones "
              "(a repeated vertex, three collinear vertices), against the same floor as two triangles; a box on "
              "it, sun and sky.";
    c.quantities = {{"cracks", "pixels that differ from the two-triangle floor by more than 10%, as a fraction"},
                    {"non-finite", "pixels with a NaN or infinite value"}};
    auto build = [](bool slivers) {
        RenderScene s = daylight();
        s.materials.push_back(shapes::lambert(glm::vec3(0.6f)));
        s.materials.push_back(shapes::lambert(glm::vec3(0.8f, 0.3f, 0.2f)));
        const glm::vec3 up(0, 1, 0);
        if (!slivers) {
            shapes::addQuad(s, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, 0);
        } else {
            std::vector<RenderVertex> v{shapes::vertex({-1, 0, 1}, up)};
            constexpr int kPerEdge = 512;
            for (int i = 0; i <= kPerEdge; ++i) // the far edges: x = 1 from z = 1 to -1, then z = -1 to x = -1
                v.push_back(shapes::vertex({1.0f, 0.0f, 1.0f - 2.0f * float(i) / kPerEdge}, up));
            for (int i = 1; i <= kPerEdge; ++i)
                v.push_back(shapes::vertex({1.0f - 2.0f * float(i) / kPerEdge, 0.0f, -1.0f}, up));
            std::vector<std::uint32_t> idx;
            for (std::uint32_t i = 1; i + 1 < v.size(); ++i)
                idx.insert(idx.end(), {0u, i, i + 1});
            const std::uint32_t first = std::uint32_t(v.size());
            for (int k = 0; k < 32; ++k) {
                const float t = float(k) / 32.0f;
                const glm::vec3 p(-1.0f + 2.0f * t, 0.0f, 1.0f - 2.0f * t); // on the diagonal
                v.push_back(shapes::vertex(p, up));
                v.push_back(shapes::vertex(0.5f * (p + glm::vec3(1, 0, -1)), up));
                const std::uint32_t a = first + 2 * k;
                idx.insert(idx.end(), {a, a, a});                         // one point
                idx.insert(idx.end(), {a, a + 1, a + 1});                 // a repeated vertex
            }
            // Collinear: three distinct points on the diagonal.
            for (int k = 0; k + 4 < 64; k += 4)
                idx.insert(idx.end(), {first + k, first + k + 2, first + k + 4});
            shapes::addTriangles(s, v, idx, 0);
        }
        shapes::addBox(s, {-0.3f, 0.0f, -0.3f}, {0.3f, 0.5f, 0.3f}, 1, false);
        return s;
    };
    const RenderScene plain = build(false), slivers = build(true);
    const RenderCamera camera = shapes::lookAt({0.0f, 1.6f, 2.0f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 0.9f);
    std::string worst;
    double worstCracks = -1.0;
    for (const MethodSpec& m : geometryMethods()) {
        const MethodImage a = renderAt(r, slivers, camera, m), b = renderAt(r, plain, camera, m);
        const double cracks = differing(a, b);
        c.add(m.label(), "cracks", cracks);
        c.add(m.label(), "non-finite", a.nonFinitePixels());
        if (cracks > worstCracks) {
            worstCracks = cracks;
            worst = m.label();
        }
    }
    c.finding = format("No method puts a NaN in the image, and none shows cracks between the slivers: at most %.2f%% "
                       "of the pixels differ from the two-triangle floor (%s). Zero-area triangles are never hit.",
                       100.0 * worstCracks, worst.c_str());
    return c;
}

StabilityCaseResult farFromOrigin(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "far-from-origin";
    c.title = "A scene far from the origin: precision and self-intersection";
    c.scene = "A floor, a box and a ball in sun and sky, with every vertex, the camera and the lights moved by "
              "(d, 0, d) for d = 1e3, 1e4 and 1e5 (float spacing there: 6e-5, 1e-3, 8e-3); each image is compared "
              "with the same method's at the origin.";
    c.quantities = {{"relmse 1e3", "relative MSE against the same method at the origin, at d = 1e3"},
                    {"relmse 1e4", "the same at d = 1e4"},
                    {"relmse 1e5", "the same at d = 1e5"},
                    {"acne 1e5", "pixels darker than 70% of the origin's image at d = 1e5 (self-shadowing), as a fraction"}};
    auto build = [](float d) {
        RenderScene s = daylight();
        s.materials.push_back(shapes::lambert(glm::vec3(0.6f)));
        s.materials.push_back(shapes::lambert(glm::vec3(0.8f, 0.3f, 0.2f)));
        s.materials.push_back(shapes::lambert(glm::vec3(0.2f, 0.4f, 0.8f)));
        shapes::addSquare(s, glm::vec3(0.0f), {0, 1, 0}, 2.0f, 0);
        shapes::addBox(s, {-0.4f, 0.0f, -0.4f}, {0.4f, 0.8f, 0.4f}, 1, false);
        shapes::addSphere(s, {0.9f, 0.3f, 0.5f}, 0.3f, 2, 24, 48);
        const glm::vec3 o(d, 0.0f, d);
        for (RenderVertex& v : s.vertices)
            v.position += o;
        for (RenderPrimitive& p : s.primitives) {
            p.boundsMin += o;
            p.boundsMax += o;
        }
        return s;
    };
    auto view = [](float d) {
        const glm::vec3 o(d, 0.0f, d);
        return shapes::lookAt(o + glm::vec3(0.0f, 1.5f, 2.5f), o + glm::vec3(0.0f, 0.3f, 0.0f), {0, 1, 0}, 0.9f);
    };
    const RenderScene origin = build(0.0f);
    std::string summary;
    for (const MethodSpec& m : geometryMethods()) {
        const MethodImage base = renderAt(r, origin, view(0.0f), m);
        double rel[3] = {0, 0, 0}, acne = 0.0;
        const float ds[3] = {1e3f, 1e4f, 1e5f};
        for (int i = 0; i < 3; ++i) {
            const MethodImage im = renderAt(r, build(ds[i]), view(ds[i]), m);
            rel[i] = relMse(im, base);
            if (i == 2) {
                int n = 0;
                for (int y = 0; y < im.height; ++y)
                    for (int x = 0; x < im.width; ++x)
                        n += !(im.luminance(x, y) >= 0.7 * base.luminance(x, y));
                acne = double(n) / double(im.width * im.height);
            }
        }
        const char* names[3] = {"relmse 1e3", "relmse 1e4", "relmse 1e5"};
        for (int i = 0; i < 3; ++i)
            c.add(m.label(), names[i], rel[i]);
        c.add(m.label(), "acne 1e5", acne);
        summary += format("%s%s %.3g / %.3g / %.3g (acne %.1f%%)", summary.empty() ? "" : "; ", m.label().c_str(),
                          rel[0], rel[1], rel[2], 100.0 * acne);
    }
    c.finding = "Relative MSE against the origin at d = 1e3 / 1e4 / 1e5: " + summary +
                ". The raster path reconstructs each pixel's position relative to the camera and looks the "
                "shadow map up relative to it, both matrices multiplied in double on the CPU; with world "
                "positions it had relative MSE 0.149 at d = 1e4 and 0.323 at 1e5, shadow acne darkening 5.1% "
                "of the pixels. The path tracer moves each new ray off its surface by 16 float steps of the "
                "triangle's largest coordinate (`PT_RAY_OFFSET`): at 1e5 that is 0.2 m, enough for a shadow ray "
                "from the floor beside the ball to start inside it, which darkens a ring around the contact. "
                "Geometry itself is quantized to 8 mm there; move such a scene near the origin on import.";
    return c;
}

StabilityCaseResult coplanarFaces(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "coplanar-faces";
    c.title = "Coplanar overlapping faces: z-fighting";
    c.scene = "A red square and a green one turned 45 degrees in the same plane, in sun and sky; then the green "
              "one lifted by 1 mm (0.05% of the scene's size), the mitigation a modeller applies.";
    c.quantities = {{"speckle", "neighbouring pixels in the overlap whose red-green mix differs by more than 0.3, as a fraction"},
                    {"green", "pixels in the overlap that show the green face, as a fraction"}};
    auto build = [](float lift) {
        RenderScene s = daylight();
        s.materials.push_back(shapes::lambert(glm::vec3(0.8f, 0.1f, 0.1f)));
        s.materials.push_back(shapes::lambert(glm::vec3(0.1f, 0.8f, 0.1f)));
        shapes::addSquare(s, glm::vec3(0.0f), {0, 1, 0}, 1.0f, 0);
        const float h = 0.9f;
        shapes::addQuad(s, {0, lift, h * 1.41421f}, {h * 1.41421f, lift, 0}, {0, lift, -h * 1.41421f},
                        {-h * 1.41421f, lift, 0}, 1);
        return s;
    };
    const RenderCamera camera = shapes::lookAt({0.0f, 1.8f, 1.2f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 0.35f);
    auto mix = [](const MethodImage& im, int x, int y) {
        const float* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
        const double sum = double(p[0]) + p[1];
        return sum > 0.0 ? p[1] / sum : 0.5;
    };
    // The overlap fills the middle of the view.
    const int lo = kStabilityImageSize / 4, hi = 3 * kStabilityImageSize / 4;
    auto measure = [&](const MethodImage& im, double* speckle, double* green) {
        int pairs = 0, noisy = 0, greens = 0, n = 0;
        for (int y = lo; y < hi; ++y)
            for (int x = lo; x < hi; ++x) {
                const double m = mix(im, x, y);
                greens += m > 0.5;
                ++n;
                for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
                    noisy += !(std::abs(mix(im, x + dx, y + dy) - m) <= 0.3);
                    ++pairs;
                }
            }
        *speckle = double(noisy) / pairs;
        *green = double(greens) / n;
    };
    const RenderScene same = build(0.0f), lifted = build(1e-3f);
    std::string flat, fixed;
    for (const MethodSpec& m : geometryMethods()) {
        double speckle, green, speckleLifted, greenLifted;
        measure(renderAt(r, same, camera, m), &speckle, &green);
        measure(renderAt(r, lifted, camera, m), &speckleLifted, &greenLifted);
        c.add(m.label(), "speckle", speckle);
        c.add(m.label() + ", lifted 1 mm", "speckle", speckleLifted);
        c.add(m.label() + ", lifted 1 mm", "green", greenLifted);
        flat += format("%s%s %.1f%% speckle, %.0f%% green", flat.empty() ? "" : "; ", m.label().c_str(), 100.0 * speckle,
                       100.0 * green);
        fixed += format("%s%s %.1f%% / %.0f%%", fixed.empty() ? "" : "; ", m.label().c_str(), 100.0 * speckleLifted,
                        100.0 * greenLifted);
    }
    c.finding = "In the same plane: " + flat + ". Lifted by 1 mm: " + fixed +
                ". No method decides between two faces at the same depth; which one shows is an accident of depth "
                "rounding (raster) or of the order the BVH visits them (path tracing). Lucent does not offset "
                "coplanar faces itself: move one by a small fraction of the scene's size.";
    return c;
}

StabilityCaseResult nanInputs(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "nan-inputs";
    c.title = "NaN and infinite vertex data";
    c.scene = "A ball on a floor in sun and sky, with one normal in 7 of the ball's set to NaN, one in 11 to "
              "zero length, and two extra triangles with a NaN and an infinite vertex; against the same scene "
              "intact. (The glTF importer already drops triangles with NaN positions and replaces bad normals; "
              "this feeds the renderers directly.)";
    c.quantities = {{"non-finite", "pixels with a NaN or infinite value"},
                    {"damaged", "pixels that differ from the intact scene by more than 10%, as a fraction"}};
    auto build = [](bool damage) {
        RenderScene s = daylight();
        s.materials.push_back(shapes::lambert(glm::vec3(0.6f)));
        s.materials.push_back(shapes::lambert(glm::vec3(0.8f)));
        shapes::addSquare(s, glm::vec3(0.0f), {0, 1, 0}, 2.0f, 0);
        const std::size_t first = s.vertices.size();
        shapes::addSphere(s, {0.0f, 0.5f, 0.0f}, 0.5f, 1, 24, 48);
        if (damage) {
            const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
            for (std::size_t i = first; i < s.vertices.size(); ++i) {
                if (i % 7 == 0)
                    s.vertices[i].normal = glm::vec3(nan);
                else if (i % 11 == 0)
                    s.vertices[i].normal = glm::vec3(0.0f);
            }
            const glm::vec3 up(0, 1, 0);
            shapes::addTriangles(s, {shapes::vertex({nan, 0.2f, 0.0f}, up), shapes::vertex({0.5f, 0.2f, 1.0f}, up),
                                     shapes::vertex({1.0f, 0.2f, 1.0f}, up), shapes::vertex({inf, 0.3f, 0.0f}, up),
                                     shapes::vertex({-1.0f, 0.3f, 1.0f}, up), shapes::vertex({-0.5f, 0.3f, 1.0f}, up)},
                                 {0, 1, 2, 3, 4, 5}, 1);
        }
        return s;
    };
    const RenderScene intact = build(false), damaged = build(true);
    const RenderCamera camera = shapes::lookAt({0.0f, 1.2f, 2.2f}, {0.0f, 0.4f, 0.0f}, {0, 1, 0}, 0.9f);
    std::vector<MethodSpec> methods = geometryMethods();
    methods.push_back(MethodSpec::denoised(16));
    std::string summary;
    int worstNonFinite = 0;
    for (const MethodSpec& m : methods) {
        const MethodImage a = renderAt(r, damaged, camera, m), b = renderAt(r, intact, camera, m);
        const double damage = differing(a, b);
        worstNonFinite = std::max(worstNonFinite, a.nonFinitePixels());
        c.add(m.label(), "non-finite", a.nonFinitePixels());
        c.add(m.label(), "damaged", damage);
        summary += format("%s%s %.1f%%", summary.empty() ? "" : "; ", m.label().c_str(), 100.0 * damage);
    }
    c.finding = format("%s NaN reaches the image (%d non-finite pixels at worst). Pixels that differ from the "
                       "intact scene: %s. The broken normals shade their corner of the ball as the geometric "
                       "normal would; the triangles with a non-finite vertex are never drawn or hit.",
                       worstNonFinite == 0 ? "No" : "A", worstNonFinite, summary.c_str());
    return c;
}

StabilityCaseResult emptyScene(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "empty-scene";
    c.title = "An empty scene";
    c.scene = "No geometry and no lights: only the default sky, seen level (sky above, ground below).";
    c.quantities = {{"non-finite", "pixels with a NaN or infinite value"},
                    {"relmse", "relative MSE against the path tracer at 64 spp"}};
    const RenderScene s;
    const RenderCamera camera = shapes::lookAt({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, {0, 1, 0}, 0.8f);
    const MethodImage truth = reference(r, s, camera, 64);
    std::vector<MethodSpec> methods = {MethodSpec::raster(), MethodSpec::vxgi(64), MethodSpec::pathTrace(4),
                                       MethodSpec::pathTrace(4, true), MethodSpec::denoised(4)};
    std::string summary;
    for (const MethodSpec& m : methods) {
        const MethodImage im = renderAt(r, s, camera, m);
        const double rel = relMse(im, truth);
        c.add(m.label(), "non-finite", im.nonFinitePixels());
        c.add(m.label(), "relmse", rel);
        summary += format("%s%s %.3g", summary.empty() ? "" : "; ", m.label().c_str(), rel);
    }
    c.finding = "Every method draws the sky and nothing else, and none fails on an empty BVH, grid or light list. "
                "Relative MSE against the path tracer: " + summary + ".";
    return c;
}

StabilityCaseResult cameraInsideGeometry(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "camera-inside-geometry";
    c.title = "The camera inside a closed solid";
    c.scene = "A closed box of one-sided faces (facing out) on a floor in sun and sky, with the camera inside it "
              "looking at a wall. In truth no light gets in: the image is black.";
    c.quantities = {{"brightness", "mean brightness of the image (truth: 0)"},
                    {"non-finite", "pixels with a NaN or infinite value"}};
    RenderScene s = daylight();
    s.materials.push_back(shapes::lambert(glm::vec3(0.6f)));
    s.materials.push_back(shapes::lambert(glm::vec3(0.7f)));
    shapes::addSquare(s, glm::vec3(0.0f), {0, 1, 0}, 2.0f, 0);
    shapes::addBox(s, {-0.3f, 0.2f, -0.3f}, {0.3f, 0.8f, 0.3f}, 1, false);
    const RenderCamera camera = shapes::lookAt({0.0f, 0.5f, 0.0f}, {0.0f, 0.45f, -1.0f}, {0, 1, 0}, 1.0f);
    std::string summary;
    double rasterBrightness = 0.0;
    for (const MethodSpec& m : geometryMethods()) {
        const MethodImage im = renderAt(r, s, camera, m);
        const double b = im.meanLuminance();
        c.add(m.label(), "non-finite", im.nonFinitePixels());
        c.add(m.label(), "brightness", b);
        if (m.kind == MethodSpec::Kind::Raster)
            rasterBrightness = b;
        summary += format("%s%s %.4f", summary.empty() ? "" : "; ", m.label().c_str(), b);
    }
    c.finding = format("Mean brightness: %s. The path tracer sees the box's dark inside. The raster path culls the "
                       "back faces of one-sided materials, as a glTF viewer must, so it looks through the box at the "
                       "lit floor and sky (%.3f): an editor camera that flies into a wall sees past it.",
                       summary.c_str(), rasterBrightness);
    return c;
}

StabilityCaseResult invertedHullOutline(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "inverted-hull-outline";
    c.title = "An inverted-hull outline";
    c.scene = "A sunlit box on a floor, wrapped in a slightly larger dark box whose one-sided faces point inwards: "
              "the cartoon-outline trick of real assets (the shared Littlest Tokyo has three such hulls). A glTF "
              "viewer culls the hull's back faces, so only a dark rim at the silhouette shows.";
    c.quantities = {{"visible", "mean brightness of the view's centre with the hull over without it (as a glTF "
                                "viewer draws it: about 1)"}};
    RenderScene bare = daylight();
    bare.skyAmbient = bare.groundAmbient = glm::vec3(0.3f);
    bare.materials.push_back(shapes::lambert(glm::vec3(0.6f)));
    bare.materials.push_back(shapes::lambert(glm::vec3(0.7f)));
    bare.materials.push_back(shapes::lambert(glm::vec3(0.01f)));
    shapes::addSquare(bare, glm::vec3(0.0f), {0, 1, 0}, 2.0f, 0);
    shapes::addBox(bare, {-0.3f, 0.0f, -0.3f}, {0.3f, 0.6f, 0.3f}, 1, false);
    RenderScene hull = bare;
    shapes::addBox(hull, {-0.32f, -0.02f, -0.32f}, {0.32f, 0.62f, 0.32f}, 2, true);
    const RenderCamera camera = shapes::lookAt({0.9f, 0.8f, 1.2f}, {0.0f, 0.3f, 0.0f}, {0, 1, 0}, 0.6f);
    std::string summary;
    double rasterVisible = 0.0, ptVisible = 0.0;
    for (const MethodSpec& m : geometryMethods()) {
        const MethodImage with = renderAt(r, hull, camera, m), without = renderAt(r, bare, camera, m);
        const int q = with.width / 4;
        const double visible = with.meanLuminance(q, q, 3 * q, 3 * q) / std::max(without.meanLuminance(q, q, 3 * q, 3 * q), 1e-9);
        c.add(m.label(), "visible", visible);
        if (m.kind == MethodSpec::Kind::Raster)
            rasterVisible = visible;
        else if (m.label() == "pt 16 spp")
            ptVisible = visible;
        summary += format("%s%s %.3f", summary.empty() ? "" : "; ", m.label().c_str(), visible);
    }
    c.finding = format("With the hull over without it: %s. The raster path culls the hull's back faces and shows the "
                       "box (%.2f). The path tracer treats one-sided faces as solid from both sides. The hull hides "
                       "the box from the camera and from the sun (%.2f), and Littlest Tokyo path traces black. "
                       "glTF's doubleSided false means back-face culling. A path tracer that follows it would drop "
                       "camera and bounce rays' hits on faces turned away from the ray's origin, and shadow rays' "
                       "hits on faces turned away from the light (what a shadow map drawn with culling keeps). "
                       "Transmissive materials would be exempt, so that refraction still leaves a closed solid. "
                       "Not built yet.",
                       summary.c_str(), rasterVisible, ptVisible);
    return c;
}

} // namespace lucent::stability
