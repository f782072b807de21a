// WRONG (one mistake): the spot falloff lacks its (1 − cos ε) normalisation:
// s = (cosθ − cos ε)^n. The cut-off test is there, so the cone ends where it should, but s
// never reaches 1 at the axis: with ε = 30° it peaks at 0.13^n, and the spot is far too dim.
// Style: helpers, `type` read, a struct for what a light brings.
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

struct Ray {
  vec3 L;
  float strength;
};

float spotlight(float cosTheta, float cosCut, float n) {
  if (cosTheta < cosCut) return 0.0;
  return pow(cosTheta - cosCut, n);
}

Ray incoming(Light l, vec3 P) {
  if (l.type == 1) return Ray(normalize(mat3(view) * l.position.xyz), 1.0);
  vec3 Pl = vec3(view * vec4(l.position.xyz, 1.0));
  vec3 L = normalize(Pl - P);
  float d = length(Pl - P);
  float f = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
  if (l.type == 2)
    f *= spotlight(dot(normalize(mat3(view) * l.direction), -L), l.cosCutoff, l.exponent);
  return Ray(L, f);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;
  if (useEmissive) color += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    Ray r = incoming(lights[i], P);
    if (r.strength <= 0.0) continue;
    float nl = dot(N, r.L);
    vec3 c = vec3(0.0);
    if (useDiffuse) c += lights[i].diffuse * Kd * max(nl, 0.0);
    if (useSpecular && nl > 0.0)
      c += lights[i].specular * Ks * pow(max(dot(reflect(-r.L, N), V), 0.0), shininess);
    color += r.strength * c;
  }
  return clamp(color, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
