// MAL (un error): solo las luces puntuales tienen término especular. El alumno suma el brillo
// Is·Ks·max(R·V, 0)^α dentro del caso "puntual" y se olvida de él en las direccionales y los focos,
// que quedan solo con el difuso.
// Estilo: una sola función, comentarios en castellano, el tipo leído de position.w y de `spot`.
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

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);  // hacia el ojo
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;
  if (useEmissive) color += Ke;

  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;

    if (lights[i].position.w == 0.0) {
      // luz direccional: sin atenuación
      vec3 L = normalize(mat3(view) * lights[i].position.xyz);
      if (useDiffuse) color += lights[i].diffuse * Kd * max(dot(N, L), 0.0);
    } else if (lights[i].spot) {
      // foco
      vec3 Pl = vec3(view * vec4(lights[i].position.xyz, 1.0));
      vec3 L = normalize(Pl - P);
      float d = length(Pl - P);
      vec3 C = lights[i].attenuation;
      float fatt = 1.0 / (C.x + C.y * d + C.z * d * d);
      vec3 D = normalize(mat3(view) * lights[i].direction);
      float cosTheta = dot(D, -L);
      if (cosTheta > lights[i].cosCutoff) {
        float s = pow((cosTheta - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff),
                      lights[i].exponent);
        if (useDiffuse) color += fatt * s * lights[i].diffuse * Kd * max(dot(N, L), 0.0);
      }
    } else {
      // luz puntual: difuso y especular
      vec3 Pl = vec3(view * vec4(lights[i].position.xyz, 1.0));
      vec3 L = normalize(Pl - P);
      float d = length(Pl - P);
      vec3 C = lights[i].attenuation;
      float fatt = 1.0 / (C.x + C.y * d + C.z * d * d);
      float NdotL = dot(N, L);
      vec3 luz = vec3(0.0);
      if (useDiffuse) luz += lights[i].diffuse * Kd * max(NdotL, 0.0);
      if (useSpecular && NdotL > 0.0) {
        vec3 R = reflect(-L, N);
        luz += lights[i].specular * Ks * pow(max(dot(R, V), 0.0), shininess);
      }
      color += fatt * luz;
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
