// MAL (un error): no se mira useAmbient. El término ambiente Ia·Kd se suma siempre, así que los
// casos que lo apagan (directional_only, point_only, specular_only, spot_only...) salen con la
// luz ambiente de fondo si la escena tiene una.
// Estilo: funciones auxiliares por tipo de luz, comentarios en castellano, `type` leído.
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

// difuso + especular de una luz con dirección L (unitaria, hacia la luz)
vec3 terminos(vec3 N, vec3 L, vec3 V, vec3 Il, vec3 Is, vec3 Kd) {
  float ndotl = dot(N, L);
  vec3 r = vec3(0.0);
  if (useDiffuse) r += Il * Kd * max(ndotl, 0.0);
  if (useSpecular && ndotl > 0.0) r += Is * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
  return r;
}

float atenuacion(vec3 C, float d) { return 1.0 / (C.x + C.y * d + C.z * d * d); }

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = ambient * Kd;  // ambiente
  if (useEmissive) color += Ke;
  for (int i = 0; i < lightCount; i++) {
    if (!lights[i].enabled) continue;
    if (lights[i].type == 1) {  // direccional
      vec3 L = normalize(mat3(view) * (-lights[i].direction));
      color += terminos(N, L, V, lights[i].diffuse, lights[i].specular, Kd);
      continue;
    }
    vec3 Pl = vec3(view * vec4(lights[i].position.xyz, 1.0));
    vec3 L = normalize(Pl - P);
    float f = atenuacion(lights[i].attenuation, distance(Pl, P));
    if (lights[i].type == 2) {  // foco
      float cosTheta = dot(normalize(mat3(view) * lights[i].direction), -L);
      if (cosTheta <= lights[i].cosCutoff) continue;
      f *= pow((cosTheta - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff), lights[i].exponent);
    }
    color += f * terminos(N, L, V, lights[i].diffuse, lights[i].specular, Kd);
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
