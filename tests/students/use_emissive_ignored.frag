// WRONG (one mistake): useEmissive is ignored; Ke is always added. The emissive texture's glow
// stays in frames where the emissive term is switched off (where the model has one).
// Style: correct_helpers' shape (a helper per term), f_att written as a dot product.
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

float fAtt(vec3 C, float d) { return 1.0 / dot(C, vec3(1.0, d, d * d)); }

float spotS(Light l, vec3 L) {
  float c = dot(normalize(mat3(view) * l.direction), -L);
  if (c <= l.cosCutoff) return 0.0;
  return pow((c - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent);
}

vec3 diffuse(vec3 Il, vec3 Kd, float nl) { return Il * Kd * max(nl, 0.0); }

vec3 specular(vec3 Is, vec3 N, vec3 L, vec3 V, float nl) {
  if (nl <= 0.0) return vec3(0.0);
  return Is * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 acc = Ke;  // the emissive glow
  if (useAmbient) acc += ambient * Kd;
  for (int i = 0; i < lightCount; ++i) {
    Light l = lights[i];
    if (!l.enabled) continue;
    vec3 L;
    float w = 1.0;
    if (l.position.w == 0.0) {
      L = normalize(mat3(view) * l.position.xyz);
    } else {
      vec3 Pl = vec3(view * vec4(l.position.xyz, 1.0));
      L = normalize(Pl - P);
      w = fAtt(l.attenuation, length(Pl - P));
      if (l.spot) w *= spotS(l, L);
    }
    if (w <= 0.0) continue;
    float nl = dot(N, L);
    vec3 t = vec3(0.0);
    if (useDiffuse) t += diffuse(l.diffuse, Kd, nl);
    if (useSpecular) t += specular(l.specular, N, L, V, nl);
    acc += w * t;
  }
  return clamp(acc, 0.0, 1.0);
}

void main() {
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
