#version 450 core
// Temporal anti-aliasing's resolve (renderer/passes/TaaPass): this frame's jittered HDR image
// blended into the history reprojected along the G-buffer's velocity (taken from the nearest
// surface of the 3x3 neighbourhood, so an edge moves with its foreground), with the history
// clipped towards the neighbourhood's mean within the box its colours' mean and deviation
// span in YCoCg (Salvi's variance clipping, Karis's "High Quality Temporal Supersampling"),
// so what the history remembers of a surface that is no longer there cannot ghost. Each texel's
// history counts its frames (alpha) up to uMaxFrames: a still view converges to the mean of
// about that many jittered frames; a pixel whose history left the screen starts over. Blending
// weighs each colour by 1 / (1 + its luma above 1) so one bright sample does not flicker, while
// edges between displayable colours average without bias (a plain 1 / (1 + luma) darkens a
// black-white edge: test_taa's error against supersampling doubled with it).
layout(local_size_x = 8, local_size_y = 8) in;

#include "taa_common.glsl"

layout(binding = 1) uniform sampler2D uColor;   // this frame, linear HDR
layout(binding = 2) uniform sampler2D uHistory; // rgb: the last resolve, a: its frame count
layout(binding = 3) uniform sampler2D uDepth;
layout(binding = 4) uniform sampler2D uVelocityNormal; // xy: uv motion since the last frame
layout(binding = 0, rgba16f) uniform writeonly image2D uResolved;

uniform ivec2 uSize;
uniform int uHasHistory;
uniform float uMaxFrames;
// What the history may count this frame: uMaxFrames, or 1 on a view's first still frame after
// motion (TaaPass::resolve), so the motion's frames fade out of the still average.
uniform float uHistoryFrames;
// Last frame's clip position of this frame's (unjittered) NDC point, for what has no velocity
// of its own: the sky (depth 1, a direction), which only the camera's turn moves.
uniform mat4 uReproject;
// 1: nothing moved since the last frame, so the history is exact: kept as it is (no clip) and
// averaged without luma weights, which would bias a small bright light's average towards the
// dark frames (measured: a 50-radiance emitter of a pixel or two kept 18% of its energy
// clipped and weighted, 100% this way).
uniform int uStill;

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    vec3 current = finite(texelFetch(uColor, px, 0).rgb);
    // The neighbourhood's moments and its nearest surface.
    vec3 m1 = vec3(0.0), m2 = vec3(0.0);
    float nearest = 2.0;
    ivec2 nearestPx = px;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            ivec2 q = clamp(px + ivec2(x, y), ivec2(0), uSize - 1);
            vec3 c = toYCoCg(finite(texelFetch(uColor, q, 0).rgb));
            m1 += c;
            m2 += c * c;
            float d = texelFetch(uDepth, q, 0).r;
            if (d < nearest) {
                nearest = d;
                nearestPx = q;
            }
        }
    vec2 uv = (vec2(px) + 0.5) / vec2(uSize);
    vec2 prevUv;
    if (nearest < 1.0) {
        prevUv = uv - texelFetch(uVelocityNormal, nearestPx, 0).xy;
    } else {
        vec4 prevClip = uReproject * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
        prevUv = prevClip.w > 0.0 ? prevClip.xy / prevClip.w * 0.5 + 0.5 : vec2(-1.0);
    }
    if (uHasHistory == 0 || any(lessThan(prevUv, vec2(0.0))) || any(greaterThan(prevUv, vec2(1.0)))) {
        imageStore(uResolved, px, vec4(current, 1.0));
        return;
    }
    vec4 history = texture(uHistory, prevUv);
    vec3 mean = m1 / 9.0;
    vec3 sigma = sqrt(max(m2 / 9.0 - mean * mean, 0.0));
    // Clip the history along the line to the mean into the box mean +- sigma.
    vec3 h = toYCoCg(finite(history.rgb));
    vec3 offset = h - mean;
    vec3 extent = sigma + 1e-5;
    vec3 units = abs(offset / extent);
    float outside = max(units.x, max(units.y, units.z));
    if (outside > 1.0 && uStill == 0)
        h = mean + offset / outside;
    vec3 clipped = fromYCoCg(h);
    float frames = clamp(history.a, 1.0, uHistoryFrames);
    float alpha = 1.0 / (frames + 1.0);
    // Above luma 1 only: an edge between displayable colours averages without bias.
    float wc = alpha, wh = 1.0 - alpha;
    if (uStill == 0) {
        wc /= 1.0 + max(toYCoCg(current).x - 1.0, 0.0);
        wh /= 1.0 + max(h.x - 1.0, 0.0);
    }
    vec3 resolved = (current * wc + clipped * wh) / (wc + wh);
    imageStore(uResolved, px, vec4(resolved, min(frames + 1.0, uMaxFrames)));
}
