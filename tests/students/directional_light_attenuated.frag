// WRONG (one mistake): the directional light is attenuated. Copying the report's fatt3, the
// student divides the directional light by 1 + 0.3·d with d = |Pl3| (the length of the vector
// the light is written as), as if a light at infinity were at that distance. (Using the light's
// own C would have been harmless: a directional light's C is (1, 0, 0).)
// Style: one function per light type, as the report numbers them; `type` read.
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

vec3 phongTerms(Light l, vec3 N, vec3 L, vec3 V, vec3 Kd) {
  float NdotL = dot(N, L);
  vec3 c = vec3(0.0);
  if (useDiffuse) c += l.diffuse * Kd * max(NdotL, 0.0);
  if (useSpecular && NdotL > 0.0)
    c += l.specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  return c;
}

float fatt(vec3 C, float d) { return 1.0 / (C.x + C.y * d + C.z * d * d); }

vec3 light2(Light l, vec3 P, vec3 N, vec3 V, vec3 Kd) {  // point
  vec3 Pl2 = vec3(view * vec4(l.position.xyz, 1.0));
  return fatt(l.attenuation, distance(Pl2, P)) * phongTerms(l, N, normalize(Pl2 - P), V, Kd);
}

vec3 light3(Light l, vec3 N, vec3 V, vec3 Kd) {  // directional
  vec3 Pl3 = l.position.xyz;
  vec3 L = normalize(vec3(view * vec4(Pl3, 0.0)));
  float fatt3 = fatt(vec3(1.0, 0.3, 0.0), length(Pl3));
  return fatt3 * phongTerms(l, N, L, V, Kd);
}

vec3 light4(Light l, vec3 P, vec3 N, vec3 V, vec3 Kd) {  // spot
  vec3 Pl4 = vec3(view * vec4(l.position.xyz, 1.0));
  vec3 L = normalize(Pl4 - P);
  vec3 D = normalize(vec3(view * vec4(l.direction, 0.0)));
  float cosTheta = dot(D, -L);
  if (cosTheta <= l.cosCutoff) return vec3(0.0);
  float s = pow((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent);
  return fatt(l.attenuation, distance(Pl4, P)) * s * phongTerms(l, N, L, V, Kd);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    if (lights[i].type == 0) I += light2(lights[i], P, N, V, Kd);
    if (lights[i].type == 1) I += light3(lights[i], N, V, Kd);
    if (lights[i].type == 2) I += light4(lights[i], P, N, V, Kd);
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
