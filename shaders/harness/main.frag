// main.frag: the harness after an exercise file: the fragment's inputs, the material's
// textures, the normal (a double-sided back face's turned round, flat shading's one per face),
// the call to shade(), and the output's encoding. A file with a main() of its own (the whole
// program, as courses handed it out before) is compiled without this harness.

in vec3 vPositionEye;
in vec3 vNormalEye;
in vec2 vTexcoord;
#if LIGHTING_MODEL == 4
in vec3 vLitDiffuse;  // gouraudVertex's sums, interpolated across the triangle
in vec3 vLitSpecular;
#endif

out vec4 fragColor;

uniform vec4 baseColorFactor;
uniform vec3 emissiveFactor;
uniform sampler2D colorTex;     // K_d texture (white when the mesh has none)
uniform sampler2D emissiveTex;  // K_e texture (white; the factor is black when there is none)
uniform bool doubleSided;       // glTF material: a back face is lit as seen, normal turned round

// Flat shading's normal: the face's own, from how P changes across the pixel (it faces the eye).
vec3 flatNormal(vec3 P) {
  return normalize(cross(dFdx(P), dFdy(P)));
}

// The sRGB transfer function (IEC 61966-2-1), for SRGB_OUTPUT: linear results encoded.
vec3 srgbEncode(vec3 c) {
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
#ifdef COMPILE_IN_LIGHTS
  compileInLights();  // harness/lights.glsl: the scene's lights, constant where they are
#endif
  // NO_COLOR_TEXTURE / NO_EMISSIVE_TEXTURE (the viewer's, where no primitive has that texture):
  // the white texture's 1 · factor is the factor, without the sample.
#ifdef NO_COLOR_TEXTURE
  vec3 Kd = baseColorFactor.rgb;
#else
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
#endif
#ifdef NO_EMISSIVE_TEXTURE
  vec3 Ke = emissiveFactor;
#else
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
#endif
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
#if LIGHTING_MODEL == 3
  N = flatNormal(vPositionEye);
#endif
#ifdef SHOW_MAP
  fragColor = vec4(showMap(vPositionEye, N), 1.0);  // harness/maps.glsl
#else
#if LIGHTING_MODEL == 4
  // Gouraud: the vertices' light, interpolated, times this pixel's Kd (harness/gouraud.glsl).
  vec3 color = clamp((useEmissive ? Ke : vec3(0.0)) + Kd * vLitDiffuse + vLitSpecular, 0.0, 1.0);
#else
  vec3 color = shade(vPositionEye, N, Kd, Ke);
#endif
#ifdef SRGB_OUTPUT
  color = srgbEncode(color);
#endif
  fragColor = vec4(color, 1.0);
#endif
}
