// CORRECT, the cone tested by angle: the student compares θ = acos(D·(−L)) with
// ε = acos(cos ε), both in radians, which is the same test as cosθ > cos ε; the falloff keeps
// the cosines; f_att in Horner's form; the type from position.w and `spot`. Full marks
// expected.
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

float spotWeight(Light l, vec3 L) {
  float cosTheta = dot(normalize(mat3(view) * l.direction), -L);
  float theta = acos(clamp(cosTheta, -1.0, 1.0));
  float epsilon = acos(l.cosCutoff);
  if (theta >= epsilon) return 0.0;
  return pow(max((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), 0.0), l.exponent);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 total = vec3(0.0);
  if (useAmbient) total += ambient * Kd;
  if (useEmissive) total += Ke;
  for (int i = 0; i < lightCount; ++i) {
    Light l = lights[i];
    if (!l.enabled) continue;
    vec4 Pe = view * vec4(l.position.xyz, l.position.w);
    vec3 toLight = Pe.xyz - Pe.w * P;
    vec3 L = normalize(toLight);
    float d = Pe.w * length(toLight);
    float w = 1.0 / (l.attenuation.x + (l.attenuation.y + l.attenuation.z * d) * d);
    if (l.spot) w *= spotWeight(l, L);
    if (w <= 0.0) continue;
    float NdotL = dot(N, L);
    if (useDiffuse) total += w * l.diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0)
      total += w * l.specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  }
  return clamp(total, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
