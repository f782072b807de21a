// WRONG (one mistake): the normal is used as interpolated. main() passes vNormalEye straight to
// shade() without normalize(); between the vertices it is shorter than 1, so N·L and the
// highlight are slightly too dark across each triangle.
// Style: correct_inline's layout, Spanish comments; only main() differs.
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

// Suma de Phong en espacio del ojo
vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  vec3 V = normalize(-P);
  for (int i = 0; i < lightCount; i++) {
    if (!lights[i].enabled) continue;  // luz apagada
    vec4 pl = view * vec4(lights[i].position.xyz, lights[i].position.w);
    vec3 toLight = pl.xyz - P * pl.w;
    vec3 L = normalize(toLight);
    float d = length(toLight) * pl.w;  // 0 para la direccional
    vec3 C = lights[i].attenuation;
    float fatt = 1.0 / (C.x + C.y * d + C.z * d * d);
    float s = 1.0;
    if (lights[i].spot) {
      float cosTheta = dot(normalize(mat3(view) * lights[i].direction), -L);
      s = (cosTheta > lights[i].cosCutoff)
              ? pow((cosTheta - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff),
                    lights[i].exponent)
              : 0.0;
    }
    float NL = dot(N, L);
    vec3 dif = useDiffuse ? lights[i].diffuse * Kd * max(NL, 0.0) : vec3(0.0);
    vec3 esp = vec3(0.0);
    if (useSpecular && NL > 0.0)
      esp = lights[i].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    if (fatt * s > 0.0) I += fatt * s * (dif + esp);
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = vNormalEye;  // ya viene normalizada del vertex shader
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
