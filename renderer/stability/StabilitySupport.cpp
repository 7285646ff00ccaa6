#include "StabilityCases.h"

#include "metrics/ImageMetrics.h"

#include <algorithm>

namespace lucent::stability {

MethodImage reference(MethodRenderer& r, const RenderScene& scene, const RenderCamera& camera, int spp)
{
    MethodSpec m = MethodSpec::pathTrace(spp);
    // The judged renders use seed 0: with the same seed a reference's first passes would be their
    // own samples and their error would read lower than it is.
    m.seed = 0x9e3779b9u;
    return renderAt(r, scene, camera, m);
}

MethodImage renderAt(MethodRenderer& r, const RenderScene& scene, const RenderCamera& camera, const MethodSpec& m)
{
    return r.render(scene, camera, m, kStabilityImageSize, kStabilityImageSize);
}

double relMse(const MethodImage& image, const MethodImage& reference)
{
    return metrics::relativeMse(metrics::ImageView(image.rgb, image.width, image.height, 3),
                                metrics::ImageView(reference.rgb, reference.width, reference.height, 3));
}

} // namespace lucent::stability
