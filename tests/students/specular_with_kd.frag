// WRONG (one mistake): the specular term is multiplied by Kd (the texture colour) where Ks
// belongs: Is·Kd·max(R·V, 0)^α. The highlight takes the surface's colour and is dimmer.
// Style: a function per term, called from a compact loop; `type` read.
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

uniform mat4 view;
uniform Light lights[MAX_LIGHTS];
uniform int lightCount;
uniform vec3 ambient;
uniform vec3 Ks;
uniform float shininess;
uniform vec4 baseColorFactor;
uniform vec3 emissiveFactor;
uniform sampler2D colorTex;
uniform sampler2D emissiveTex;
uniform bool doubleSided;
uniform bool useAmbient, useDiffuse, useSpecular, useEmissive;

vec3 diffuseTerm(vec3 Il, vec3 Kd, vec3 N, vec3 L) { return Il * Kd * max(dot(N, L), 0.0); }

vec3 specularTerm(vec3 Is, vec3 Kd, vec3 N, vec3 L, vec3 V) {
  if (dot(N, L) <= 0.0) return vec3(0.0);
  vec3 R = reflect(-L, N);
  return Is * Kd * pow(max(dot(R, V), 0.0), shininess);  // the material's colour
}

float attenuationFactor(vec3 C, float d) { return 1.0 / (C.x + C.y * d + C.z * d * d); }

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int i = 0; i < lightCount; i++) {
    Light l = lights[i];
    if (!l.enabled) continue;
    vec3 L;
    float k = 1.0;
    if (l.type == 1) {
      L = normalize(vec3(view * vec4(l.position.xyz, 0.0)));
    } else {
      vec3 lp = vec3(view * vec4(l.position.xyz, 1.0));
      L = normalize(lp - P);
      k = attenuationFactor(l.attenuation, length(lp - P));
      if (l.type == 2) {
        float ct = dot(normalize(vec3(view * vec4(l.direction, 0.0))), -L);
        k = ct > l.cosCutoff ? k * pow((ct - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent)
                             : 0.0;
      }
    }
    if (k == 0.0) continue;
    vec3 c = vec3(0.0);
    if (useDiffuse) c += diffuseTerm(l.diffuse, Kd, N, L);
    if (useSpecular) c += specularTerm(l.specular, Kd, N, L, V);
    I += k * c;
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
