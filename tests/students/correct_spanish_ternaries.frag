// CORRECTO: una sola función, comentarios en castellano, el tipo de la luz leído como en el curso
// (position.w == 0 direccional, `spot` foco), cada término con un operador ternario y el bucle
// hasta MAX_LIGHTS con `break` en lightCount. Debe sacar la nota máxima.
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
  vec3 V = normalize(-P);  // hacia el observador
  vec3 color = (useAmbient ? ambient * Kd : vec3(0.0)) + (useEmissive ? Ke : vec3(0.0));
  for (int i = 0; i < MAX_LIGHTS; i++) {
    if (i >= lightCount) break;
    if (!lights[i].enabled) continue;  // luz apagada
    bool direccional = lights[i].position.w == 0.0;
    vec3 Pl = vec3(view * vec4(lights[i].position.xyz, 1.0));
    // dirección de la luz, del fragmento hacia la luz
    vec3 L = direccional ? normalize(mat3(view) * lights[i].position.xyz) : normalize(Pl - P);
    float d = direccional ? 0.0 : distance(Pl, P);
    vec3 C = lights[i].attenuation;
    float fatt = direccional ? 1.0 : 1.0 / (C.x + C.y * d + C.z * d * d);
    float s = 1.0;  // factor del foco
    if (lights[i].spot) {
      float cosTheta = dot(normalize(mat3(view) * lights[i].direction), -L);
      s = cosTheta > lights[i].cosCutoff
              ? pow((cosTheta - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff),
                    lights[i].exponent)
              : 0.0;
    }
    float peso = fatt * s;
    if (peso <= 0.0) continue;
    float NL = dot(N, L);
    vec3 difusa = useDiffuse ? lights[i].diffuse * Kd * max(NL, 0.0) : vec3(0.0);
    vec3 especular = (useSpecular && NL > 0.0)
                         ? lights[i].specular * Ks *
                               pow(max(dot(reflect(-L, N), V), 0.0), shininess)
                         : vec3(0.0);
    color += peso * (difusa + especular);
  }
  return clamp(color, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;  // cara trasera de un material de doble cara
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
