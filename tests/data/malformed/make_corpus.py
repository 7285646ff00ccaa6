#!/usr/bin/env python3
"""Writes the hand-made malformed glTF corpus into this folder.

Every file starts from one valid triangle (three float positions and three u16 indices in a
44-byte buffer) and breaks exactly one thing, so a failure names one cause. expectations.txt
(kept by hand) says what the importer must report for each file; tests/io/MalformedCorpusTest.cpp
checks it, and scripts/fuzz.sh uses the files as seeds. Inputs the fuzzer found are added by hand
(fuzz-*.gltf / fuzz-*.glb) and are not written here. Run: python3 make_corpus.py
"""
import base64
import json
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

POSITIONS = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
INDICES = struct.pack("<4H", 0, 1, 2, 0)  # three indices and padding to 4 bytes
BIN = POSITIONS + INDICES  # 44 bytes


def data_uri(data, mime="application/octet-stream"):
    return "data:" + mime + ";base64," + base64.b64encode(data).decode()


def triangle(buffer_uri=None):
    """The valid triangle; buffer_uri None means the GLB's BIN chunk."""
    buffer = {"byteLength": len(BIN)}
    if buffer_uri is not False:
        buffer["uri"] = data_uri(BIN) if buffer_uri is None else buffer_uri
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [buffer],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
    }


def dump(doc):
    return json.dumps(doc, separators=(",", ":")).encode()


def glb(json_bytes, bin_bytes=BIN, version=2, length=None, json_length=None, json_type=b"JSON",
        bin_length=None, bin_type=b"BIN\0"):
    """A GLB container; each keyword overrides one header field to break it."""
    json_bytes = json_bytes + b" " * (-len(json_bytes) % 4)
    body = struct.pack("<I", len(json_bytes) if json_length is None else json_length) + json_type + json_bytes
    if bin_bytes is not None:
        body += struct.pack("<I", len(bin_bytes) if bin_length is None else bin_length) + bin_type + bin_bytes
    total = 12 + len(body) if length is None else length
    return b"glTF" + struct.pack("<II", version, total) + body


def png(width, height, idat=None):
    """An RGBA PNG; idat=b"" gives a header only, readable as far as its size."""
    if idat is None:
        idat = zlib.compress((b"\0" + b"\x80" * 4 * width) * height)
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", idat) + chunk(b"IEND", b""))


files = {}


def gltf(name, doc):
    files[name + ".gltf"] = dump(doc)


def broken(name, change, buffer_uri=None):
    doc = triangle(buffer_uri)
    change(doc)
    gltf(name, doc)


# ---- GLB container ------------------------------------------------------------------------------
valid_glb = glb(dump(triangle(False)))
files["glb_header_only.glb"] = b"glTF" + struct.pack("<II", 2, 12)
files["glb_truncated.glb"] = valid_glb[: len(valid_glb) // 2]
files["glb_length_past_end.glb"] = glb(dump(triangle(False)), length=len(valid_glb) + 64)
files["glb_json_chunk_past_end.glb"] = glb(dump(triangle(False)), json_length=4096)
files["glb_json_chunk_empty.glb"] = glb(b"", json_length=0)
files["glb_bin_chunk_past_end.glb"] = glb(dump(triangle(False)), bin_length=4096)
files["glb_first_chunk_not_json.glb"] = glb(dump(triangle(False)), json_type=b"BIN\0")
files["glb_second_chunk_not_bin.glb"] = glb(dump(triangle(False)), bin_type=b"XYZ\0")
files["glb_version_1.glb"] = glb(dump(triangle(False)), version=1)
files["glb_without_bin_chunk.glb"] = glb(dump(triangle(False)), bin_bytes=None)
files["glb_bin_shorter_than_buffer.glb"] = glb(dump(triangle(False)), bin_bytes=BIN[:20] + b"\0" * 4)
files["glb_json_garbage.glb"] = glb(b"{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{")

# ---- JSON ---------------------------------------------------------------------------------------
files["json_garbage.gltf"] = b"this is not json {"
files["json_truncated.gltf"] = dump(triangle())[:150]
files["json_root_is_array.gltf"] = b"[1,2,3]"
files["json_binary_junk.gltf"] = bytes(range(256))
broken("json_no_asset", lambda d: d.pop("asset"))
broken("json_accessors_not_objects", lambda d: d.update(accessors=[1, 2]))
# Extras nested 30000 deep: recursive JSON code runs out of stack.
files["json_deep_extras.gltf"] = dump(triangle())[:-1] + b",\"extras\":" + b"[" * 30000 + b"]" * 30000 + b"}"

# ---- accessors ----------------------------------------------------------------------------------
broken("accessor_past_buffer_view", lambda d: d["accessors"][0].update(count=300))
broken("accessor_huge_count", lambda d: d["accessors"][0].update(count=4611686018427387905))
broken("accessor_huge_count_without_view",
       lambda d: (d["accessors"][0].pop("bufferView"), d["accessors"][0].update(count=1 << 40)))
broken("accessor_huge_byte_offset", lambda d: d["accessors"][0].update(byteOffset=18446744073709551600))
broken("accessor_negative_byte_offset", lambda d: d["accessors"][0].update(byteOffset=-12))
broken("accessor_negative_count", lambda d: d["accessors"][0].update(count=-3))
broken("accessor_missing_buffer_view", lambda d: d["accessors"][0].update(bufferView=7))
broken("accessor_missing", lambda d: d["meshes"][0]["primitives"][0]["attributes"].update(POSITION=42))
broken("accessor_double_components", lambda d: d["accessors"][0].update(componentType=5130))
broken("accessor_unknown_component_type", lambda d: d["accessors"][0].update(componentType=9999))
broken("accessor_unknown_type", lambda d: d["accessors"][0].update(type="VEC7"))
broken("accessor_position_is_vec2", lambda d: d["accessors"][0].update(type="VEC2"))
broken("indices_past_vertex_count", lambda d: d["buffers"][0].update(
    uri=data_uri(POSITIONS + struct.pack("<4H", 0, 1, 7, 0))))
broken("indices_accessor_missing", lambda d: d["meshes"][0]["primitives"][0].update(indices=9))
broken("indices_are_floats", lambda d: (
    d["accessors"][1].update(componentType=5126, count=1), d["bufferViews"][1].update(byteLength=8)))

# ---- buffer views and buffers -------------------------------------------------------------------
broken("buffer_view_past_buffer", lambda d: d["bufferViews"][0].update(byteLength=4000))
broken("buffer_view_huge_offset", lambda d: d["bufferViews"][0].update(byteOffset=18446744073709551600))
broken("buffer_view_negative_offset", lambda d: d["bufferViews"][0].update(byteOffset=-36))
broken("buffer_view_missing_buffer", lambda d: d["bufferViews"][0].update(buffer=5))
broken("buffer_view_stride_1000", lambda d: d["bufferViews"][0].update(byteStride=1000))
broken("buffers_missing", lambda d: d.pop("buffers"))
broken("buffer_without_uri", lambda d: d["buffers"][0].pop("uri"))
broken("data_uri_bigger_than_claimed", lambda d: d["buffers"][0].update(byteLength=12))
broken("data_uri_smaller_than_claimed", lambda d: d["buffers"][0].update(byteLength=4400))
broken("data_uri_bad_base64", lambda d: d["buffers"][0].update(uri="data:application/octet-stream;base64,@@@@"))

# ---- sparse accessors ---------------------------------------------------------------------------
def sparse(doc, index_value=1, count=1, index_type=5125, values_view_length=12):
    extra = struct.pack("<I", index_value) + struct.pack("<3f", 5, 5, 5)
    doc["buffers"][0] = {"byteLength": len(BIN) + len(extra), "uri": data_uri(BIN + extra)}
    doc["bufferViews"] += [{"buffer": 0, "byteOffset": 44, "byteLength": 4},
                           {"buffer": 0, "byteOffset": 48, "byteLength": values_view_length}]
    doc["accessors"][0]["sparse"] = {"count": count,
                                     "indices": {"bufferView": 2, "componentType": index_type},
                                     "values": {"bufferView": 3}}


broken("sparse_index_past_count", lambda d: sparse(d, index_value=7))
broken("sparse_count_past_count", lambda d: sparse(d, count=4))
broken("sparse_indices_past_view", lambda d: sparse(d, count=3))
broken("sparse_values_past_view", lambda d: sparse(d, values_view_length=4))
broken("sparse_float_indices", lambda d: sparse(d, index_type=5126))

# ---- nodes and scenes ---------------------------------------------------------------------------
broken("node_cycle", lambda d: d.update(nodes=[{"mesh": 0, "children": [1]}, {"children": [0]}]))
broken("node_self_child", lambda d: d.update(nodes=[{"mesh": 0, "children": [0]}]))
broken("node_shared_child", lambda d: d.update(
    nodes=[{"children": [2]}, {"children": [2]}, {"mesh": 0}], scenes=[{"nodes": [0, 1]}]))
broken("node_twice_in_scene", lambda d: d.update(scenes=[{"nodes": [0, 0]}]))
broken("node_child_missing", lambda d: d["nodes"][0].update(children=[99]))
broken("scene_node_missing", lambda d: d.update(scenes=[{"nodes": [0, 5]}]))
broken("node_matrix_overflows_float", lambda d: d["nodes"][0].update(matrix=[1e39] * 16))
broken("node_light_index_huge", lambda d: (
    d["nodes"][0].update(extensions={"KHR_lights_punctual": {"light": 1e300}}),
    d.update(extensionsUsed=["KHR_lights_punctual"],
             extensions={"KHR_lights_punctual": {"lights": [{"type": "point"}]}})))
# A chain of 1500 nodes, each the only child of the one before it.
chain = triangle()
chain["nodes"] = [{"children": [i + 1]} for i in range(1499)] + [{"mesh": 0}]
gltf("node_chain_1500_deep", chain)

# ---- URIs that leave the folder (each target exists) ---------------------------------------------
broken("uri_parent_folder", lambda d: None, buffer_uri="../default_scene_320x180.png")
broken("uri_percent_encoded_parent", lambda d: None, buffer_uri="%2E%2E/default_scene_320x180.png")
broken("uri_absolute", lambda d: d["buffers"][0].update(byteLength=4), buffer_uri="/etc/passwd")
broken("uri_file_scheme", lambda d: d["buffers"][0].update(byteLength=4), buffer_uri="file:///etc/passwd")
broken("uri_home", lambda d: None, buffer_uri="~/.bashrc")
broken("uri_image_parent_folder", lambda d: d.update(
    images=[{"uri": "../default_scene_320x180.png"}], textures=[{"source": 0}],
    materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]))

# ---- values -------------------------------------------------------------------------------------
broken("nan_positions", lambda d: d["buffers"][0].update(
    uri=data_uri(struct.pack("<9f", 0, 0, 0, float("nan"), 0, 0, 0, float("inf"), 0) + INDICES)))
broken("required_unknown_extension", lambda d: d.update(
    extensionsUsed=["EXT_made_up"], extensionsRequired=["EXT_made_up"]))
broken("texture_transform_texcoord_huge", lambda d: d.update(
    images=[{"uri": data_uri(png(1, 1), "image/png")}], textures=[{"source": 0}],
    materials=[{"pbrMetallicRoughness": {"baseColorTexture": {
        "index": 0, "extensions": {"KHR_texture_transform": {"texCoord": -1e300}}}}}],
    extensionsUsed=["KHR_texture_transform"]))
broken("joints_as_huge_floats", lambda d: (
    d["meshes"][0]["primitives"][0]["attributes"].update(JOINTS_0=2, WEIGHTS_0=2),
    d["buffers"][0].update(byteLength=92, uri=data_uri(BIN + struct.pack("<12f", *([1e30, -1e30, float("nan"), 1] * 3)))),
    d["bufferViews"].append({"buffer": 0, "byteOffset": 44, "byteLength": 48}),
    d["accessors"].append({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"})))

# ---- images -------------------------------------------------------------------------------------
broken("image_not_an_image", lambda d: d.update(
    images=[{"uri": data_uri(b"not a png at all", "image/png")}], textures=[{"source": 0}],
    materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]))
broken("image_png_without_data", lambda d: d.update(
    images=[{"uri": data_uri(png(1, 1, idat=b""), "image/png")}], textures=[{"source": 0}],
    materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]))
broken("image_png_truncated", lambda d: d.update(
    images=[{"uri": data_uri(png(64, 64)[:60], "image/png")}], textures=[{"source": 0}],
    materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]))
broken("image_decompression_bomb", lambda d: d.update(
    images=[{"uri": data_uri(png(12000, 12000, idat=b""), "image/png")}], textures=[{"source": 0}],
    materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]))

# ---- skins, animations, instancing --------------------------------------------------------------
def skin_with_one_matrix(d):
    identity = struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)
    d["buffers"][0] = {"byteLength": 44 + 64, "uri": data_uri(BIN + identity)}
    d["bufferViews"].append({"buffer": 0, "byteOffset": 44, "byteLength": 64})
    d["accessors"].append({"bufferView": 2, "componentType": 5126, "count": 1, "type": "MAT4"})
    d["nodes"] = [{"mesh": 0, "skin": 0, "children": [1, 2]}, {}, {}]
    d["skins"] = [{"joints": [1, 2], "inverseBindMatrices": 2}]


broken("skin_fewer_matrices_than_joints", skin_with_one_matrix)
broken("skin_joint_missing", lambda d: (
    d["nodes"][0].update(skin=0), d.update(skins=[{"joints": [42]}])))
broken("animation_sampler_missing_accessor", lambda d: d.update(animations=[{
    "samplers": [{"input": 42, "output": 43}], "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}]))
broken("animation_channel_missing_node", lambda d: d.update(animations=[{
    "samplers": [{"input": 1, "output": 0}], "channels": [{"sampler": 0, "target": {"node": 9, "path": "translation"}}]}]))
broken("instancing_counts_differ", lambda d: (
    d.update(extensionsUsed=["EXT_mesh_gpu_instancing"]),
    d["accessors"].append({"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3"}),
    d["nodes"][0].update(extensions={"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": 0, "SCALE": 2}}})))

# ---- KHR_draco_mesh_compression -----------------------------------------------------------------
def draco(doc, view=0, view_length=None, attributes=None):
    doc["extensionsUsed"] = doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    if view_length is not None:
        doc["bufferViews"][0]["byteLength"] = view_length
    doc["meshes"][0]["primitives"][0]["extensions"] = {"KHR_draco_mesh_compression": {
        "bufferView": view, "attributes": attributes if attributes is not None else {"POSITION": 0}}}


broken("draco_missing_buffer_view", lambda d: draco(d, view=99))
broken("draco_view_past_buffer", lambda d: draco(d, view_length=100000))
broken("draco_not_draco", lambda d: draco(d))

for name, data in sorted(files.items()):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
print("wrote %d files" % len(files))
