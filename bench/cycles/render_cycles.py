"""Renders a glTF scene with Blender's Cycles the way `lucent render --method pt` renders it, for
the peer benchmark (see README.md and ../../../shared/PEERS.md for why each setting is what it is).

  blender -b --factory-startup -P render_cycles.py -- SCENE.glb --spp N --width W --height H
          --bounces B --seed S --out out.exr [--camera-from camera.json] [--environment V]
          [--time-limit SECONDS] [--threads 2] [--diffuse]

Prints one line `CYCLES_RESULT {json}` with the seconds spent in bpy.ops.render.render() (start-up,
import and writing the EXR are not counted)."""
import argparse
import json
import math
import sys
import time

import numpy

# Blender 3.4's glTF importer still uses np.bool, which numpy 1.24 removed (fixed in Blender 3.5).
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy  # noqa: E402
import mathutils  # noqa: E402


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="render_cycles.py")
    p.add_argument("scene")
    p.add_argument("--spp", type=int, default=64)
    p.add_argument("--width", type=int, default=256)
    p.add_argument("--height", type=int, default=256)
    p.add_argument("--bounces", type=int, default=8, help="after the first hit; 0 = direct light only")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True)
    p.add_argument("--camera-from", help="camera.json from prepare_scene.py (glTF coordinates)")
    p.add_argument("--environment", type=float, default=0.0, help="constant world radiance")
    p.add_argument("--time-limit", type=float, default=0.0, help="seconds; spp is then only a cap")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--diffuse", action="store_true", help="replace each Principled BSDF by a Diffuse BSDF")
    return p.parse_args(argv)


def gltf_to_blender(v):
    """The importer turns glTF's +Y up into Blender's +Z up: (x, y, z) -> (x, -z, y)."""
    return mathutils.Vector((v[0], -v[2], v[1]))


def set_camera(scene, camera_json):
    cam_data = bpy.data.cameras.new("BenchCamera")
    cam = bpy.data.objects.new("BenchCamera", cam_data)
    scene.collection.objects.link(cam)
    c = json.load(open(camera_json))
    eye, target = gltf_to_blender(c["eye"]), gltf_to_blender(c["target"])
    up = gltf_to_blender(c.get("up", [0.0, 1.0, 0.0]))
    # Cameras look down local -Z with +Y up, in glTF and in Blender alike: the same frame as
    # prepare_scene.py's camera node, in Blender's axes.
    z = -(target - eye).normalized()
    if abs(up.normalized().dot(z)) > 0.999:
        up = mathutils.Vector((0.0, -1.0, 0.0))  # glTF +Z, as prepare_scene.py falls back to
    x = up.cross(z).normalized()
    y = z.cross(x)
    rot = mathutils.Matrix((x, y, z)).transposed()
    cam.matrix_world = mathutils.Matrix.Translation(eye) @ rot.to_4x4()
    # Lucent's yfov is vertical whatever the aspect ratio.
    cam_data.sensor_fit = "VERTICAL"
    cam_data.angle_y = c["yfov"]
    cam_data.clip_start = c.get("znear", 0.01)
    cam_data.clip_end = 1e6
    scene.camera = cam


def first_camera(scene):
    for obj in scene.objects:
        if obj.type == "CAMERA":
            obj.data.sensor_fit = "VERTICAL"  # the importer fits by aspect ratio; glTF yfov is vertical
            return obj
    raise SystemExit("render_cycles.py: the scene has no camera and no --camera-from was given")


def input_source(tree, socket, target):
    """Connects whatever drives socket (a link or its default value) to target."""
    if socket.is_linked:
        tree.links.new(socket.links[0].from_socket, target)
    else:
        target.default_value = socket.default_value


def make_diffuse(material):
    """Principled -> Diffuse BSDF (+ Emission), so that both renderers evaluate pure Lambert
    (Cycles' Principled diffuse is Disney's, with retro-reflection and a specular layer)."""
    tree = material.node_tree
    for node in list(tree.nodes):
        if node.type != "BSDF_PRINCIPLED":
            continue
        diffuse = tree.nodes.new("ShaderNodeBsdfDiffuse")
        input_source(tree, node.inputs["Base Color"], diffuse.inputs["Color"])
        input_source(tree, node.inputs["Normal"], diffuse.inputs["Normal"])
        emission = tree.nodes.new("ShaderNodeEmission")
        input_source(tree, node.inputs["Emission"], emission.inputs["Color"])
        input_source(tree, node.inputs["Emission Strength"], emission.inputs["Strength"])
        add = tree.nodes.new("ShaderNodeAddShader")
        tree.links.new(diffuse.outputs[0], add.inputs[0])
        tree.links.new(emission.outputs[0], add.inputs[1])
        for link in list(node.outputs[0].links):
            tree.links.new(add.outputs[0], link.to_socket)
        tree.nodes.remove(node)


def configure(scene, a):
    scene.render.engine = "CYCLES"
    cy = scene.cycles
    cy.device = "CPU"
    scene.render.threads_mode = "FIXED"
    scene.render.threads = a.threads
    cy.samples = a.spp
    cy.time_limit = a.time_limit
    cy.use_adaptive_sampling = False
    cy.use_denoising = False  # this build has no OpenImageDenoise; Lucent's EXR is not denoised either
    for layer in scene.view_layers:
        layer.cycles.use_denoising = False
    cy.seed = a.seed
    cy.use_animated_seed = False
    # Lucent's --max-bounces counts bounces after the first hit, as Cycles' max_bounces does.
    # The per-type limits default lower (diffuse/glossy 4) and would cut paths short.
    cy.max_bounces = a.bounces
    cy.diffuse_bounces = a.bounces
    cy.glossy_bounces = a.bounces
    cy.transmission_bounces = a.bounces
    cy.volume_bounces = a.bounces
    cy.transparent_max_bounces = 64
    # No biasing shortcuts: Lucent's estimate is unbiased.
    cy.sample_clamp_direct = 0.0
    cy.sample_clamp_indirect = 0.0
    cy.light_sampling_threshold = 0.0
    cy.blur_glossy = 0.0
    cy.caustics_reflective = True
    cy.caustics_refractive = True
    # Lucent's default pixel filter: Blackman-Harris, 1.5 pixels wide, importance sampled.
    cy.filter_type = "BLACKMAN_HARRIS"
    cy.filter_width = 1.5
    scene.render.film_transparent = False
    scene.render.resolution_x = a.width
    scene.render.resolution_y = a.height
    scene.render.resolution_percentage = 100
    # Linear radiance out, as Lucent's EXR.
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    world = bpy.data.worlds.new("BenchWorld")
    world.use_nodes = True
    bg = world.node_tree.nodes["Background"]
    bg.inputs["Color"].default_value = (a.environment, a.environment, a.environment, 1.0)
    bg.inputs["Strength"].default_value = 1.0
    scene.world = world
    img = scene.render.image_settings
    img.file_format = "OPEN_EXR"
    img.color_depth = "32"
    img.exr_codec = "ZIP"


def main():
    a = parse_args()
    bpy.ops.wm.read_factory_settings(use_empty=True)
    t0 = time.perf_counter()
    # COMPAT: punctual lights in glTF units (W = 4 pi cd, sun in lux); the default SPEC mode
    # makes them 683 times darker than emission.
    bpy.ops.import_scene.gltf(filepath=a.scene, convert_lighting_mode="COMPAT")
    import_seconds = time.perf_counter() - t0
    scene = bpy.context.scene
    for obj in scene.objects:
        if obj.type == "LIGHT":
            # The importer leaves Blender's soft defaults; glTF lights are points / parallel.
            obj.data.shadow_soft_size = 0.0
            if obj.data.type == "SUN":
                obj.data.angle = 0.0
    if a.diffuse:
        for m in bpy.data.materials:
            if m.use_nodes:
                make_diffuse(m)
    if a.camera_from:
        set_camera(scene, a.camera_from)
    else:
        scene.camera = first_camera(scene)
    configure(scene, a)

    t0 = time.perf_counter()
    bpy.ops.render.render()
    render_seconds = time.perf_counter() - t0
    bpy.data.images["Render Result"].save_render(a.out)
    print("CYCLES_RESULT " + json.dumps({"render_seconds": render_seconds, "import_seconds": import_seconds,
                                         "spp": a.spp, "time_limit": a.time_limit, "seed": a.seed,
                                         "out": a.out}), flush=True)


main()
