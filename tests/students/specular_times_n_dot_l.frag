// WRONG (one mistake): the specular term is multiplied by N·L, as if it were Lambertian too:
// Is·Ks·max(N·L, 0)·max(R·V, 0)^α. The student factored max(N·L, 0) out of both terms. The
// highlight is dimmer wherever the light is not straight above the surface.
// Style: one function, the light's terms factored; `spot` and position.w for the type.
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
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int k = 0; k < lightCount; k++) {
    if (!lights[k].enabled) continue;
    vec3 L;
    float f = 1.0;
    if (lights[k].position.w == 0.0) {
      L = normalize((view * vec4(lights[k].position.xyz, 0.0)).xyz);
    } else {
      vec3 Pl = (view * vec4(lights[k].position.xyz, 1.0)).xyz;
      float d = distance(Pl, P);
      L = normalize(Pl - P);
      vec3 C = lights[k].attenuation;
      f = 1.0 / (C.x + C.y * d + C.z * d * d);
      if (lights[k].spot) {
        float c = dot(normalize((view * vec4(lights[k].direction, 0.0)).xyz), -L);
        f *= c > lights[k].cosCutoff
                 ? pow((c - lights[k].cosCutoff) / (1.0 - lights[k].cosCutoff),
                       lights[k].exponent)
                 : 0.0;
      }
    }
    float lambert = max(dot(N, L), 0.0);
    if (lambert <= 0.0 || f <= 0.0) continue;
    vec3 d = useDiffuse ? lights[k].diffuse * Kd : vec3(0.0);
    vec3 s = useSpecular
                 ? lights[k].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess)
                 : vec3(0.0);
    I += f * lambert * (d + s);  // N·L on both terms
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
