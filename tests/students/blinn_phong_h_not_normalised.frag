// WRONG (two mistakes, one the other's cause): Blinn-Phong's half vector instead of Phong's R,
// and H = L + V left unnormalised. The student "optimised" reflect() away with the half vector
// and forgot normalize(): |H| is up to 2, so max(N·H, 0)^α overflows the highlight, which spreads
// over most of the lit side.
// Style: helpers, comments in English, the type read from position.w / spot.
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

vec3 eyeDir(vec3 v) { return (view * vec4(v, 0.0)).xyz; }
vec3 eyePoint(vec3 p) { return (view * vec4(p, 1.0)).xyz; }

float distanceFactor(vec3 C, float d) { return 1.0 / (C.x + C.y * d + C.z * d * d); }

float spotCone(Light l, vec3 L) {
  float cosTheta = dot(normalize(eyeDir(l.direction)), -L);
  return cosTheta > l.cosCutoff
             ? pow((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent)
             : 0.0;
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 sum = vec3(0.0);
  if (useAmbient) sum += ambient * Kd;
  if (useEmissive) sum += Ke;
  for (int i = 0; i < lightCount; ++i) {
    Light l = lights[i];
    if (!l.enabled) continue;
    vec3 L;
    float k;
    if (l.position.w == 0.0) {
      L = normalize(eyeDir(l.position.xyz));
      k = 1.0;
    } else {
      vec3 Pl = eyePoint(l.position.xyz);
      L = normalize(Pl - P);
      k = distanceFactor(l.attenuation, distance(Pl, P));
      if (l.spot) k *= spotCone(l, L);
    }
    if (k <= 0.0) continue;
    float NdotL = dot(N, L);
    vec3 c = vec3(0.0);
    if (useDiffuse) c += l.diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0) {
      vec3 H = L + V;  // half vector
      c += l.specular * Ks * pow(max(dot(N, H), 0.0), shininess);
    }
    sum += k * c;
  }
  return clamp(sum, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
