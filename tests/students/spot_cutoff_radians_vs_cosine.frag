// WRONG (one mistake): the cone is tested with angles and cosines mixed. The student takes
// cosCutoff for the cut-off angle ε in degrees (as the scene file writes cutoff_deg), converts it
// with radians() and takes its cosine again: cos(radians(0.97)) = 0.99986, a cone about 1° wide.
// Spots draw black (or a pin-point) where their light should be.
// Style: a spot helper with early returns, `type` read, Spanish variable names.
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

float foco(Light l, vec3 L) {
  vec3 eje = normalize((view * vec4(l.direction, 0.0)).xyz);
  float cosTheta = dot(eje, -L);
  float cosEps = cos(radians(l.cosCutoff));  // the cut-off angle, degrees to radians
  if (cosTheta < cosEps) return 0.0;
  return pow((cosTheta - cosEps) / (1.0 - cosEps), l.exponent);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;
  if (useEmissive) color += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    vec3 L;
    float peso = 1.0;
    if (lights[i].type == 1) {
      L = normalize((view * vec4(lights[i].position.xyz, 0.0)).xyz);
    } else {
      vec3 pos = (view * vec4(lights[i].position.xyz, 1.0)).xyz;
      float d = length(pos - P);
      L = (pos - P) / d;
      vec3 C = lights[i].attenuation;
      peso = 1.0 / (C.x + C.y * d + C.z * d * d);
      if (lights[i].type == 2) peso *= foco(lights[i], L);
    }
    if (peso <= 0.0) continue;
    float NL = dot(N, L);
    vec3 c = vec3(0.0);
    if (useDiffuse) c += lights[i].diffuse * Kd * max(NL, 0.0);
    if (useSpecular && NL > 0.0)
      c += lights[i].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    color += peso * c;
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
