// WRONG (one mistake): L is not normalised. For the point lights and spots the student uses
// Pl − P at its length in N·L and in reflect(), so the diffuse term is |Pl − P| times too
// bright (saturated) and the highlight is misplaced. The directional light's L is unit anyway.
// Style: helpers taking the unnormalised vector; `type` read.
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
uniform bool useAmbient, useDiffuse, useSpecular, useEmissive;

vec3 reflectance(Light l, vec3 N, vec3 L, vec3 V, vec3 Kd) {
  float NdotL = dot(N, L);
  vec3 c = vec3(0.0);
  if (useDiffuse) c += l.diffuse * Kd * max(NdotL, 0.0);
  if (useSpecular && NdotL > 0.0)
    c += l.specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  return c;
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int i = 0; i < lightCount; ++i) {
    Light l = lights[i];
    if (!l.enabled) continue;
    if (l.type == 1) {
      I += reflectance(l, N, normalize(vec3(view * vec4(l.position.xyz, 0.0))), V, Kd);
      continue;
    }
    vec3 Pl = vec3(view * vec4(l.position.xyz, 1.0));
    vec3 L = Pl - P;  // towards the light
    float d = length(L);
    float k = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
    if (l.type == 2) {
      float cosTheta = dot(normalize(vec3(view * vec4(l.direction, 0.0))), -L / d);
      if (cosTheta <= l.cosCutoff) continue;
      k *= pow((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent);
    }
    I += k * reflectance(l, N, L, V, Kd);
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
