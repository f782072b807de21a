// MAL (un error): las posiciones de las luces se usan en espacio del mundo, sin `view`, junto a
// P y N en espacio del ojo. L = normalize(Pl - P) mezcla dos espacios: la luz parece moverse
// con la cámara. (La dirección del foco y la de la luz direccional sí pasan por `view`.)
// Estilo: una sola función, comentarios en castellano, el tipo por position.w y `spot`.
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
uniform Light lights[MAX_LIGHTS];
uniform int lightCount;
uniform mat4 view;
uniform vec3 ambient, Ks, emissiveFactor;
uniform float shininess;
uniform vec4 baseColorFactor;
uniform sampler2D colorTex, emissiveTex;
uniform bool doubleSided, useAmbient, useDiffuse, useSpecular, useEmissive;

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;  // ambiente
  if (useEmissive) color += Ke;           // emisiva
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    vec3 L;
    float f = 1.0;
    if (lights[i].position.w == 0.0) {
      // direccional
      L = normalize(mat3(view) * lights[i].position.xyz);
    } else {
      // puntual o foco: la posición tal cual viene
      vec3 Pl = lights[i].position.xyz;
      L = normalize(Pl - P);
      float d = length(Pl - P);
      vec3 C = lights[i].attenuation;
      f = 1.0 / (C.x + C.y * d + C.z * d * d);
      if (lights[i].spot) {
        float cosTheta = dot(normalize(mat3(view) * lights[i].direction), -L);
        if (cosTheta <= lights[i].cosCutoff) continue;
        f *= pow((cosTheta - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff),
                 lights[i].exponent);
      }
    }
    float NdotL = dot(N, L);
    if (useDiffuse) color += f * lights[i].diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0)
      color += f * lights[i].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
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
