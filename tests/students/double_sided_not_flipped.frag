// WRONG (one mistake): double-sided faces are not turned round. main() normalises the normal
// but never flips it for a back face of a double-sided material (doubleSided && !gl_FrontFacing),
// so the inside of an open double-sided mesh is lit as if from behind: dark, or lit by the
// lights on the other side. shade() itself is right.
// Style: helpers, `type` read; the uniform doubleSided declared and unused.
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

float attenuationAt(vec3 C, float d) { return 1.0 / (C.x + C.y * d + C.z * d * d); }

float coneAt(Light l, vec3 L) {
  float c = dot(normalize(vec3(view * vec4(l.direction, 0.0))), -L);
  return c > l.cosCutoff ? pow((c - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent) : 0.0;
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int i = 0; i < lightCount; ++i) {
    Light l = lights[i];
    if (!l.enabled) continue;
    vec3 L;
    float k = 1.0;
    if (l.type == 1) {
      L = normalize(vec3(view * vec4(l.position.xyz, 0.0)));
    } else {
      vec3 Pl = vec3(view * vec4(l.position.xyz, 1.0));
      L = normalize(Pl - P);
      k = attenuationAt(l.attenuation, distance(Pl, P));
      if (l.type == 2) k *= coneAt(l, L);
    }
    if (k <= 0.0) continue;
    float NdotL = dot(N, L);
    vec3 c = vec3(0.0);
    if (useDiffuse) c += l.diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0)
      c += l.specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    I += k * c;
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
