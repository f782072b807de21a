// Fragment stage: shade() is the Phong sum of docs/lighting-model.md, in eye space.
//
//   I = Ia·Ka + Ke + Σ f_att · s · ( Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α ),  clamped to [0, 1]
//
// Lights arrive in world space, as the scene file writes them; the view matrix brings points in with
// w = 1 and directions with w = 0, as the course does. The C++ side prepends `#version 330 core`,
// `#define MAX_POINT_LIGHTS`, `MAX_DIRECTIONAL_LIGHTS`, `MAX_SPOT_LIGHTS` and `#line 1`.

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
uniform int pointLightCount;
uniform int directionalLightCount;
uniform int spotLightCount;

uniform vec3 ambient;        // I_a
uniform vec3 Ks;             // specular reflectance
uniform float shininess;     // α
uniform vec4 baseColorFactor;
uniform vec3 emissiveFactor;
uniform sampler2D colorTex;     // K_d texture (white when the mesh has none)
uniform sampler2D emissiveTex;  // K_e texture (white; the factor is black when there is none)

// Which terms are summed (the viewer toggles them) and which equations: 0 corrected, 1 the
// report's code as written (docs/lighting-model.md, "Where the report's code and its text disagree").
uniform bool useAmbient;
uniform bool useDiffuse;
uniform bool useSpecular;
uniform bool useEmissive;
uniform int lightingModel;

const int CORRECTED = 0;

// f_att = 1 / (c0 + c1·d + c2·d²)
float attenuation(vec3 C, float d) {
  return 1.0 / (C.x + C.y * d + C.z * d * d);
}

// s = ((cosθ − cos ε) / (1 − cos ε))^n inside the cone, 0 outside; cosθ = D·(−L)
float spotFalloff(float cosTheta, float cosCutoff, float n) {
  if (!(cosTheta > cosCutoff)) return 0.0;
  return pow((cosTheta - cosCutoff) / (1.0 - cosCutoff), n);
}

// Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α, R = reflect(−L, N), Phong (not Blinn).
// The report's code leaves N·L unclamped: a light behind the surface subtracts colour.
vec3 phongTerm(vec3 N, vec3 L, vec3 V, vec3 Il, vec3 Is, vec3 Kd) {
  float NdotL = dot(N, L);
  float diffuseCos = (lightingModel == CORRECTED) ? max(NdotL, 0.0) : NdotL;
  vec3 color = useDiffuse ? Il * Kd * diffuseCos : vec3(0.0);
  if (useSpecular && NdotL > 0.0) {
    vec3 R = reflect(-L, N);
    color += Is * Ks * pow(max(dot(R, V), 0.0), shininess);
  }
  return color;
}

vec3 eyePoint(vec3 p) { return vec3(view * vec4(p, 1.0)); }
vec3 eyeDirection(vec3 d) { return vec3(view * vec4(d, 0.0)); }

vec3 shadePoint(PointLight light, vec3 P, vec3 N, vec3 V, vec3 Kd) {
  vec3 lightEye = eyePoint(light.position);
  vec3 L = normalize(lightEye - P);
  // The report measures d from the eye (length(Pl)), not from the fragment.
  float d = (lightingModel == CORRECTED) ? length(lightEye - P) : length(lightEye);
  return attenuation(light.attenuation, d) * phongTerm(N, L, V, light.diffuse, light.specular, Kd);
}

vec3 shadeDirectional(DirectionalLight light, vec3 N, vec3 V, vec3 Kd) {
  vec3 L = normalize(-eyeDirection(light.direction));  // light comes from −direction
  // A light at infinity has no attenuation; the report's code multiplies by fatt3 anyway, with
  // its C = (1, 0.3, 0) and d the length of the vector it wrote the light as.
  float fatt = (lightingModel == CORRECTED)
                   ? 1.0
                   : attenuation(vec3(1.0, 0.3, 0.0), length(light.direction));
  return fatt * phongTerm(N, L, V, light.diffuse, light.specular, Kd);
}

vec3 shadeSpot(SpotLight light, vec3 P, vec3 N, vec3 V, vec3 Kd) {
  vec3 lightEye = eyePoint(light.position);
  vec3 L = normalize(lightEye - P);
  if (lightingModel != CORRECTED) {
    // The report: D = normalize(view · (Pl4, 1)), then lp·Il4·Kd with no N·L, no attenuation.
    float lp = spotFalloff(dot(normalize(lightEye), -L), light.cosCutoff, light.exponent);
    return useDiffuse ? lp * light.diffuse * Kd : vec3(0.0);
  }
  vec3 D = normalize(eyeDirection(light.direction));
  float s = spotFalloff(dot(D, -L), light.cosCutoff, light.exponent);
  float fatt = attenuation(light.attenuation, length(lightEye - P));
  return fatt * s * phongTerm(N, L, V, light.diffuse, light.specular, Kd);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;  // Ia·Ka with Ka = Kd
  if (useEmissive) color += Ke;
  for (int i = 0; i < pointLightCount; ++i) {
    if (pointLights[i].enabled) color += shadePoint(pointLights[i], P, N, V, Kd);
  }
  for (int i = 0; i < directionalLightCount; ++i) {
    if (directionalLights[i].enabled) color += shadeDirectional(directionalLights[i], N, V, Kd);
  }
  for (int i = 0; i < spotLightCount; ++i) {
    if (spotLights[i].enabled) color += shadeSpot(spotLights[i], P, N, V, Kd);
  }
  return clamp(color, 0.0, 1.0);
}

void main() {
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, normalize(vNormalEye), Kd, Ke), 1.0);
}
