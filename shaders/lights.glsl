// KHR_lights_punctual evaluation: direction to the light and the radiance arriving.
layout(std430, binding = 1) readonly buffer Lights { GpuLight lights[]; };
uniform int uLightCount;

// glTF's recommended range window: smooth cut-off to zero at `range`.
float rangeAttenuation(float dist, float range)
{
    if (range <= 0.0)
        return 1.0;
    float r = dist / range;
    return clamp(1.0 - r * r * r * r, 0.0, 1.0);
}

/// Fills L (unit, towards the light) and returns the incident radiance scale (colour * intensity
/// * falloff). Directional lights point along directionRange.xyz.
vec3 incidentLight(GpuLight light, vec3 worldPos, out vec3 L)
{
    int type = int(light.positionType.w);
    vec3 color = light.colorIntensity.rgb;
    if (type == LIGHT_DIRECTIONAL) {
        L = -normalize(light.directionRange.xyz);
        return color;
    }
    vec3 toLight = light.positionType.xyz - worldPos;
    float dist2 = max(dot(toLight, toLight), 1e-8);
    float dist = sqrt(dist2);
    L = toLight / dist;
    float atten = rangeAttenuation(dist, light.directionRange.w) / dist2;
    if (type == LIGHT_SPOT) {
        float cd = dot(normalize(light.directionRange.xyz), -L);
        float t = clamp((cd - light.cone.x) * light.cone.y, 0.0, 1.0);
        atten *= t * t;
    }
    return color * atten;
}
