// A correct shade(), as a student might write it from the course's equations without the
// project's code: its own helper per term, R = 2(N·L)N − L written out, f_att in Horner's form,
// no REPORT_EXACT branch. `phong-demo grade` must give it full marks (tests/cli/grade_test.py).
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

float falloff(vec3 c, float d) { return 1.0 / (c.x + d * (c.y + d * c.z)); }

float spotFactor(Light l, vec3 toFragment) {
  vec3 axis = normalize(mat3(view) * l.direction);
  float cosTheta = dot(axis, toFragment);
  if (cosTheta <= l.cosCutoff) return 0.0;
  return pow((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent);
}

vec3 lambert(vec3 Il, vec3 Kd, float nDotL) { return Il * Kd * max(nDotL, 0.0); }

vec3 highlight(vec3 Is, vec3 N, vec3 L, vec3 V, float nDotL) {
  if (nDotL <= 0.0) return vec3(0.0);
  vec3 R = 2.0 * nDotL * N - L;
  return Is * Ks * pow(max(dot(R, V), 0.0), shininess);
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
    float weight = 1.0;
    if (l.position.w == 0.0) {
      L = normalize(mat3(view) * l.position.xyz);
    } else {
      vec3 Pl = (view * vec4(l.position.xyz, 1.0)).xyz;
      L = normalize(Pl - P);
      weight = falloff(l.attenuation, distance(Pl, P));
      if (l.spot) weight *= spotFactor(l, -L);
    }
    if (weight <= 0.0) continue;
    float nDotL = dot(N, L);
    vec3 term = vec3(0.0);
    if (useDiffuse) term += lambert(l.diffuse, Kd, nDotL);
    if (useSpecular) term += highlight(l.specular, N, L, V, nDotL);
    sum += weight * term;
  }
  return clamp(sum, 0.0, 1.0);
}

void main() {
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
