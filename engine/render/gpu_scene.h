// The GPU copy of a Scene: vertex and index buffers per mesh, textures, the material array
// UBO with one set 1 per texture, and per-frame-slot camera/light UBOs and sets (set 0).
// Built once from a Scene; per-frame data is rewritten with updateFrame() before drawing.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/core/handle.h"
#include "engine/core/memory.h"
#include "engine/render/gpu_texture.h"
#include "engine/render/mesh_deformer.h"
#include "engine/render/toon_textures.h"
#include "engine/scene/scene.h"
#include "engine/scene/screen_rect.h"
#include "engine/scene/shadow_projection.h"
#include "engine/scene/shadows.h"
#include "engine/scene/tile_cover.h"
#include "engine/scene/toon.h"

namespace celvk {

class Context;
class ShadingPipelines;

// Objects [first, first + count) of a scene; the default is all of them.
struct ObjectRange {
  uint32_t first = 0;
  uint32_t count = UINT32_MAX;
};

// Which surfaces a draw covers: glTF BLEND materials go after the opaque ones.
enum class DrawnSurfaces { All, Opaque, Blended };

// Per-frame rasterizer choices the paper's keyboard controller toggles.
struct DrawOptions {
  // Double-sided materials are culled only where that cannot change the picture: on a
  // closed mesh with the eye outside it (GpuScene::draw says how).
  bool cullBackFaces = true;
  bool clockwiseFrontFaces = false;  // the paper's counter-clockwise / clockwise toggle
  ObjectRange objects;               // what to draw (a Model's objects, or all)
  // The inverted-hull outline: bind the welded normals (mesh_processing.h) as binding 1
  // (LOCATION_SMOOTH_NORMAL), and cull front faces instead of back faces.
  bool weldedNormals = false;
  bool cullFrontFaces = false;
  // Blended: only the BLEND materials' triangles, objects back to front (farthest box
  // centre first) so each blends over what is behind it.
  DrawnSurfaces surfaces = DrawnSurfaces::All;
};

class GpuScene {
 public:
  // `frameSlots` is the number of frames that may be in flight at once; each gets its own
  // UBOs so the CPU never writes what the GPU may still be reading. Throws celvk::Error
  // when the scene exceeds MAX_LIGHTS or MAX_MATERIALS or refers to what does not exist.
  GpuScene(const Context& context, const ShadingPipelines& pipelines, const Scene& scene,
           uint32_t frameSlots = 1);

  // Writes the camera, M, the lights (transformed to eye space) and the objects' poses
  // (transforms, joint matrices, morph weights: scene/rig.h) for `slot`. `scene` must
  // have the objects it was built from, posed as it likes.
  // `aspect` is the target's width / height; `levels` is M (>= 1).
  // `toon`: the parameters of the cel pipelines' toon options (scene/toon.h).
  // `shadows`: when enabled, plans the casting lights' maps over `shadowCasters` (what the
  // frame draws: those objects cast and receive) for the shadow pass and the lit shaders.
  void updateFrame(uint32_t slot, const Scene& scene, float aspect, uint32_t levels,
                   const ToonSettings& toon = {}, const ShadowSettings& shadows = {},
                   ObjectRange shadowCasters = {});

  // Records a copy of `scene`'s material colours (the paper's material, the shade colours)
  // into the material buffers every frame slot reads: after the reads of the frames before,
  // before this frame's passes, outside a rendering scope. For an app that edits materials
  // while frames are in flight (celvk-demo's overlay); `scene` has the materials it was
  // built from, their textures unchanged.
  void recordMaterialUpdate(VkCommandBuffer commands, const Scene& scene) const;
  // Uploads `scene`'s toon lookups (Scene::toonRamp, ::xtoonMap) in place of the ones
  // drawn so far. No frame may be in flight: the old images are destroyed.
  void replaceToonLookups(const Scene& scene);

  // The shadow maps the last updateFrame() planned for `slot`; no layers: no shadows.
  const ShadowPlan& shadowPlan(uint32_t slot) const { return frames_.at(slot).shadowPlan; }
  // Draws the planned casters' depth into shadow map `layer` of `slot`'s plan: positions
  // only, one draw per object. The pipeline (ShadingPipelines::shadowCasterPipeline),
  // viewport, scissor and depth bias are the caller's.
  // Objects with a MASK or BLEND material draw with `cutOut` instead, per range with its
  // material set, so that their shadow is cut out as they are (BLEND: where the alpha is
  // below 0.5).
  struct ShadowCasterPipelines {
    VkPipeline opaque = VK_NULL_HANDLE;
    VkPipelineLayout opaqueLayout = VK_NULL_HANDLE;
    VkPipeline cutOut = VK_NULL_HANDLE;  // may be null when hasCutOutCasters() is false
    VkPipelineLayout cutOutLayout = VK_NULL_HANDLE;
  };
  void drawShadowCasters(VkCommandBuffer commands, uint32_t slot, uint32_t layer,
                         const ShadowCasterPipelines& pipelines) const;
  // Whether `slot`'s planned casters include an object with a MASK or BLEND material.
  bool hasCutOutCasters(uint32_t slot) const;

  // The skin and morph pre-pass of `slot` (MeshDeformer), before any pass that draws.
  void recordDeformation(VkCommandBuffer commands, uint32_t slot) const {
    deformer_.record(commands, slot);
  }
  bool hasDeformedObjects() const { return !deformer_.empty(); }

  // Binds set 0 of `slot` and draws every object: one draw per group of triangles that
  // share a texture and sidedness, front faces flipped for mirroring transforms.
  // The pipeline, viewport and scissor are the caller's.
  void draw(VkCommandBuffer commands, uint32_t slot, VkPipelineLayout layout,
            const DrawOptions& options) const;

  // Marks on `cover` (a grid over the target) every tile within `margin` pixels of a pixel
  // that the objects in `objects` can cover in `slot`'s frame (as last written by
  // updateFrame): the screen rectangles of each mesh's cluster boxes (mesh_clusters.h),
  // those outside the view volume skipped; the whole target where a box has no rectangle.
  void markCoverage(uint32_t slot, ObjectRange objects, int32_t margin, TileCover& cover) const;

  std::size_t triangleCount() const { return triangleCount_; }
  // Whether any of `objects` has triangles of a BLEND material.
  bool hasBlendedSurfaces(ObjectRange objects) const;
  // The number of lights the last updateFrame() wrote for `slot` (0..MAX_LIGHTS): what the
  // frame's shaders see, so what picks the pipeline variant (ShadingPipelines::pipeline).
  uint32_t lightCount(uint32_t slot) const { return frames_.at(slot).lightCount; }
  uint32_t frameSlots() const { return static_cast<uint32_t>(frames_.size()); }
  // The TEXTURE_SAMPLE_* samples the scene's materials need: its pipelines' key.
  uint32_t textureSamples() const { return textureSamples_; }

 private:
  // Triangles of one mesh that share a material set (a textured material, or all the
  // untextured ones) and sidedness.
  struct DrawRange {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    uint32_t materialSet = 0;  // index into materialSets_
    bool doubleSided = false;
    bool blend = false;  // Material::blend: after every opaque range (they sort first)
  };
  struct GpuMesh {
    Buffer vertices;
    Buffer weldedNormals;  // one vec3 per vertex, for the inverted-hull outline
    Buffer indices;
    std::vector<DrawRange> ranges;
    Bounds bounds;                 // object space
    std::vector<Bounds> clusters;  // object space, clusterBounds(): tighter screen coverage
    bool closed = false;           // isClosedSurface(): back faces hidden from outside
    bool hasBlend = false;         // a range of a BLEND material
    bool cutsItsShadow = false;    // a triangle of a MASK or BLEND material
  };
  struct FrameSlot {
    Buffer uniforms;  // FrameUniforms, then LightsUniforms at an aligned offset
    VkDescriptorSet set = VK_NULL_HANDLE;  // owned by pool_
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f};      // world space
    float nearReach = 0.0f;   // farthest distance from the eye of a point on the near plane
    uint32_t lightCount = 0;  // lights.count.x as last written
    ShadowPlan shadowPlan;
    ObjectRange shadowCasters;
    // Per object as last posed: object -> world, and the object-space box of its vertices.
    std::vector<glm::mat4> transforms;
    std::vector<Bounds> bounds;
    // Whether the object is drawn mirrored, its front faces clockwise on screen: its
    // transform's determinant is negative, or (skinned) most of its joint matrices mirror.
    std::vector<char> mirrored;
  };
  static constexpr uint32_t kNotDeformed = UINT32_MAX;

  // [first, end) of objects_ that `objects` names, clipped to the scene.
  std::pair<std::size_t, std::size_t> objectSpan(ObjectRange objects) const;
  GpuMesh uploadMesh(const Mesh& mesh, const Scene& scene) const;
  // The world box of `objects` in `frame` (the zero box when they draw nothing).
  Bounds worldBounds(const FrameSlot& frame, ObjectRange objects) const;
  void updatePoses(FrameSlot& frame, uint32_t slot, const Scene& scene);
  // The vertex buffers object `i` draws in `slot`: the mesh's, or its posed copy.
  std::array<VkBuffer, 2> vertexBuffers(uint32_t slot, std::size_t i) const;
  // The objects `options` draws, in the order it draws them.
  std::vector<std::size_t> drawOrder(const FrameSlot& frame, const DrawOptions& options) const;

  const Context& context_;
  DescriptorPoolHandle pool_;
  std::vector<GpuTexture> textures_;  // [0]: white; [i + 1]: scene.textures[i]
  ToonTextures toonTextures_;         // the scene's toon lookups (set 0)
  Buffer materials_;                  // one MaterialsUniforms
  Buffer toonMaterials_;              // one ToonMaterialsUniforms
  // [0]: the untextured materials'; then one per textured material. Owned by pool_.
  std::vector<VkDescriptorSet> materialSets_;
  std::vector<uint32_t> materialSetOf_;  // per scene material: its index in materialSets_
  Buffer textureSets_;                   // a TextureSetUniforms per material set, aligned
  uint32_t textureSamples_ = 0;          // TEXTURE_SAMPLE_* bits
  std::vector<GpuMesh> meshes_;
  std::vector<FrameSlot> frames_;
  std::vector<SceneObject> objects_;
  std::vector<uint32_t> deformed_;  // per object: its MeshDeformer index, or kNotDeformed
  MeshDeformer deformer_;
  VkDeviceSize lightsOffset_ = 0;
  VkDeviceSize shadowsOffset_ = 0;  // ShadowUniforms in each frame slot's buffer
  std::size_t triangleCount_ = 0;
};

}  // namespace celvk
