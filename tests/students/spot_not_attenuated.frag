// WRONG (one mistake): a spot light is not attenuated. The point lights get
// f_att = 1/(c0 + c1·d + c2·d²), but the spot branch only multiplies by the cone's falloff s and
// forgets f_att, so a spot with C != (1, 0, 0) is too bright far from it.
// Style: a helper per piece, the type read from `type`, if/else per type.
in vec3 vPositionEye;
in vec3 vNormalEye;
in vec2 vTexcoord;
out vec4 fragColor;

struct Light {
  bool enabled;
  int type;  // 0 point, 1 directional, 2 spot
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

float attenuate(vec3 C, float d) { return 1.0 / (C.x + C.y * d + C.z * d * d); }

float cone(vec3 axisEye, vec3 L, float cosCut, float n) {
  float c = dot(normalize(axisEye), -L);
  if (c <= cosCut) return 0.0;
  return pow((c - cosCut) / (1.0 - cosCut), n);
}

vec3 phong(vec3 N, vec3 L, vec3 V, vec3 Il, vec3 Is, vec3 Kd) {
  float ndl = dot(N, L);
  vec3 c = vec3(0.0);
  if (useDiffuse) c += Il * Kd * max(ndl, 0.0);
  if (useSpecular && ndl > 0.0) c += Is * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  return c;
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 result = vec3(0.0);
  if (useAmbient) result += ambient * Kd;
  if (useEmissive) result += Ke;
  for (int i = 0; i < lightCount; i++) {
    if (!lights[i].enabled) continue;
    if (lights[i].type == 1) {
      // directional: position.xyz is the way towards the light
      vec3 L = normalize((view * vec4(lights[i].position.xyz, 0.0)).xyz);
      result += phong(N, L, V, lights[i].diffuse, lights[i].specular, Kd);
    } else {
      vec3 Pl = (view * vec4(lights[i].position.xyz, 1.0)).xyz;
      vec3 L = normalize(Pl - P);
      float w;
      if (lights[i].type == 2) {
        // spot: the cone
        w = cone(mat3(view) * lights[i].direction, L, lights[i].cosCutoff, lights[i].exponent);
      } else {
        w = attenuate(lights[i].attenuation, length(Pl - P));
      }
      if (w > 0.0) result += w * phong(N, L, V, lights[i].diffuse, lights[i].specular, Kd);
    }
  }
  return clamp(result, 0.0, 1.0);
}

void main() {
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
