#version 450 core
#ifdef CUBE_LAYERED
#extension GL_ARB_shader_viewport_layer_array : require
#endif
// Shared vertex stage of the G-buffer, forward, shadow and highlight passes, and of voxelization
// (with VOXELIZE defined: the grid box mapped onto the clip cube, seen along uAxis, no camera).
// With GBUFFER defined it also passes this and the previous frame's clip position on, for the
// G-buffer's screen-space velocity.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

uniform mat4 uModel;
uniform mat4 uViewProj;
// 1: drawn by glMultiDrawElementsIndirect, a batch of instances at once (drawScene): the model
// matrix is the draw's instance's. GLSL 4.50 has no gl_BaseInstance, so the instance's index
// comes in as an instanced attribute that baseInstance offsets (CullPass::drawIds).
uniform int uDrawTable;
layout(location = 6) in uint inDrawInstance;
layout(binding = 15) uniform samplerBuffer uDrawWorlds; // CullPass::worlds, four texels a matrix
#ifdef CUBE_LAYERED
// Point-light shadows in one draw per light (ShadowCubePass): instance i renders cube face i
// into layer uCubeBase + i of the cube-map array.
uniform mat4 uFaceViewProj[6];
uniform int uCubeBase;
#endif
#ifdef GBUFFER
uniform mat4 uPrevViewProj;
uniform mat4 uPrevModel;
uniform int uHasPrevModel; // 0: the instance did not move (or is new): its previous matrix is uModel
layout(binding = 13) uniform samplerBuffer uDrawPreviousWorlds; // with uDrawTable: last frame's, by instance
uniform vec2 uJitter;      // the NDC offset uViewProj holds (TAA), kept out of the velocity
out vec4 vClip;
out vec4 vPrevClip;
#endif
#ifdef VOXELIZE
uniform vec3 uGridMin;
uniform vec3 uGridMax;
uniform int uAxis; // 0: seen along x, 1: along y, 2: along z
#endif

out vec3 vWorldPos;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;
out vec2 vUv1;
out vec4 vColor;

mat4 matrixAt(samplerBuffer table, uint index)
{
    int t = int(index) * 4;
    return mat4(texelFetch(table, t), texelFetch(table, t + 1), texelFetch(table, t + 2), texelFetch(table, t + 3));
}

void main()
{
    mat4 model = uDrawTable != 0 ? matrixAt(uDrawWorlds, inDrawInstance) : uModel;
    vec4 world = model * vec4(inPosition, 1.0);
    // Inverse-transpose keeps normals perpendicular under non-uniform scale.
    mat3 normalMatrix = transpose(inverse(mat3(model)));
    vWorldPos = world.xyz;
    vNormal = normalMatrix * inNormal;
    vUv = inUv;
    vUv1 = inUv1;
    vColor = inColor;
    vTangent = vec4(mat3(model) * inTangent.xyz, inTangent.w);
#ifdef VOXELIZE
    // A swizzle instead of a geometry shader: drawn once per axis, each triangle is rasterized
    // along every axis, so one seen edge-on along one axis is still covered along another.
    vec3 ndc = (world.xyz - uGridMin) / (uGridMax - uGridMin) * 2.0 - 1.0;
    gl_Position = vec4(uAxis == 0 ? ndc.yzx : uAxis == 1 ? ndc.zxy : ndc, 1.0);
#elif defined(CUBE_LAYERED)
    gl_Layer = uCubeBase + gl_InstanceID;
    gl_Position = uFaceViewProj[gl_InstanceID] * world;
#else
    gl_Position = uViewProj * world;
#endif
#ifdef GBUFFER
    vClip = vec4(gl_Position.xy - uJitter * gl_Position.w, gl_Position.zw);
    mat4 previous = uHasPrevModel == 0 ? model : uDrawTable != 0 ? matrixAt(uDrawPreviousWorlds, inDrawInstance) : uPrevModel;
    vPrevClip = uPrevViewProj * (previous * vec4(inPosition, 1.0));
#endif
}
