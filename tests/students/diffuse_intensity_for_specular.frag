// WRONG (one mistake): the light's diffuse intensity Il is used for the specular term too
// (Il·Ks·max(R·V, 0)^α where Is·Ks belongs). A light with Is = 0 (the report's coloured lights)
// then makes a coloured highlight, and the white light's highlight is grey (Il = 0.6).
// Style: helper functions returning a struct, `type` read as an int.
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
uniform bool useAmbient;
uniform bool useDiffuse;
uniform bool useSpecular;
uniform bool useEmissive;

struct Hit {
  vec3 L;
  float k;  // f_att * s
};

Hit lightAt(Light l, vec3 P) {
  Hit h;
  if (l.type == 1) {
    h.L = normalize((view * vec4(-l.direction, 0.0)).xyz);
    h.k = 1.0;
    return h;
  }
  vec3 Pl = (view * vec4(l.position.xyz, 1.0)).xyz;
  float d = length(Pl - P);
  h.L = (Pl - P) / d;
  h.k = 1.0 / dot(l.attenuation, vec3(1.0, d, d * d));
  if (l.type == 2) {
    float cosT = dot(normalize((view * vec4(l.direction, 0.0)).xyz), -h.L);
    h.k *= cosT > l.cosCutoff ? pow((cosT - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent) : 0.0;
  }
  return h;
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 out_ = vec3(0.0);
  if (useAmbient) out_ += ambient * Kd;
  if (useEmissive) out_ += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    Hit h = lightAt(lights[i], P);
    if (h.k <= 0.0) continue;
    float nl = dot(N, h.L);
    vec3 c = vec3(0.0);
    if (useDiffuse) c += lights[i].diffuse * Kd * max(nl, 0.0);
    if (useSpecular && nl > 0.0)
      c += lights[i].diffuse * Ks * pow(max(dot(reflect(-h.L, N), V), 0.0), shininess);
    out_ += h.k * c;
  }
  return clamp(out_, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
