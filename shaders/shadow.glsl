// Directional shadow map lookup with 3x3 PCF on a hardware comparison sampler.
layout(binding = 5) uniform sampler2DShadow uShadowMap;
// The map's view-projection times a translation to uShadowOrigin (the camera, or any point near
// what is drawn), multiplied in double on the CPU: lookups take positions relative to that
// origin, small numbers that keep their precision in a scene far from the world's origin, where
// a world position of 1e4 has only millimetres left and the map's matrix subtracts it again.
uniform mat4 uShadowViewProjRelative;
uniform vec3 uShadowOrigin;
uniform int uShadowLight; // index of the light that casts the map, -1 = none
uniform float uShadowWorldTexel; // world units per shadow texel: scales the normal offset

/// relativePos: the surface point minus uShadowOrigin.
float directionalShadow(vec3 relativePos, vec3 N, vec3 L)
{
    // Normal offset against acne; scaled with the grazing angle.
    float texel = 1.0 / float(textureSize(uShadowMap, 0).x);
    float slope = clamp(1.0 - dot(N, L), 0.0, 1.0);
    vec4 p = uShadowViewProjRelative * vec4(relativePos + N * (0.75 + 2.0 * slope) * uShadowWorldTexel, 1.0);
    vec3 uvz = p.xyz / p.w * 0.5 + 0.5;
    if (uvz.x < 0.0 || uvz.x > 1.0 || uvz.y < 0.0 || uvz.y > 1.0 || uvz.z > 1.0)
        return 1.0;
    float sum = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            sum += texture(uShadowMap, vec3(uvz.xy + vec2(x, y) * texel, uvz.z - 0.0005));
    return sum / 9.0;
}

// Point and spot light shadows (renderer/passes/ShadowCubePass): cube k of the array holds
// light uPointShadowLight[k]'s distance / uPointShadowFar[k].
layout(binding = 14) uniform samplerCubeArrayShadow uPointShadows;
uniform int uPointShadowCount;
uniform int uPointShadowLight[4];
uniform float uPointShadowFar[4];

/// Visibility of the point or spot light `lightIndex` at worldPos (1 where it casts no shadow).
float pointShadow(int lightIndex, vec3 worldPos, vec3 N, vec3 lightPos)
{
    for (int k = 0; k < uPointShadowCount; ++k) {
        if (uPointShadowLight[k] != lightIndex)
            continue;
        // A normal offset of a texel at this distance against acne (a 90-degree face spans
        // twice the distance).
        float dist = distance(worldPos, lightPos);
        float texel = 2.0 * dist / float(textureSize(uPointShadows, 0).x);
        vec3 v = worldPos + N * 1.5 * texel - lightPos;
        return texture(uPointShadows, vec4(v, float(k)), length(v) / uPointShadowFar[k] - 1e-4);
    }
    return 1.0;
}
