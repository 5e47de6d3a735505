// The paper's illumination and quantization, in eye coordinates. engine/scene/shading.h
// holds the CPU twin of toonify() that the tests compare against.
#ifndef CELVK_LIGHTING_GLSL
#define CELVK_LIGHTING_GLSL

// Phong illumination of one light: ambient + diffuse + specular with shininess.
// eyePosition and normal are in eye space; normal is unit length.
vec3 phongIllumination(vec3 eyePosition, vec3 normal, Light light) {
  vec3 toLight = normalize(light.eyePosition.xyz - eyePosition);
  vec3 toViewer = normalize(-eyePosition);  // the eye sits at the origin of eye space
  float diffuseTerm = max(dot(normal, toLight), 0.0);
  // No highlight on faces turned away from the light, or it bleeds around the terminator.
  float specularTerm = diffuseTerm > 0.0
      ? pow(max(dot(reflect(-toLight, normal), toViewer), 0.0), material.params.x)
      : 0.0;
  return light.ambient.rgb * material.ambient.rgb +
         light.diffuse.rgb * material.diffuse.rgb * diffuseTerm +
         light.specular.rgb * material.specular.rgb * specularTerm;
}

// The sum over all lights of the scene.
vec3 phongIlluminationAllLights(vec3 eyePosition, vec3 normal) {
  vec3 color = vec3(0.0);
  for (uint i = 0u; i < lighting.count.x; ++i)
    color += phongIllumination(eyePosition, normal, lighting.lights[i]);
  return color;
}

// The paper's toonify(): ceil(intensity * M) / M. The paper says intensity lies in [0, 1],
// but L.N is negative on faces turned away from the light: clamp to [0, 1] first.
float toonify(float intensity, uint levels) {
  float m = float(levels);
  return ceil(clamp(intensity, 0.0, 1.0) * m) / m;
}

// The paper's cel inputs for one vertex, from the scene's first light (the paper has one):
// c = diffuse_light * diffuse_material, intensity = L.N with L and N normalized in eye space.
void celInputs(vec3 eyePosition, vec3 eyeNormal, out vec4 baseColor, out float intensity) {
  Light light = lighting.lights[0];
  baseColor = vec4(light.diffuse.rgb * material.diffuse.rgb, material.diffuse.a);
  vec3 toLight = normalize(light.eyePosition.xyz - eyePosition);
  intensity = dot(toLight, normalize(eyeNormal));
}

#endif
