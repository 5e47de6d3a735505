// glTF alphaMode MASK for the fragment stages of the six pipelines and the hull (after the
// materials block: common.glsl, or hull_outline.frag's own).
#ifndef CELVK_ALPHA_MASK_GLSL
#define CELVK_ALPHA_MASK_GLSL

// glTF alphaMode MASK: a fragment whose alpha is below the material's cutoff is not drawn,
// in the colour and the normal-depth outputs alike (so the Sobel outline follows the
// cut-out), and what is drawn is opaque. Other materials keep their alpha.
float cutOut(uint material, float alpha) {
  const MaterialUniforms m = materials.items[material];
  if ((uint(m.params.y) & MATERIAL_FLAG_ALPHA_MASK) == 0u) return alpha;
  if (alpha < m.params.z) discard;
  return 1.0;
}

#endif
