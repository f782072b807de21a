// WRONG (one mistake): f_att = 1/(c0 + c1·d + c2·d): the quadratic coefficient multiplies d,
// not d². A light with c2 != 0 falls off too slowly.
// Style: a helper per light type, comments in English, the type from position.w and `spot`.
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

// constant, linear and quadratic attenuation
float attenuation(vec3 k, float dist) {
  float constant = k.x;
  float linear = k.y * dist;
  float quadratic = k.z * dist;
  return 1.0 / (constant + linear + quadratic);
}

vec3 brdf(Light l, vec3 N, vec3 L, vec3 V, vec3 Kd) {
  float nl = dot(N, L);
  vec3 r = vec3(0.0);
  if (useDiffuse) r += l.diffuse * Kd * max(nl, 0.0);
  if (useSpecular && nl > 0.0) r += l.specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  return r;
}

vec3 positional(Light l, vec3 P, vec3 N, vec3 V, vec3 Kd) {
  vec3 Pl = (view * vec4(l.position.xyz, 1.0)).xyz;
  vec3 L = normalize(Pl - P);
  float k = attenuation(l.attenuation, distance(Pl, P));
  if (l.spot) {
    float c = dot(normalize((view * vec4(l.direction, 0.0)).xyz), -L);
    if (c <= l.cosCutoff) return vec3(0.0);
    k *= pow((c - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent);
  }
  return k * brdf(l, N, L, V, Kd);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 c = vec3(0.0);
  if (useAmbient) c += ambient * Kd;
  if (useEmissive) c += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    if (lights[i].position.w == 0.0)
      c += brdf(lights[i], N, normalize((view * vec4(lights[i].position.xyz, 0.0)).xyz), V, Kd);
    else
      c += positional(lights[i], P, N, V, Kd);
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
