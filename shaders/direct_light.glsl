// Direct light from the punctual lights at one surface point, with the shadow maps (or, with
// RAY_TRACED_SHADOWS defined, a shadow ray per light through the scene BVH: the including
// shader declares scene_traversal.glsl's buffers first). Shared by the deferred lighting pass
// and the forward pass of blended surfaces. Needs brdf.glsl, lights.glsl and shadow.glsl.

#ifdef RAY_TRACED_SHADOWS
#include "shared/BvhNode.h"
#include "shared/GpuSceneTypes.h"
// GpuSceneBvh::bind(2): bindings 0 and 1 are the material and light tables.
layout(std430, binding = 2) readonly buffer BvhNodes { GpuBvhNode bvhNodes[]; };
layout(std430, binding = 3) readonly buffer BvhRefs { uint bvhTriangleRefs[]; };
layout(std430, binding = 4) readonly buffer BvhTriangles { float bvhTriangles[]; };
layout(std430, binding = 5) readonly buffer SceneEntries { SceneEntry sceneEntries[]; };
uniform float uSceneRadius; // how far a shadow ray towards a directional light must go
#include "scene_traversal.glsl"

/// 1 where nothing lies between p (already offset off its surface) and the light, 0 otherwise.
float rayTracedShadow(vec3 p, vec3 L, float dist)
{
    SceneHitInfo h = sceneTrace(p, L, 0.0, dist, true);
    return h.triangle == BVH_NO_HIT ? 1.0 : 0.0;
}
#endif

/// P: the surface point; relativeP: the same minus uShadowOrigin, as precise as the caller has it
/// (the shadow map lookup's position). geomN: the side of the surface the light is judged from
/// (normal offset of the shadow lookup).
vec3 directLight(vec3 P, vec3 relativeP, vec3 geomN, vec3 N, vec3 V, vec3 diffuseAlbedo, vec3 f0, float f90,
                 float roughness)
{
    vec3 color = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L;
        vec3 radiance = incidentLight(lights[i], P, L);
        if (dot(N, L) <= 0.0 || dot(radiance, radiance) <= 0.0)
            continue;
#ifdef RAY_TRACED_SHADOWS
        bool directional = int(lights[i].positionType.w) == LIGHT_DIRECTIONAL;
        float dist = directional ? uSceneRadius * 4.0 : distance(P, lights[i].positionType.xyz);
        // Off the surface by a little more than float precision at this distance from the origin.
        float offset = 1e-4 * (1.0 + max(max(abs(P.x), abs(P.y)), abs(P.z)));
        vec3 origin = P + geomN * offset * (dot(geomN, L) < 0.0 ? -1.0 : 1.0);
        radiance *= rayTracedShadow(origin, L, max(dist - 2.0 * offset, 0.0));
#else
        if (i == uShadowLight)
            radiance *= directionalShadow(relativeP, geomN, L);
        else
            radiance *= pointShadow(i, P, geomN, lights[i].positionType.xyz);
#endif
        color += evaluateBrdfF0(N, V, L, diffuseAlbedo, f0, f90, roughness) * radiance;
    }
    return color;
}

/// The sky/ground hemisphere that stands in for indirect light where VXGI does not replace it:
/// diffuse sees it along N, the specular lobe along the reflected view ray.
vec3 ambientLight(vec3 N, vec3 V, vec3 diffuseColor, vec3 specularColor, vec3 sky, vec3 ground)
{
    vec3 R = reflect(-V, N);
    vec3 ambientDiffuse = mix(ground, sky, N.y * 0.5 + 0.5);
    vec3 ambientSpecular = mix(ground, sky, smoothstep(-0.2, 0.2, R.y));
    return ambientDiffuse * diffuseColor + ambientSpecular * specularColor;
}
