// The medium a path travels through, for KHR_materials_volume: absorption only (Beer-Lambert, no
// scattering inside), shared by the CPU backend (C++) and GLSL.
//
// A surface with a volume (thicknessFactor > 0, not thin-walled) bounds a closed mesh whose front
// faces point outwards: a transmission through a front face enters the mesh's medium, one through
// a back face leaves it. A path keeps two media, the one it is in and the one it returns to when
// it leaves that one, so a volume inside another (a liquid in a glass, a bubble in a block) is
// tracked; a third level of nesting loses the outermost medium (leaving the innermost volume
// returns to the middle one, leaving that returns to air). Paths start in air: a camera inside a
// volume sees no absorption until its path has entered one through a front face.
#ifndef LUCENT_MEDIUM_H
#define LUCENT_MEDIUM_H
#include "Prelude.h"

SHARED_BEGIN

struct Medium
{
    vec3 current; // attenuation coefficient where the path is, per unit of world length (0: air)
    vec3 outer;   // the coefficient it returns to on leaving `current` through a back face
};

FN Medium airMedium()
{
    Medium m;
    m.current = vec3(0.0f);
    m.outer = vec3(0.0f);
    return m;
}

/// The fraction of light left after a distance t through a medium of coefficient sigma:
/// exp(-sigma t) per channel, and exactly 1 where sigma is 0 (also for an infinite t, a ray
/// escaping through an open mesh: its absorbed channels go to zero, the others are kept).
FN vec3 mediumTransmittance(vec3 sigma, float t)
{
    t = max(t, 0.0f);
    return vec3(sigma.x > 0.0f ? exp(-sigma.x * t) : 1.0f, sigma.y > 0.0f ? exp(-sigma.y * t) : 1.0f,
                sigma.z > 0.0f ? exp(-sigma.z * t) : 1.0f);
}

/// The media on the side of a surface a ray leaves towards: `transmitted` when that is the far
/// side from where the path came (front: it came from the surface's front), `sigma` the surface's
/// own medium. Reflections and thin-walled surfaces change nothing.
FN Medium mediumAfter(Medium m, bool transmitted, bool front, bool thinWalled, vec3 sigma)
{
    if (!transmitted || thinWalled)
        return m;
    if (front) {
        m.outer = m.current;
        m.current = sigma;
    } else {
        m.current = m.outer;
        m.outer = vec3(0.0f);
    }
    return m;
}

SHARED_END
#endif
