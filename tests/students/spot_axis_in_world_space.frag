// WRONG (one mistake): the spot's axis D is not transformed into eye space. The position goes
// through `view`, but cosθ = D·(−L) takes `direction` as written in the scene (world space), so
// the cone points the wrong way whenever the camera is turned (it is right only when `view` has
// no rotation).
// Style: helpers, `type` read, a struct returned per light.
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

struct Sample {
  vec3 L;
  float w;
};

Sample sampleLight(Light l, vec3 P) {
  Sample s;
  if (l.type == 1) {
    s.L = normalize((view * vec4(l.position.xyz, 0.0)).xyz);
    s.w = 1.0;
    return s;
  }
  vec3 Pl = (view * vec4(l.position.xyz, 1.0)).xyz;
  s.L = normalize(Pl - P);
  float d = distance(Pl, P);
  s.w = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
  if (l.type == 2) {
    vec3 D = normalize(l.direction);  // spot axis
    float cosTheta = dot(D, -s.L);
    s.w *= cosTheta > l.cosCutoff
               ? pow((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent)
               : 0.0;
  }
  return s;
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 c = vec3(0.0);
  if (useAmbient) c += ambient * Kd;
  if (useEmissive) c += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    Sample s = sampleLight(lights[i], P);
    if (s.w <= 0.0) continue;
    float nl = dot(N, s.L);
    vec3 t = vec3(0.0);
    if (useDiffuse) t += lights[i].diffuse * Kd * max(nl, 0.0);
    if (useSpecular && nl > 0.0)
      t += lights[i].specular * Ks * pow(max(dot(reflect(-s.L, N), V), 0.0), shininess);
    c += s.w * t;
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
