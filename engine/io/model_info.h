// What a model file holds, as celvk-render --info prints it: its meshes (primitives,
// triangles, morph targets), materials (alpha mode, MToon or unlit, a VRM 0.x shader),
// clips (channels and length), skins, extensions, and for a VRM avatar (1.0's VRMC_vrm or
// 0.x's VRM) its meta (name, authors, licence and permission fields), humanoid bones,
// expressions (0.x blendShapeGroups with the 1.0 preset each maps to), look-at type and
// spring bones. Read from the glTF JSON alone, without loading geometry, so a file the
// renderer cannot draw (a VRM 0.x avatar today) can still be described. OBJ files are
// described from what the OBJ loader reads.
#pragma once

#include <filesystem>
#include <string>

namespace celvk {

// The description, one fact a line. Throws celvk::Error naming the file when it cannot be
// read or is not a glTF, GLB, VRM or OBJ file.
std::string describeModelFile(const std::filesystem::path& path);

// A VRM 0.x blendShapeGroup's presetName as VRM 1.0's expression preset names it (the
// migration's table: joy -> happy, a -> aa, blink_l -> blinkLeft, ...); "" for "unknown"
// and names 0.x does not define.
std::string vrm1ExpressionFor(const std::string& presetName0x);

}  // namespace celvk
