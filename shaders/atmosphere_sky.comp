#version 450 core
// The atmosphere's sky behind everything (renderer/passes/AtmospherePass): every pixel the
// G-buffer left empty (depth 1) takes the radiance of its view direction from the table
// atmosphere_lut.comp filled, in place of the flat sky colour; below the horizon, the horizon's
// haze fading into the scene's ground colour.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uLut;
layout(binding = 0, rgba16f) uniform writeonly image2D uColor;

uniform mat4 uInvViewProjRelative;
uniform ivec2 uSize;
uniform vec3 uSunDir;
uniform vec3 uGround; // the scene's ground colour, seen below the horizon through the haze

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    if (texelFetch(uDepth, px, 0).r < 1.0)
        return;
    vec2 ndc = (vec2(px) + 0.5) / vec2(uSize) * 2.0 - 1.0;
    vec4 far = uInvViewProjRelative * vec4(ndc, 1.0, 1.0);
    // An infinite far plane puts depth 1 at w = 0: the direction is xyz itself.
    vec3 d = normalize(abs(far.w) > 1e-6 ? far.xyz / far.w : far.xyz);
    if (abs(far.w) > 1e-6 && far.w < 0.0)
        d = -d;
    vec3 sunFlat = normalize(vec3(uSunDir.x, 0.0, uSunDir.z) + vec3(1e-6, 0.0, 0.0));
    vec3 side = vec3(-sunFlat.z, 0.0, sunFlat.x);
    float azimuth = atan(dot(d, side), dot(d, sunFlat));
    float elevation = asin(clamp(d.y, -1.0, 1.0));
    float e = elevation / 1.5707963;
    float y = 0.5 + 0.5 * sign(e) * sqrt(abs(e));
    vec2 uv = vec2(fract(azimuth / 6.2831853 + 1.0), y);
    vec3 sky = textureLod(uLut, uv, 0.0).rgb;
    if (d.y < 0.0) // the ground: the horizon's haze fading into the ground colour
        sky = mix(textureLod(uLut, vec2(uv.x, 0.5), 0.0).rgb, uGround, smoothstep(0.0, 0.1, -d.y));
    imageStore(uColor, px, vec4(sky, 1.0));
}
