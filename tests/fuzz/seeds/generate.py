#!/usr/bin/env python3
"""Writes the fuzz seeds of this folder that reach skins, morph targets and animations
(celvk-fuzz-gltf/*.gltf with a base64 data-URI buffer, celvk-fuzz-glb/*.glb with a BIN
chunk). Standard library only; run it from anywhere after changing it:
    python3 tests/fuzz/seeds/generate.py
The files are committed, so the fuzzers never need Python."""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

FLOAT, UBYTE, USHORT = 5126, 5121, 5123


class Model:
    def __init__(self):
        self.data = bytearray()
        self.json = {"asset": {"version": "2.0"}, "bufferViews": [], "accessors": []}

    def accessor(self, fmt, values, component_type, type_, components, normalized=False,
                 bounds=False):
        offset = len(self.data)
        self.data += struct.pack("<%d%s" % (len(values), fmt), *values)
        while len(self.data) % 4:
            self.data.append(0)
        self.json["bufferViews"].append(
            {"buffer": 0, "byteOffset": offset, "byteLength": len(self.data) - offset})
        accessor = {"bufferView": len(self.json["bufferViews"]) - 1,
                    "componentType": component_type, "count": len(values) // components,
                    "type": type_}
        if normalized:
            accessor["normalized"] = True
        if bounds:
            accessor["min"] = [min(values)]
            accessor["max"] = [max(values)]
        self.json["accessors"].append(accessor)
        return len(self.json["accessors"]) - 1

    def floats(self, values, type_, components):
        return self.accessor("f", values, FLOAT, type_, components)

    def times(self, values):
        return self.accessor("f", values, FLOAT, "SCALAR", 1, bounds=True)

    def gltf(self):
        out = dict(self.json)
        out["buffers"] = [{"byteLength": len(self.data), "uri":
                           "data:application/octet-stream;base64," +
                           base64.b64encode(bytes(self.data)).decode()}]
        return json.dumps(out, separators=(",", ":")).encode()

    def glb(self):
        out = dict(self.json)
        out["buffers"] = [{"byteLength": len(self.data)}]
        text = json.dumps(out, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)
        binary = bytes(self.data) + b"\0" * (-len(self.data) % 4)
        length = 12 + 8 + len(text) + 8 + len(binary)
        return (b"glTF" + struct.pack("<II", 2, length) + struct.pack("<I", len(text)) +
                b"JSON" + text + struct.pack("<I", len(binary)) + b"BIN\0" + binary)


def quad(model, rows=2):
    """A strip of `rows` quads in z = 0, two vertices a row: POSITION, NORMAL, indices."""
    positions, normals, indices = [], [], []
    for row in range(rows + 1):
        for column in range(2):
            positions += [column - 0.5, float(row), 0.0]
            normals += [0.0, 0.0, 1.0]
    for row in range(rows):
        a = row * 2
        indices += [a, a + 1, a + 3, a, a + 3, a + 2]
    return (model.floats(positions, "VEC3", 3), model.floats(normals, "VEC3", 3),
            model.accessor("H", indices, USHORT, "SCALAR", 1), (rows + 1) * 2)


def rotation_z(degrees):
    half = math.radians(degrees) / 2
    return [0.0, 0.0, math.sin(half), math.cos(half)]


def skinned_strip():
    """Two joints (a parent and its child), a strip whose upper rows follow the child;
    clips: LINEAR rotation, STEP translation, CUBICSPLINE scale."""
    m = Model()
    position, normal, indices, count = quad(m)
    joints = m.accessor("B", [0, 0, 0, 0] * 2 + [0, 1, 0, 0] * 2 + [1, 0, 0, 0] * 2, UBYTE,
                        "VEC4", 4)
    weights = m.floats([1, 0, 0, 0] * 2 + [0.5, 0.5, 0, 0] * 2 + [1, 0, 0, 0] * 2, "VEC4", 4)
    inverse_bind = m.floats([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                             1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1], "MAT4", 16)
    t = m.times([0.0, 0.5, 1.0])
    turn = m.floats(rotation_z(0) + rotation_z(45) + rotation_z(90), "VEC4", 4)
    move = m.floats([0, 0, 0, 0.5, 0, 0, 0, 0.25, 0], "VEC3", 3)
    t2 = m.times([0.0, 2.0])
    # CUBICSPLINE: in-tangent, value, out-tangent per key.
    grow = m.floats([0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 1, 0, 2, 2, 2, 0, 0, 0], "VEC3", 3)
    m.json.update({
        "meshes": [{"name": "strip", "primitives": [{
            "attributes": {"POSITION": position, "NORMAL": normal, "JOINTS_0": joints,
                           "WEIGHTS_0": weights}, "indices": indices}]}],
        "skins": [{"joints": [1, 2], "inverseBindMatrices": inverse_bind}],
        "nodes": [{"mesh": 0, "skin": 0}, {"children": [2]},
                  {"translation": [0, 1, 0], "rotation": [0, 0, 0, 1]}],
        "scenes": [{"nodes": [0, 1]}], "scene": 0,
        "animations": [
            {"name": "bend", "samplers": [
                {"input": t, "output": turn, "interpolation": "LINEAR"},
                {"input": t, "output": move, "interpolation": "STEP"}],
             "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}},
                          {"sampler": 1, "target": {"node": 1, "path": "translation"}}]},
            {"name": "grow", "samplers": [
                {"input": t2, "output": grow, "interpolation": "CUBICSPLINE"}],
             "channels": [{"sampler": 0, "target": {"node": 2, "path": "scale"}}]}]})
    assert count == 6
    return m


def morphed_strip():
    """Two morph targets (POSITION and NORMAL offsets), mesh weights, and a clip of their
    weights, LINEAR then CUBICSPLINE."""
    m = Model()
    position, normal, indices, count = quad(m)
    slide = m.floats([0.0] * 12 + [1, 0, 0] * 2 + [0.0] * 0, "VEC3", 3)
    lift = m.floats([0, 0, 0] * 4 + [0, 0, 1] * 2, "VEC3", 3)
    bend = m.floats([0, 0, 0] * 4 + [0.5, 0, -0.5] * 2, "VEC3", 3)
    t = m.times([0.0, 1.0, 2.0])
    weights = m.floats([0, 0, 1, 0.5, 0, 1], "SCALAR", 1)
    t2 = m.times([0.0, 1.0])
    spline = m.floats([0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 1, 2], "SCALAR", 1)
    m.json.update({
        "meshes": [{"name": "morph", "weights": [0.25, 0.5], "primitives": [{
            "attributes": {"POSITION": position, "NORMAL": normal}, "indices": indices,
            "targets": [{"POSITION": slide}, {"POSITION": lift, "NORMAL": bend}]}]}],
        "nodes": [{"mesh": 0}, {"mesh": 0, "weights": [1, 0], "translation": [2, 0, 0]}],
        "animations": [
            {"name": "weights", "samplers": [{"input": t, "output": weights}],
             "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]},
            {"samplers": [{"input": t2, "output": spline, "interpolation": "CUBICSPLINE"}],
             "channels": [{"sampler": 0, "target": {"node": 1, "path": "weights"}}]}]})
    assert count == 6
    return m


def skinned_morphed_dag():
    """A skinned and morphed strip whose node two parents reach (a DAG, drawn twice), one of
    them given by a matrix; joints outside the drawn scene, no inverse bind matrices,
    unsigned short joints, normalized unsigned byte weights, node weights; one sampler
    driving two nodes."""
    m = Model()
    position, normal, indices, count = quad(m, rows=3)
    joints = m.accessor("H", [0, 0, 0, 0] * 2 + [0, 1, 0, 0] * 2 + [1, 2, 0, 0] * 2 +
                        [2, 0, 0, 0] * 2, USHORT, "VEC4", 4)
    weights = m.accessor("B", [255, 0, 0, 0] * 2 + [128, 127, 0, 0] * 2 +
                         [60, 60, 0, 0] * 2 + [255, 0, 0, 0] * 2, UBYTE, "VEC4", 4,
                         normalized=True)
    offsets = m.floats([0, 0, 0] * 6 + [0, 0.5, 0.5] * 2, "VEC3", 3)
    t = m.times([0.0, 1.5])
    turn = m.floats(rotation_z(0) + rotation_z(-60), "VEC4", 4)
    blink = m.floats([0, 1], "SCALAR", 1)
    m.json.update({
        "meshes": [{"primitives": [{
            "attributes": {"POSITION": position, "NORMAL": normal, "JOINTS_0": joints,
                           "WEIGHTS_0": weights}, "indices": indices,
            "targets": [{"POSITION": offsets}]}]}],
        "skins": [{"joints": [3, 4, 5], "skeleton": 3}],
        "nodes": [
            {"children": [2], "translation": [-2, 0, 0]},
            {"children": [2], "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1]},
            {"mesh": 0, "skin": 0, "weights": [0.5]},
            {"children": [4]},
            {"translation": [0, 1, 0], "children": [5]},
            {"translation": [0, 1, 0], "scale": [1, 1.5, 1]}],
        "scenes": [{"nodes": [0, 1]}], "scene": 0,
        "animations": [{"name": "wave", "samplers": [
            {"input": t, "output": turn}, {"input": t, "output": blink, "interpolation": "STEP"}],
            "channels": [{"sampler": 0, "target": {"node": 4, "path": "rotation"}},
                         {"sampler": 0, "target": {"node": 5, "path": "rotation"}},
                         {"sampler": 1, "target": {"node": 2, "path": "weights"}}]}]})
    assert count == 8
    return m


def vrm1_avatar():
    """The skinned strip as a VRM 1.0 avatar (VRMC_vrm): meta with its licence fields, two
    humanoid bones, preset and custom expressions with morph, material colour and texture
    transform binds and overrides, a bone look-at with range maps, and VRMC_springBone's
    springs, sphere and capsule colliders, with a node constraint: what celvk-render --info
    and the VRM parts read."""
    m = skinned_strip()
    m.json["materials"] = [{"name": "skin"}]
    m.json["meshes"][0]["primitives"][0]["material"] = 0
    m.json["extensionsUsed"] = ["VRMC_vrm", "VRMC_springBone", "VRMC_node_constraint"]
    m.json["nodes"][1]["extensions"] = {"VRMC_node_constraint": {"specVersion": "1.0",
        "constraint": {"roll": {"source": 0, "rollAxis": "Y", "weight": 0.5}}}}
    m.json["extensions"] = {
        "VRMC_vrm": {
            "specVersion": "1.0",
            "meta": {"name": "strip", "version": "1", "authors": ["celvk"],
                     "licenseUrl": "https://vrm.dev/licenses/1.0/", "avatarPermission": "everyone",
                     "commercialUsage": "personalProfit", "allowRedistribution": True},
            "humanoid": {"humanBones": {"hips": {"node": 1}, "head": {"node": 2}}},
            "expressions": {
                "preset": {
                    "happy": {"morphTargetBinds": [{"node": 0, "index": 0, "weight": 1.0}],
                              "overrideBlink": "block", "isBinary": True},
                    "blink": {"materialColorBinds": [
                        {"material": 0, "type": "color", "targetValue": [1, 0, 0, 1]}]}},
                "custom": {"wink": {"textureTransformBinds": [
                    {"material": 0, "scale": [2, 2], "offset": [0.5, 0]}],
                    "overrideMouth": "blend"}}},
            "lookAt": {"type": "bone", "offsetFromHeadBone": [0, 0.1, 0],
                       "rangeMapHorizontalInner": {"inputMaxValue": 90, "outputScale": 10}}},
        "VRMC_springBone": {
            "specVersion": "1.0",
            "colliders": [{"node": 1, "shape": {"sphere": {"offset": [0, 0, 0], "radius": 0.2}}},
                          {"node": 2, "shape": {"capsule": {"offset": [0, 0, 0], "radius": 0.1,
                                                            "tail": [0, 0.5, 0]}}}],
            "colliderGroups": [{"colliders": [0, 1]}],
            "springs": [{"joints": [{"node": 1, "hitRadius": 0.05, "stiffness": 1.0},
                                    {"node": 2}], "colliderGroups": [0]}]}}
    return m


def vrm0_avatar():
    """The morphed strip as a VRM 0.x avatar (the VRM extension): meta, humanoid, a
    blendShapeMaster of a morph bind and a material value bind, firstPerson's look-at degree
    maps, secondaryAnimation's bone groups and sphere colliders, and MToon's
    materialProperties."""
    m = morphed_strip()
    m.json["materials"] = [{"name": "face"}]
    m.json["meshes"][0]["primitives"][0]["material"] = 0
    m.json["extensionsUsed"] = ["VRM"]
    m.json["extensions"] = {"VRM": {
        "specVersion": "0.0", "exporterVersion": "celvk seeds",
        "meta": {"title": "strip", "author": "celvk", "licenseName": "CC0",
                 "allowedUserName": "Everyone", "commercialUssageName": "Allow"},
        "humanoid": {"humanBones": [{"bone": "hips", "node": 0}, {"bone": "head", "node": 0}]},
        "blendShapeMaster": {"blendShapeGroups": [
            {"name": "Joy", "presetName": "joy", "isBinary": False,
             "binds": [{"mesh": 0, "index": 0, "weight": 100}]},
            {"name": "Blink_L", "presetName": "blink_l",
             "materialValues": [{"materialName": "face", "propertyName": "_Color",
                                 "targetValue": [1, 0, 0, 1]}]},
            {"name": "Custom", "presetName": "unknown", "binds": []}]},
        "firstPerson": {"firstPersonBone": 0, "lookAtTypeName": "BlendShape",
                        "lookAtHorizontalInner": {"xRange": 90, "yRange": 10}},
        "secondaryAnimation": {
            "boneGroups": [{"stiffiness": 1.0, "gravityPower": 0.5, "gravityDir": {"x": 0, "y": -1, "z": 0},
                            "dragForce": 0.4, "center": -1, "hitRadius": 0.02, "bones": [0],
                            "colliderGroups": [0]}],
            "colliderGroups": [{"node": 0, "colliders": [{"offset": {"x": 0, "y": 0, "z": 0},
                                                          "radius": 0.1}]}]},
        "materialProperties": [{"name": "face", "shader": "VRM/MToon", "renderQueue": 2000,
                                "floatProperties": {"_ShadeToony": 0.9, "_ShadeShift": 0.0,
                                                    "_OutlineWidthMode": 1},
                                "vectorProperties": {"_Color": [1, 1, 1, 1],
                                                     "_ShadeColor": [0.5, 0.5, 0.6, 1]},
                                "textureProperties": {}, "keywordMap": {}, "tagMap": {}}]}}
    return m


def main():
    seeds = {"skinned_strip": skinned_strip(), "morphed_strip": morphed_strip(),
             "skinned_morphed_dag": skinned_morphed_dag(), "vrm1_avatar": vrm1_avatar(),
             "vrm0_avatar": vrm0_avatar()}
    for target, extension, encode in (("celvk-fuzz-gltf", ".gltf", Model.gltf),
                                      ("celvk-fuzz-glb", ".glb", Model.glb)):
        folder = os.path.join(HERE, target)
        os.makedirs(folder, exist_ok=True)
        for name, model in seeds.items():
            with open(os.path.join(folder, name + extension), "wb") as out:
                out.write(encode(model))


if __name__ == "__main__":
    main()
