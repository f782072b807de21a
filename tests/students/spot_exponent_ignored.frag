// WRONG (one mistake): the spot exponent n is ignored: s = (cosθ − cos ε)/(1 − cos ε), as if n
// were always 1. The student declares `exponent` in the struct and never uses it.
// Style: one function, for-loop with continue, ternaries; type read from `spot` and w.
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
  vec3 res = useAmbient ? ambient * Kd : vec3(0.0);
  res += useEmissive ? Ke : vec3(0.0);
  for (int i = 0; i < lightCount; i++) {
    if (!lights[i].enabled) continue;
    bool infinite = lights[i].position.w == 0.0;
    vec3 Pl = vec3(view * vec4(lights[i].position.xyz, 1.0));
    vec3 L = infinite ? normalize(mat3(view) * lights[i].position.xyz) : normalize(Pl - P);
    float d = infinite ? 0.0 : distance(Pl, P);
    vec3 C = lights[i].attenuation;
    float w = 1.0 / (C.x + C.y * d + C.z * d * d);
    if (lights[i].spot) {
      float cosTheta = dot(normalize(mat3(view) * lights[i].direction), -L);
      if (cosTheta <= lights[i].cosCutoff) continue;
      w *= (cosTheta - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff);
    }
    float NL = dot(N, L);
    vec3 term = useDiffuse ? lights[i].diffuse * Kd * max(NL, 0.0) : vec3(0.0);
    term += (useSpecular && NL > 0.0)
                ? lights[i].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess)
                : vec3(0.0);
    res += w * term;
  }
  return clamp(res, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
