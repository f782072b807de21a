// CORRECT, saved as Windows Notepad saves it: a UTF-8 byte-order mark and CRLF line ends
// (the shader is correct_out_params'). The grader reads it as editors save it
// (src/util/source_text.h): full marks, lines keeping their numbers. Ünïcödé in a comment: ✓.
in vec3 vPositionEye;
in vec3 vNormalEye;
in vec2 vTexcoord;
out vec4 fragColor;

struct Light {
  bool enabled;
  int type;
  vec4 position;
  vec3 direction;
  vec3 diffuse;
  vec3 specular;
  vec3 attenuation;
  float cosCutoff;
  float exponent;
};
uniform Light lights[MAX_LIGHTS];
uniform int lightCount;
uniform mat4 view;
uniform vec3 ambient, Ks, emissiveFactor;
uniform float shininess;
uniform vec4 baseColorFactor;
uniform sampler2D colorTex, emissiveTex;
uniform bool doubleSided, useAmbient, useDiffuse, useSpecular, useEmissive;

void geometry(int i, vec3 P, out vec3 L, out float weight) {
  weight = 1.0;
  switch (lights[i].type) {
    case 1:  // directional
      L = normalize(mat3(view) * lights[i].position.xyz);
      return;
    default: {
      vec3 Pl = (view * vec4(lights[i].position.xyz, 1.0)).xyz;
      vec3 toLight = Pl - P;
      float d = length(toLight);
      L = toLight / d;
      vec3 C = lights[i].attenuation;
      weight = 1.0 / (C.x + C.y * d + C.z * d * d);
      if (lights[i].type == 2) {
        float cosTheta = dot(normalize(mat3(view) * lights[i].direction), -L);
        float cosEps = lights[i].cosCutoff;
        weight *= cosTheta > cosEps ? pow((cosTheta - cosEps) / (1.0 - cosEps), lights[i].exponent)
                                    : 0.0;
      }
    }
  }
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 diffuseSum = vec3(0.0);
  vec3 specularSum = vec3(0.0);
  int i = 0;
  while (i < lightCount) {
    if (lights[i].enabled) {
      vec3 L;
      float w;
      geometry(i, P, L, w);
      float nl = dot(N, L);
      if (w > 0.0) {
        diffuseSum += w * lights[i].diffuse * max(nl, 0.0);
        if (nl > 0.0)
          specularSum += w * lights[i].specular * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
      }
    }
    i++;
  }
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  if (useDiffuse) I += diffuseSum * Kd;
  if (useSpecular) I += specularSum * Ks;
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
