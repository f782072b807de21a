// Fragment stage: shade() is the Phong sum of docs/lighting.md, in eye space.
//
//   I = Ia·Ka + Ke + Σ f_att · s · ( Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α ),  clamped to [0, 1]
//
// Lights arrive in world space, as the scene file writes them; the view matrix brings points in with
// w = 1 and directions with w = 0, as the course does. The C++ side prepends `#version 330 core`,
// `#define MAX_POINT_LIGHTS`, `MAX_DIRECTIONAL_LIGHTS`, `MAX_SPOT_LIGHTS`, `REPORT_EXACT`,
// `FIXED_LIGHT_COUNTS` (with `POINT_LIGHT_COUNT`..., `POINT_SPECULAR_MASK`... when 1) and
// `#line 1`.

in vec3 vPositionEye;
in vec3 vNormalEye;
in vec2 vTexcoord;

out vec4 fragColor;

struct PointLight {
  bool enabled;
  vec3 position;     // Pl, world space
  vec3 diffuse;      // I_l
  vec3 specular;     // I_s
  vec3 attenuation;  // C = (c0, c1, c2)
};

struct DirectionalLight {
  bool enabled;
  vec3 direction;  // the way the light travels, world space (w = 0)
  vec3 diffuse;
  vec3 specular;
};

struct SpotLight {
  bool enabled;
  vec3 position;
  vec3 direction;  // the spot's axis D, world space
  vec3 diffuse;
  vec3 specular;
  vec3 attenuation;
  float cosCutoff;  // cos ε
  float exponent;   // n
};

uniform mat4 view;

uniform PointLight pointLights[MAX_POINT_LIGHTS];
uniform DirectionalLight directionalLights[MAX_DIRECTIONAL_LIGHTS];
uniform SpotLight spotLights[MAX_SPOT_LIGHTS];
#if FIXED_LIGHT_COUNTS
// The viewer compiles the scene's light counts in: the light loop then unrolls and every light's
// uniforms are read at constant indices, about twice as fast per pixel on llvmpipe, for a longer
// first compile (which is why one-frame `render` keeps the counts as uniforms).
const int pointLightCount = POINT_LIGHT_COUNT;
const int directionalLightCount = DIRECTIONAL_LIGHT_COUNT;
const int spotLightCount = SPOT_LIGHT_COUNT;
// Bit i: the i-th light of the type has a specular term (Is ≠ 0, Ks ≠ 0). For the others the
// R·V and pow are compiled out (Is·Ks·spec is 0 for them): llvmpipe would run them otherwise.
bool hasSpecular(int mask, int i) { return ((mask >> i) & 1) != 0; }
#else
uniform int pointLightCount;
uniform int directionalLightCount;
uniform int spotLightCount;
#endif

uniform vec3 ambient;        // I_a
uniform vec3 Ks;             // specular reflectance
uniform float shininess;     // α
uniform vec4 baseColorFactor;
uniform vec3 emissiveFactor;
uniform sampler2D colorTex;     // K_d texture (white when the mesh has none)
uniform sampler2D emissiveTex;  // K_e texture (white; the factor is black when there is none)
uniform bool doubleSided;       // glTF material: a back face is lit as seen, normal turned round

// Which terms are summed (the viewer toggles them).
uniform bool useAmbient;
uniform bool useDiffuse;
uniform bool useSpecular;
uniform bool useEmissive;

// Which equations: the corrected model, or the report's code as written (docs/lighting.md,
// "The report's code as written"). REPORT_EXACT is prepended as 0 or 1; being a
// constant, the branch not taken is compiled out.
const bool CORRECTED = (REPORT_EXACT == 0);

// f_att = 1 / (c0 + c1·d + c2·d²)
float attenuation(vec3 C, float d) {
  return 1.0 / (C.x + C.y * d + C.z * d * d);
}

// s = ((cosθ − cos ε) / (1 − cos ε))^n inside the cone, 0 outside; cosθ = D·(−L)
float spotFalloff(float cosTheta, float cosCutoff, float n) {
  if (!(cosTheta > cosCutoff)) return 0.0;
  return pow((cosTheta - cosCutoff) / (1.0 - cosCutoff), n);
}

// What one light brings to the sum: its direction L, its weight f_att · s, and its intensities.
// Each light type only differs in how it finds these; the Phong terms are shared (phongTerm).
struct Incidence {
  vec3 L;          // unit, fragment → light
  float weight;    // f_att · s; 0 for a disabled light
  vec3 Il;         // diffuse intensity
  vec3 Is;         // specular intensity
  bool lambert;    // false: the report's spot, which adds Il·Kd without N·L
};

vec3 eyePoint(vec3 p) { return vec3(view * vec4(p, 1.0)); }
vec3 eyeDirection(vec3 d) { return vec3(view * vec4(d, 0.0)); }

Incidence fromPoint(PointLight light, vec3 P) {
  vec3 lightEye = eyePoint(light.position);
  // The report measures d from the eye (length(Pl)), not from the fragment.
  float d = CORRECTED ? length(lightEye - P) : length(lightEye);
  float weight = light.enabled ? attenuation(light.attenuation, d) : 0.0;
  return Incidence(normalize(lightEye - P), weight, light.diffuse, light.specular, true);
}

Incidence fromDirectional(DirectionalLight light) {
  vec3 L = normalize(-eyeDirection(light.direction));  // the light comes from −direction
  // A light at infinity has no attenuation; the report's code multiplies by fatt3 anyway, with
  // its C = (1, 0.3, 0) and d the length of the vector it wrote the light as.
  float fatt = CORRECTED ? 1.0 : attenuation(vec3(1.0, 0.3, 0.0), length(light.direction));
  return Incidence(L, light.enabled ? fatt : 0.0, light.diffuse, light.specular, true);
}

Incidence fromSpot(SpotLight light, vec3 P) {
  vec3 lightEye = eyePoint(light.position);
  vec3 L = normalize(lightEye - P);
  if (!CORRECTED) {
    // The report: D = normalize(view · (Pl4, 1)), then lp·Il4·Kd with no N·L, no attenuation.
    float lp = spotFalloff(dot(normalize(lightEye), -L), light.cosCutoff, light.exponent);
    return Incidence(L, light.enabled ? lp : 0.0, light.diffuse, vec3(0.0), false);
  }
  vec3 D = normalize(eyeDirection(light.direction));
  float s = spotFalloff(dot(D, -L), light.cosCutoff, light.exponent);
  float fatt = attenuation(light.attenuation, length(lightEye - P));
  return Incidence(L, light.enabled ? fatt * s : 0.0, light.diffuse, light.specular, true);
}

// Light i of all lights, point lights first, then directional, then spot.
Incidence incidence(int i, vec3 P) {
  if (i < pointLightCount) return fromPoint(pointLights[i], P);
  i -= pointLightCount;
  if (i < directionalLightCount) return fromDirectional(directionalLights[i]);
  return fromSpot(spotLights[i - directionalLightCount], P);
}

// Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α, R = reflect(−L, N), Phong (not Blinn); no specular
// where N·L <= 0. The report's code leaves N·L unclamped: a light behind the surface subtracts.
// `specular` false: a light whose Is·Ks is 0, known when the program was built.
vec3 phongTerm(Incidence light, vec3 N, vec3 V, vec3 Kd, bool specular) {
  float NdotL = dot(N, light.L);
  float diffuseCos = !light.lambert ? 1.0 : (CORRECTED ? max(NdotL, 0.0) : NdotL);
  vec3 color = useDiffuse ? light.Il * Kd * diffuseCos : vec3(0.0);
  if (specular && useSpecular && NdotL > 0.0) {
    vec3 R = reflect(-light.L, N);
    color += light.Is * Ks * pow(max(dot(R, V), 0.0), shininess);
  }
  return color;
}

// f_att · s · (the Phong terms) of one light.
vec3 contribution(Incidence light, vec3 N, vec3 V, vec3 Kd, bool specular) {
  return light.weight > 0.0 ? light.weight * phongTerm(light, N, V, Kd, specular) : vec3(0.0);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;  // Ia·Ka with Ka = Kd
  if (useEmissive) color += Ke;
#if FIXED_LIGHT_COUNTS
  // Constant bounds: each loop unrolls, each light is read at a constant index.
  for (int i = 0; i < POINT_LIGHT_COUNT; ++i) {
    color += contribution(fromPoint(pointLights[i], P), N, V, Kd,
                          hasSpecular(POINT_SPECULAR_MASK, i));
  }
  for (int i = 0; i < DIRECTIONAL_LIGHT_COUNT; ++i) {
    color += contribution(fromDirectional(directionalLights[i]), N, V, Kd,
                          hasSpecular(DIRECTIONAL_SPECULAR_MASK, i));
  }
  for (int i = 0; i < SPOT_LIGHT_COUNT; ++i) {
    color += contribution(fromSpot(spotLights[i], P), N, V, Kd,
                          hasSpecular(SPOT_SPECULAR_MASK, i));
  }
#else
  // One loop, one copy of the Phong terms: llvmpipe's JIT time grows with every inlined copy.
  int lightCount = pointLightCount + directionalLightCount + spotLightCount;
  for (int i = 0; i < lightCount; ++i) color += contribution(incidence(i, P), N, V, Kd, true);
#endif
  return clamp(color, 0.0, 1.0);
}

void main() {
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
