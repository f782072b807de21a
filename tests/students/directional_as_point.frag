// WRONG (one mistake): the directional light is treated as a point light. The student ignores
// position.w and, for every light, takes position.xyz as a point: L = normalize(Pl − P). For a
// directional light xyz is the way towards it (unit), so it becomes a point light a unit from
// the origin, inside or near the model. (Its C = (1, 0, 0), so f_att stays 1.)
// Style: one function, no type branch but the spot's; terms inline.
in vec3 vPositionEye;
in vec3 vNormalEye;
in vec2 vTexcoord;
out vec4 fragColor;

struct Light {
  bool enabled;
  vec4 position;
  vec3 direction;
  vec3 diffuse;
  vec3 specular;
  vec3 attenuation;
  bool spot;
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
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    vec3 Pl = (view * vec4(lights[i].position.xyz, 1.0)).xyz;
    vec3 L = normalize(Pl - P);
    float d = distance(Pl, P);
    vec3 C = lights[i].attenuation;
    float w = 1.0 / (C.x + C.y * d + C.z * d * d);
    if (lights[i].spot) {
      float c = dot(normalize(mat3(view) * lights[i].direction), -L);
      if (!(c > lights[i].cosCutoff)) continue;
      w *= pow((c - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff), lights[i].exponent);
    }
    float NdotL = dot(N, L);
    if (useDiffuse) I += w * lights[i].diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0)
      I += w * lights[i].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
