// WRONG (one mistake): V is not normalised. The student writes V = -P (the vector to the eye at
// its full length, about 4 here), so R·V is scaled by |P| and the highlight is too big and
// saturated. Everything else is right.
// Style: helpers for each light type, a Spanish-speaking student's English names.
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

const int POINT = 0;
const int DIRECTIONAL = 1;
const int SPOT = 2;

vec3 terms(Light l, vec3 N, vec3 L, vec3 V, vec3 Kd) {
  float cosine = dot(N, L);
  vec3 r = vec3(0.0);
  if (useDiffuse) r += l.diffuse * Kd * max(cosine, 0.0);
  if (useSpecular && cosine > 0.0) {
    vec3 R = reflect(-L, N);
    r += l.specular * Ks * pow(max(dot(R, V), 0.0), shininess);
  }
  return r;
}

vec3 pointLight(Light l, vec3 P, vec3 N, vec3 V, vec3 Kd) {
  vec3 pos = (view * vec4(l.position.xyz, 1.0)).xyz;
  float d = distance(pos, P);
  float fatt = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
  return fatt * terms(l, N, normalize(pos - P), V, Kd);
}

vec3 directionalLight(Light l, vec3 N, vec3 V, vec3 Kd) {
  vec3 L = normalize((view * vec4(-l.direction, 0.0)).xyz);
  return terms(l, N, L, V, Kd);
}

vec3 spotLight(Light l, vec3 P, vec3 N, vec3 V, vec3 Kd) {
  vec3 pos = (view * vec4(l.position.xyz, 1.0)).xyz;
  vec3 L = normalize(pos - P);
  vec3 D = normalize((view * vec4(l.direction, 0.0)).xyz);
  float cosTheta = dot(D, -L);
  if (cosTheta <= l.cosCutoff) return vec3(0.0);
  float s = pow((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent);
  float d = distance(pos, P);
  float fatt = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
  return fatt * s * terms(l, N, L, V, Kd);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = -P;  // towards the eye
  vec3 c = vec3(0.0);
  if (useAmbient) c += ambient * Kd;
  if (useEmissive) c += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    if (lights[i].type == POINT) c += pointLight(lights[i], P, N, V, Kd);
    else if (lights[i].type == DIRECTIONAL) c += directionalLight(lights[i], N, V, Kd);
    else if (lights[i].type == SPOT) c += spotLight(lights[i], P, N, V, Kd);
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
