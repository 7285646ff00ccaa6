#!/usr/bin/python3
"""Writes a copy of a glTF scene that both renderers read the same way: a perspective camera as
the scene's first camera (Lucent renders the first camera; Blender is pointed at it), optionally a
directional light (KHR_lights_punctual) and pure-diffuse materials (KHR_materials_specular with
specularFactor 0, which Lucent reads; render_cycles.py --diffuse swaps in a Diffuse BSDF).
Also writes camera.json (eye, target, up, yfov, znear in glTF coordinates) for render_cycles.py.

  prepare_scene.py IN.glb|IN.gltf OUTDIR --eye X,Y,Z --target X,Y,Z --yfov RAD
                   [--znear N] [--sun DX,DY,DZ,LUX] [--diffuse]

A .gltf is copied with the files of its folder (its URIs are relative); a .glb keeps its
binary chunk. The source folder is never written."""
import argparse
import json
import math
import os
import shutil
import struct

import numpy as np


def vec(text, n):
    v = [float(x) for x in text.split(",")]
    if len(v) != n:
        raise argparse.ArgumentTypeError(f"needs {n} comma-separated numbers")
    return v


def look_rotation(forward, up):
    """Quaternion (x, y, z, w) of a node whose -Z axis points along forward (glTF cameras and
    lights look down -Z, +Y up)."""
    f = np.asarray(forward, float)
    f /= np.linalg.norm(f)
    z = -f
    upv = np.asarray(up, float)
    if abs(np.dot(upv / np.linalg.norm(upv), z)) > 0.999:  # looking straight up or down
        upv = np.array([0.0, 0.0, 1.0])
    x = np.cross(upv, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    m = np.column_stack([x, y, z])
    # Shepperd's method, branch on the largest diagonal term for stability.
    t = np.trace(m)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        q = [0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s]
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        q = [(m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s]
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        q = [(m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s, (m[1, 0] - m[0, 1]) / s]
    return [float(c) for c in q]


def read_glb(path):
    data = open(path, "rb").read()
    magic, _version, _length = struct.unpack_from("<III", data, 0)
    if magic != 0x46546C67:
        raise SystemExit(f"{path}: not a GLB file")
    offset, doc, binary = 12, None, None
    while offset < len(data):
        length, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8: offset + 8 + length]
        if kind == 0x4E4F534A:
            doc = json.loads(chunk)
        elif kind == 0x004E4942:
            binary = chunk
        offset += 8 + length
    return doc, binary


def write_glb(path, doc, binary):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    out = struct.pack("<II", len(text), 0x4E4F534A) + text
    if binary is not None:
        binary = binary + b"\0" * (-len(binary) % 4)
        out += struct.pack("<II", len(binary), 0x004E4942) + binary
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(out)) + out)


def use_extension(doc, name):
    used = doc.setdefault("extensionsUsed", [])
    if name not in used:
        used.append(name)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("scene")
    p.add_argument("outdir")
    p.add_argument("--eye", type=lambda t: vec(t, 3), required=True)
    p.add_argument("--target", type=lambda t: vec(t, 3), required=True)
    p.add_argument("--up", type=lambda t: vec(t, 3), default=[0.0, 1.0, 0.0])
    p.add_argument("--yfov", type=float, required=True)
    p.add_argument("--znear", type=float, default=0.01)
    p.add_argument("--sun", type=lambda t: vec(t, 4))
    p.add_argument("--diffuse", action="store_true")
    a = p.parse_args()

    os.makedirs(a.outdir, exist_ok=True)
    is_glb = a.scene.lower().endswith(".glb")
    if is_glb:
        doc, binary = read_glb(a.scene)
    else:
        doc, binary = json.load(open(a.scene)), None
        src = os.path.dirname(os.path.abspath(a.scene))
        for name in os.listdir(src):
            if os.path.isfile(os.path.join(src, name)) and not name.endswith(".gltf"):
                shutil.copyfile(os.path.join(src, name), os.path.join(a.outdir, name))

    scene = doc["scenes"][doc.get("scene", 0)]
    nodes = doc.setdefault("nodes", [])
    forward = np.subtract(a.target, a.eye)
    # The camera goes first so that it is the first camera of the scene in depth-first order.
    doc.setdefault("cameras", []).insert(0, {"type": "perspective", "name": "BenchCamera",
                                             "perspective": {"yfov": a.yfov, "znear": a.znear}})
    for n in nodes:  # camera indices shift by one
        if "camera" in n:
            n["camera"] += 1
    nodes.append({"name": "BenchCamera", "camera": 0, "translation": a.eye,
                  "rotation": look_rotation(forward, a.up)})
    scene["nodes"].insert(0, len(nodes) - 1)

    if a.sun:
        ext = doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {})
        lights = ext.setdefault("lights", [])
        lights.append({"type": "directional", "name": "BenchSun", "intensity": a.sun[3]})
        nodes.append({"name": "BenchSun", "extensions": {"KHR_lights_punctual": {"light": len(lights) - 1}},
                      "rotation": look_rotation(a.sun[:3], [0.0, 1.0, 0.0])})
        scene["nodes"].append(len(nodes) - 1)
        use_extension(doc, "KHR_lights_punctual")

    if a.diffuse:
        for m in doc.get("materials", []):
            m.setdefault("extensions", {})["KHR_materials_specular"] = {"specularFactor": 0.0}
        use_extension(doc, "KHR_materials_specular")

    name = "scene.glb" if is_glb else "scene.gltf"
    out = os.path.join(a.outdir, name)
    if is_glb:
        write_glb(out, doc, binary)
    else:
        json.dump(doc, open(out, "w"), indent=1)
    json.dump({"eye": a.eye, "target": a.target, "up": a.up, "yfov": a.yfov, "znear": a.znear},
              open(os.path.join(a.outdir, "camera.json"), "w"), indent=1)
    print(out)


if __name__ == "__main__":
    main()
