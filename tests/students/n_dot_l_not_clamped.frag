// MAL (un error): N·L sin recortar. El difuso es Il·Kd·(N·L) sin max(…, 0): una luz detrás de la
// superficie resta color (y el resultado se recorta a 0 al final, así que las otras luces se
// apagan ahí). El especular sí está protegido por N·L > 0.
// Estilo: auxiliares, comentarios en castellano, el tipo por position.w y `spot`.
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

// dirección hacia la luz y factor f_att·s
vec4 direccionYPeso(Light l, vec3 P) {
  if (l.position.w == 0.0) return vec4(normalize(mat3(view) * l.position.xyz), 1.0);
  vec3 Pl = vec3(view * vec4(l.position.xyz, 1.0));
  vec3 L = normalize(Pl - P);
  float d = distance(Pl, P);
  float f = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
  if (l.spot) {
    float c = dot(normalize(mat3(view) * l.direction), -L);
    f = c > l.cosCutoff ? f * pow((c - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent) : 0.0;
  }
  return vec4(L, f);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int i = 0; i < lightCount; i++) {
    if (!lights[i].enabled) continue;
    vec4 lw = direccionYPeso(lights[i], P);
    vec3 L = lw.xyz;
    float peso = lw.w;
    if (peso <= 0.0) continue;
    float NdotL = dot(N, L);
    vec3 difusa = useDiffuse ? lights[i].diffuse * Kd * NdotL : vec3(0.0);
    vec3 especular = vec3(0.0);
    if (useSpecular && NdotL > 0.0)
      especular = lights[i].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    I += peso * (difusa + especular);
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
