// WRONG (one mistake): useSpecular is ignored. The student tests useAmbient, useDiffuse and
// useEmissive but always adds the highlight, so a frame drawn with the specular term switched
// off (the ambient_only, directional_only, point_only and spot_only cases) still shows it.
// Style: one function, the vectors through one homogeneous product; variables named as the
// course's slides (Ia, Il, Is).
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
  vec3 Ia = ambient;
  vec3 I = vec3(0.0);
  if (useAmbient) I += Ia * Kd;
  if (useEmissive) I += Ke;
  vec3 V = normalize(-P);
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    vec3 Il = lights[i].diffuse;
    vec3 Is = lights[i].specular;
    vec4 Pl = view * lights[i].position;
    vec3 Lv = Pl.xyz - P * Pl.w;
    vec3 L = normalize(Lv);
    float d = length(Lv) * Pl.w;
    vec3 C = lights[i].attenuation;
    float fatt = 1.0 / (C.x + C.y * d + C.z * d * d);
    float s = 1.0;
    if (lights[i].spot) {
      float cosTheta = dot(normalize(mat3(view) * lights[i].direction), -L);
      s = cosTheta > lights[i].cosCutoff
              ? pow((cosTheta - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff),
                    lights[i].exponent)
              : 0.0;
    }
    if (fatt * s <= 0.0) continue;
    float NL = dot(N, L);
    vec3 term = vec3(0.0);
    if (useDiffuse) term += Il * Kd * max(NL, 0.0);
    if (NL > 0.0) term += Is * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    I += fatt * s * term;
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
