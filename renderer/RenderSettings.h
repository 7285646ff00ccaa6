#pragma once

#include <glm/vec3.hpp>

namespace lucent {

/// VXGI's voxel grid: a cube of resolution^3 voxels over world-space bounds. Automatic bounds
/// follow the scene's bounding box (no more grid than the scene needs); explicit ones are what
/// the user set in the voxel-grid dock or the viewport's box handles.
struct VoxelGridSettings
{
    static constexpr int kMinResolution = 64, kMaxResolution = 512;
    int resolution = 128;         ///< voxels per axis, kMinResolution..kMaxResolution
    bool automaticBounds = true;  ///< true: min and max are ignored, the scene's box is used
    glm::vec3 min{-1.0f}, max{1.0f}; ///< world space, used when automaticBounds is false
    /// Six directional mip chains (a wall stays opaque to cones crossing it at every level)
    /// instead of one averaged chain, which lets light leak through thin walls.
    bool anisotropic = true;
    /// Light bounces held in the voxels beyond the direct light: each is one more voxelization
    /// whose surfaces add the diffuse light cone traced through the grid of the one before.
    static constexpr int kMaxBounces = 3;
    int bounces = 1;
    /// The grid moves with the camera: a box of the explicit bounds' size centred on the camera
    /// (for scenes larger than one grid can resolve), moved in whole voxels so the voxels do not
    /// swim, re-voxelized when it moves.
    bool followCamera = false;
    bool operator==(const VoxelGridSettings&) const = default;
};

/// The curve from scene radiance (after exposure) to display values.
enum class Tonemapper
{
    Aces, ///< Narkowicz's fit of ACES's filmic curve: contrasty, saturated highlights shift hue
    Agx,  ///< Sobotka's AgX: bright saturated light desaturates towards white as film does
};

/// User-tunable render settings (saved with the document from #3 on).
struct RenderSettings
{
    float exposure = 1.0f;
    bool shadows = true;
    int shadowMapSize = 2048;
    bool highlightSelection = true;
    /// Voxel cone traced indirect light instead of the sky ambient. Off by default: on a software
    /// GL (llvmpipe) a 1280x720 frame takes about 12 s with it, 0.7 s without; View > Global
    /// Illumination turns it on.
    bool vxgi = false;
    VoxelGridSettings voxels;
    /// Render pixels per cone-traced pixel along each axis (1-4): 2 traces a quarter of the
    /// pixels and upsamples the light across alike surfaces.
    int coneTraceScale = 2;
    /// VXGI's temporal accumulation: frames of jittered cones averaged per pixel (reprojected
    /// across camera and instance motion), 1 = off. The viewport keeps drawing until a still
    /// view has this many.
    static constexpr int kMaxConeFrames = 64;
    int coneTemporalFrames = 8;
    /// Shadows by a ray per pixel and light through the scene BVH (exact, every light, no map
    /// resolution) instead of shadow maps; surfaces whose materials are all blended or masked
    /// cast none. Off by default: the BVH build and the rays cost more than a cached map.
    bool rayTracedShadows = false;
    /// Bloom (BloomPass): light above `bloomThreshold` (linear radiance, before exposure) spreads
    /// into its surroundings through a chain of half-size blurs, added at `bloomStrength`.
    bool bloom = false;
    float bloomThreshold = 1.0f;
    float bloomStrength = 0.5f;
    /// Screen-space ambient occlusion (SsaoPass): the ambient and indirect light of each pixel
    /// scaled by how much of its hemisphere the depth buffer shows open within `ssaoRadius`
    /// (world units); `ssaoIntensity` 0 leaves it unchanged, 1 applies it fully, up to 4 more.
    bool ssao = false;
    float ssaoRadius = 0.5f;
    float ssaoIntensity = 1.0f;
    Tonemapper tonemapper = Tonemapper::Aces;
    /// Screen-space reflections (SsrPass): glossy surfaces (roughness under ssrMaxRoughness)
    /// reflect what the depth buffer shows within ssrMaxDistance (world units) of them; the
    /// sky or VXGI's specular light elsewhere.
    bool ssr = false;
    /// An atmospheric scattering sky (AtmospherePass) behind the scene instead of the flat sky
    /// colour, lit by the scene's first directional light.
    bool atmosphere = false;
    /// Ray-marched volumetric light (VolumetricPass): a uniform fog of `fogDensity` (extinction
    /// per world unit) lit by the sun through its shadow map and by the sky; `fogAnisotropy` is
    /// its Henyey-Greenstein g (0 scatters evenly, towards 1 forward).
    bool volumetric = false;
    float fogDensity = 0.05f;
    float fogAnisotropy = 0.6f;
    /// Order-independent transparency (OitPass): the blended surfaces composited per pixel in
    /// depth order (the nearest OitPass layers exactly, the rest averaged behind them) instead of
    /// sorted back to front per object, which is wrong where surfaces cross or enclose each other.
    bool oit = false;
    float ssrMaxDistance = 10.0f;
    float ssrMaxRoughness = 0.5f;
    /// SSR's march: through a nearest-depth pyramid (every pixel the ray crosses is seen), or
    /// false: 32 linear steps, which can step over thin or distant surfaces.
    bool ssrHierarchical = true;
    /// Temporal anti-aliasing (TaaPass): a sub-pixel jitter per frame resolved against the
    /// reprojected history; a still view converges over TaaPass::kSequenceLength frames.
    bool taa = false;
    /// Rendered pixels per output pixel along each axis (kMinRenderScale..1). Below 1 the frame
    /// is drawn smaller; with TAA on, its temporal upscaler reconstructs the output over a
    /// longer jitter cycle, else the image is stretched bilinearly.
    static constexpr float kMinRenderScale = 0.5f;
    float renderScale = 1.0f;
    /// The camera's draws culled against its frustum on the GPU (CullPass) before they are drawn.
    bool frustumCulling = true;
    /// With frustum culling: Hi-Z occlusion culling of the camera's draws in two phases (last
    /// frame's visible draws, then the rest against their depth pyramid), so that nothing
    /// hidden behind nearer surfaces is drawn and nothing uncovered appears a frame late.
    bool occlusionCulling = false;
    /// With frustum culling: the culled draws go to the GPU one glMultiDrawElementsIndirect per
    /// material and winding instead of one indirect draw each.
    bool multiDrawIndirect = true;
    bool operator==(const RenderSettings&) const = default;
};

/// Figures of the last frame, for the status bar and benchmarks.
struct FrameStats
{
    int drawCalls = 0;
    long long triangles = 0;
    int voxelizations = 0; ///< 1 when the frame re-voxelized the VXGI grid
    int shadowMapRenders = 0; ///< shadow maps (directional and cube) redrawn this frame
    double cpuMs = 0.0;
};

} // namespace lucent
