// WRONG (one mistake): the emissive term is multiplied by Kd (Ke·Kd), as if the glow were
// reflected light. An emissive texture on a dark base colour hardly glows.
// Style: helpers per light type, English comments, `type` read.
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

vec3 lightTerms(Light l, vec3 N, vec3 L, vec3 V, vec3 Kd) {
  float nDotL = dot(N, L);
  vec3 c = useDiffuse ? l.diffuse * Kd * max(nDotL, 0.0) : vec3(0.0);
  if (useSpecular && nDotL > 0.0)
    c += l.specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  return c;
}

float distanceAttenuation(Light l, float d) {
  return 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;
  if (useEmissive) color += Ke * Kd;  // emitted, in the surface's colour
  for (int i = 0; i < lightCount; ++i) {
    Light l = lights[i];
    if (!l.enabled) continue;
    if (l.type == 1) {
      color += lightTerms(l, N, normalize(mat3(view) * l.position.xyz), V, Kd);
    } else {
      vec3 Pl = (view * vec4(l.position.xyz, 1.0)).xyz;
      vec3 L = normalize(Pl - P);
      float k = distanceAttenuation(l, distance(Pl, P));
      if (l.type == 2) {
        float c = dot(normalize(mat3(view) * l.direction), -L);
        k *= c > l.cosCutoff ? pow((c - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent) : 0.0;
      }
      if (k > 0.0) color += k * lightTerms(l, N, L, V, Kd);
    }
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
