// WRONG (one mistake): useDiffuse is ignored. The diffuse term Il·Kd·max(N·L, 0) is always
// added, so the ambient_only, emissive_only and specular_only cases show the lit surface too.
// Style: one long function, a `continue` for each light that adds nothing, `type` read.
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
  vec3 c = vec3(0.0);
  if (useAmbient) c += ambient * Kd;
  if (useEmissive) c += Ke;
  vec3 toEye = normalize(-P);
  for (int idx = 0; idx < lightCount; idx++) {
    if (!lights[idx].enabled) continue;
    bool directional = lights[idx].type == 1;
    bool isSpot = lights[idx].type == 2;
    vec3 lightPos = (view * vec4(lights[idx].position.xyz, 1.0)).xyz;
    vec3 L = directional ? normalize((view * vec4(lights[idx].position.xyz, 0.0)).xyz)
                         : normalize(lightPos - P);
    float dist = directional ? 0.0 : length(lightPos - P);
    vec3 C = lights[idx].attenuation;
    float f = directional ? 1.0 : 1.0 / (C.x + C.y * dist + C.z * dist * dist);
    if (isSpot) {
      float cosT = dot(normalize((view * vec4(lights[idx].direction, 0.0)).xyz), -L);
      if (cosT <= lights[idx].cosCutoff) continue;
      f *= pow((cosT - lights[idx].cosCutoff) / (1.0 - lights[idx].cosCutoff),
               lights[idx].exponent);
    }
    float ndl = dot(N, L);
    c += f * lights[idx].diffuse * Kd * max(ndl, 0.0);
    if (useSpecular && ndl > 0.0) {
      vec3 R = reflect(-L, N);
      c += f * lights[idx].specular * Ks * pow(max(dot(R, toEye), 0.0), shininess);
    }
  }
  return clamp(c, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
