// WRONG (one mistake): L is reversed. The student writes L = normalize(P - Pl), from the light
// to the fragment (the way the light travels), where the model wants fragment → light; for the
// directional light they use `direction` as is, again the way the light travels. Lit sides
// come out dark and the dark sides lit.
// Style: one function with the types in an if/else chain read from `type`.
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

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 col = vec3(0.0);
  if (useAmbient) col += ambient * Kd;
  if (useEmissive) col += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    vec3 L;
    float w = 1.0;
    if (lights[i].type == 1) {
      L = normalize(vec3(view * vec4(lights[i].direction, 0.0)));  // light's direction
    } else {
      vec3 Pl = vec3(view * vec4(lights[i].position.xyz, 1.0));
      L = normalize(P - Pl);  // light ray, light -> surface
      float d = length(P - Pl);
      vec3 C = lights[i].attenuation;
      w = 1.0 / (C.x + C.y * d + C.z * d * d);
      if (lights[i].type == 2) {
        vec3 D = normalize(vec3(view * vec4(lights[i].direction, 0.0)));
        float cosTheta = dot(D, L);  // both point away from the light
        w *= cosTheta > lights[i].cosCutoff
                 ? pow((cosTheta - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff),
                       lights[i].exponent)
                 : 0.0;
      }
    }
    if (w <= 0.0) continue;
    float NdotL = dot(N, L);
    if (useDiffuse) col += w * lights[i].diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0)
      col += w * lights[i].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  }
  return clamp(col, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
