// CORRECT: a function per light type (point, directional, spot), each returning its whole
// contribution, and a dispatch on `type` (0 point, 1 directional, 2 spot). The Phong terms are
// written once, in litTerms(). `phong-demo grade` must give it full marks.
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
uniform bool useAmbient;
uniform bool useDiffuse;
uniform bool useSpecular;
uniform bool useEmissive;

const int POINT_LIGHT = 0;
const int DIRECTIONAL_LIGHT = 1;
const int SPOT_LIGHT = 2;

vec3 litTerms(Light l, vec3 N, vec3 L, vec3 V, vec3 Kd) {
  float NdotL = dot(N, L);
  vec3 c = vec3(0.0);
  if (useDiffuse) c += l.diffuse * Kd * max(NdotL, 0.0);
  if (useSpecular && NdotL > 0.0) {
    vec3 R = reflect(-L, N);
    c += l.specular * Ks * pow(max(dot(R, V), 0.0), shininess);
  }
  return c;
}

float fAtt(vec3 C, float d) { return 1.0 / (C.x + C.y * d + C.z * d * d); }

vec3 pointLight(Light l, vec3 P, vec3 N, vec3 V, vec3 Kd) {
  vec3 Pl = (view * vec4(l.position.xyz, 1.0)).xyz;
  return fAtt(l.attenuation, distance(Pl, P)) * litTerms(l, N, normalize(Pl - P), V, Kd);
}

vec3 directionalLight(Light l, vec3 N, vec3 V, vec3 Kd) {
  vec3 L = normalize((view * vec4(-l.direction, 0.0)).xyz);
  return litTerms(l, N, L, V, Kd);
}

vec3 spotLight(Light l, vec3 P, vec3 N, vec3 V, vec3 Kd) {
  vec3 Pl = (view * vec4(l.position.xyz, 1.0)).xyz;
  vec3 L = normalize(Pl - P);
  vec3 D = normalize((view * vec4(l.direction, 0.0)).xyz);
  float cosTheta = dot(D, -L);
  if (!(cosTheta > l.cosCutoff)) return vec3(0.0);
  float s = pow((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent);
  return fAtt(l.attenuation, distance(Pl, P)) * s * litTerms(l, N, L, V, Kd);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    if (lights[i].type == POINT_LIGHT) I += pointLight(lights[i], P, N, V, Kd);
    else if (lights[i].type == DIRECTIONAL_LIGHT) I += directionalLight(lights[i], N, V, Kd);
    else if (lights[i].type == SPOT_LIGHT) I += spotLight(lights[i], P, N, V, Kd);
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
