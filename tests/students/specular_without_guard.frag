// WRONG (one mistake): no N·L > 0 guard on the specular term. The highlight is added wherever
// R·V > 0, also where the light is behind the surface, so a light straight behind a sphere puts
// a highlight on the side facing the eye.
// Style: terms in helpers, a struct-free loop with `break`; `type` read.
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

vec3 lambert(vec3 Il, vec3 Kd, vec3 N, vec3 L) { return Il * Kd * max(dot(N, L), 0.0); }

vec3 phongHighlight(vec3 Is, vec3 N, vec3 L, vec3 V) {
  vec3 R = reflect(-L, N);
  return Is * Ks * pow(max(dot(R, V), 0.0), shininess);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 c = vec3(0.0);
  if (useAmbient) c += ambient * Kd;
  if (useEmissive) c += Ke;
  for (int i = 0; i < MAX_LIGHTS; ++i) {
    if (i == lightCount) break;
    if (!lights[i].enabled) continue;
    vec3 L;
    float k = 1.0;
    if (lights[i].type == 1) {
      L = normalize(vec3(view * vec4(lights[i].position.xyz, 0.0)));
    } else {
      vec3 Pl = vec3(view * vec4(lights[i].position.xyz, 1.0));
      float d = length(Pl - P);
      L = (Pl - P) / d;
      vec3 C = lights[i].attenuation;
      k = 1.0 / (C.x + C.y * d + C.z * d * d);
      if (lights[i].type == 2) {
        float ct = dot(normalize(vec3(view * vec4(lights[i].direction, 0.0))), -L);
        k *= ct > lights[i].cosCutoff
                 ? pow((ct - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff), lights[i].exponent)
                 : 0.0;
      }
    }
    if (k <= 0.0) continue;
    vec3 t = vec3(0.0);
    if (useDiffuse) t += lambert(lights[i].diffuse, Kd, N, L);
    if (useSpecular) t += phongHighlight(lights[i].specular, N, L, V);
    c += k * t;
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
