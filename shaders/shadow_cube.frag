#version 450 core
// Point-light shadow faces (renderer/passes/ShadowCubePass): depth is the distance to the light
// over the light's far distance, so one comparison serves all six faces of the cube.
#include "material.glsl"

in vec3 vWorldPos;

uniform vec3 uLightPosition;
uniform float uFar;

void main()
{
    GpuMaterial m = currentMaterial();
    if (m.alphaMode == ALPHA_MASK && baseColor(m).a < m.alphaCutoff)
        discard;
    gl_FragDepth = clamp(distance(vWorldPos, uLightPosition) / uFar, 0.0, 1.0);
}
