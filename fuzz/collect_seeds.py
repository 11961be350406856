#!/usr/bin/env python3
"""Seeds for the suite and glTF fuzz targets, from the repository's own files, into OUT/suite and OUT/gltf.

Suites are copied as they are. Each glTF file is copied as it is (its external files will be missing
beside the fuzz input, which exercises those refusals) and also made self-contained twice, as .gltf
with data: URIs and as .glb, with every image replaced by one small PNG, so a seed loads whole and its
mutations reach the accessors, materials and clips. A few small glTF files are generated for what the
assets lack (sparse and quantised accessors, 8- and 16-bit indices, an image in a bufferView, a
texture transform, every interpolation). Nothing larger than MAX_SEED bytes is kept: Sponza's 3 MB
buffer would slow every execution and add little the other assets do not.

usage: collect_seeds.py REPOSITORY OUT
"""
import base64
import json
import pathlib
import shutil
import struct
import sys

MAX_SEED = 512 * 1024

SUITE_SEEDS = ["suites/*.json", "tests/data/*.json", "tests/data/suites/*.json", "scene/tests/data/suites/*.json"]
GLTF_SEEDS = ["suites/assets/**/*.gltf", "scene/tests/data/**/*.gltf", "tests/data/suites/**/*.gltf"]
SMALL_PNG = "scene/tests/data/suites/assets/alpha4.png"


def data_uri(mime, data):
    return f"data:{mime};base64," + base64.b64encode(data).decode()


def glb(doc, blob):
    """A binary glTF: header, the JSON chunk and one BIN chunk, each padded to 4 bytes."""
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    blob += b"\0" * (-len(blob) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(blob), b"BIN\0") + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def self_contained(path, png):
    """(.gltf text, .glb bytes) with the buffers and images inside, or None when a buffer is missing."""
    doc = json.loads(path.read_text())
    blobs = []
    for buffer in doc.get("buffers", []):
        uri = buffer.get("uri", "")
        if uri.startswith("data:"):
            blobs.append(base64.b64decode(uri.split(",", 1)[1]))
        elif (path.parent / uri).is_file():
            blobs.append((path.parent / uri).read_bytes())
        else:
            return None
    for image in doc.get("images", []):
        if "uri" in image:
            image["uri"] = data_uri("image/png", png)
    text_doc = json.loads(json.dumps(doc))
    for buffer, blob in zip(text_doc.get("buffers", []), blobs):
        buffer["uri"] = data_uri("application/octet-stream", blob)
    binary = None
    if len(blobs) == 1:
        del doc["buffers"][0]["uri"]
        binary = glb(doc, blobs[0])
    return json.dumps(text_doc).encode(), binary


class Blob:
    """One buffer and the views and accessors over it, for the generated seeds."""

    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def view(self, data, **extra):
        self.data += b"\0" * (-len(self.data) % 4)
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(data), **extra})
        self.data += data
        return len(self.views) - 1

    def accessor(self, fmt, values, type_, component, **extra):
        view = self.view(struct.pack("<" + fmt * len(values), *values))
        per = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[type_]
        self.accessors.append({"bufferView": view, "componentType": component, "count": len(values) // per,
                               "type": type_, **extra})
        return len(self.accessors) - 1

    def doc(self, **parts):
        doc = {"asset": {"version": "2.0"}, "scene": 0, **parts, "bufferViews": self.views,
               "accessors": self.accessors,
               "buffers": [{"byteLength": len(self.data), "uri": data_uri("application/octet-stream", bytes(self.data))}]}
        return json.dumps(doc).encode()


def generated(png):
    quad = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]
    seeds = {}

    b = Blob()  # 8- and 16-bit indices, a quantised normal, a sparse position
    pos = b.accessor("f", quad, "VEC3", 5126)
    b.accessors[pos]["sparse"] = {"count": 1, "indices": {"bufferView": b.view(struct.pack("<B", 2)), "componentType": 5121},
                                  "values": {"bufferView": b.view(struct.pack("<3f", 2, 2, 0))}}
    normal = b.accessor("h", [0, 0, 32767] * 4, "VEC3", 5122, normalized=True)
    i8 = b.accessor("B", [0, 1, 2, 0, 2, 3], "SCALAR", 5121)
    i16 = b.accessor("H", [0, 2, 1], "SCALAR", 5123)
    seeds["indices_sparse_quantised.gltf"] = b.doc(
        extensionsUsed=["KHR_mesh_quantization"], extensionsRequired=["KHR_mesh_quantization"],
        scenes=[{"nodes": [0, 1]}], nodes=[{"mesh": 0}, {"mesh": 1, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1]}],
        meshes=[{"primitives": [{"attributes": {"POSITION": pos, "NORMAL": normal}, "indices": i8}]},
                {"primitives": [{"attributes": {"POSITION": pos}, "indices": i16, "mode": 4}]}])

    b = Blob()  # an alpha-tested material whose texture is an image in a bufferView, moved by KHR_texture_transform
    pos = b.accessor("f", quad, "VEC3", 5126)
    uv = b.accessor("H", [0, 0, 65535, 0, 65535, 65535, 0, 65535], "VEC2", 5123, normalized=True)
    image = b.view(png)
    seeds["masked_texture_transform.gltf"] = b.doc(
        extensionsUsed=["KHR_texture_transform"], scenes=[{"nodes": [0]}], nodes=[{"mesh": 0, "scale": [2, 2, 2]}],
        meshes=[{"primitives": [{"attributes": {"POSITION": pos, "TEXCOORD_0": uv}, "material": 0}]}],
        materials=[{"alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True, "pbrMetallicRoughness": {
            "baseColorFactor": [1, 1, 1, 0.9], "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {
                "offset": [0.5, 0], "scale": [2, 2], "rotation": 0.5}}}}},
                   {"alphaMode": "BLEND"}],
        textures=[{"source": 0, "sampler": 0}], samplers=[{}], images=[{"bufferView": image, "mimeType": "image/png"}])

    b = Blob()  # a clip per interpolation on a node under a parent
    pos = b.accessor("f", quad[:9], "VEC3", 5126)
    times = b.accessor("f", [0, 1, 2], "SCALAR", 5126, min=[0], max=[2])
    linear = b.accessor("f", [0, 0, 0, 2, 0, 0, 2, 4, 0], "VEC3", 5126)
    rotation = b.accessor("f", [0, 0, 0, 1, 0, 0.7071, 0, 0.7071, 0, 1, 0, 0], "VEC4", 5126)
    cubic = b.accessor("f", [0] * 3 * 9, "VEC3", 5126)
    clip = lambda name, path, output, interpolation: {"name": name, "channels": [{"sampler": 0, "target": {"node": 0, "path": path}}],
                                                      "samplers": [{"input": times, "output": output, "interpolation": interpolation}]}
    seeds["node_clips.gltf"] = b.doc(
        scenes=[{"nodes": [1]}], nodes=[{"mesh": 0, "name": "Mover"}, {"name": "Root", "translation": [10, 0, 0], "children": [0]}],
        meshes=[{"primitives": [{"attributes": {"POSITION": pos}}]}],
        animations=[clip("Slide", "translation", linear, "LINEAR"), clip("Turn", "rotation", rotation, "STEP"),
                    clip("Ease", "scale", cubic, "CUBICSPLINE")])
    return seeds


def main():
    root, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    for target in ("suite", "gltf"):
        shutil.rmtree(out / target, ignore_errors=True)
        (out / target).mkdir(parents=True)

    def keep(target, name, data):
        if data is not None and len(data) <= MAX_SEED:
            (out / target / name).write_bytes(data)

    def name_of(path):
        return str(path.relative_to(root)).replace("/", "_")

    for pattern in SUITE_SEEDS:
        for path in sorted(root.glob(pattern)):
            keep("suite", name_of(path), path.read_bytes())
    png = (root / SMALL_PNG).read_bytes()
    for pattern in GLTF_SEEDS:
        for path in sorted(root.glob(pattern)):
            keep("gltf", name_of(path), path.read_bytes())
            whole = self_contained(path, png)
            if whole:
                keep("gltf", name_of(path.with_suffix("")) + ".whole.gltf", whole[0])
                keep("gltf", name_of(path.with_suffix("")) + ".whole.glb", whole[1])
    for name, data in generated(png).items():
        keep("gltf", "generated_" + name, data)
        doc = json.loads(data)
        blob = base64.b64decode(doc["buffers"][0].pop("uri").split(",", 1)[1])
        keep("gltf", "generated_" + name.replace(".gltf", ".glb"), glb(doc, blob))
    for target in ("suite", "gltf"):
        print(f"{target}: {len(list((out / target).iterdir()))} seeds")


if __name__ == "__main__":
    main()
