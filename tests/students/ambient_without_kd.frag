// WRONG (one mistake): the ambient term is Ia alone, not Ia·Ka with Ka = Kd: the ambient light
// ignores the texture, a grey wash over the model.
// Style: one function, everything inline, homogeneous product, `spot` read.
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
  vec3 I = (useAmbient ? ambient : vec3(0.0)) + (useEmissive ? Ke : vec3(0.0));
  vec3 V = normalize(-P);
  for (int k = 0; k < lightCount; k++) {
    if (!lights[k].enabled) continue;
    vec4 p = view * vec4(lights[k].position.xyz, lights[k].position.w);
    vec3 d = p.xyz - P * p.w;
    vec3 L = normalize(d);
    vec3 C = lights[k].attenuation;
    float dist = length(d) * p.w;
    float f = 1.0 / (C[0] + C[1] * dist + C[2] * dist * dist);
    float s = 1.0;
    if (lights[k].spot) {
      float c = dot(normalize((view * vec4(lights[k].direction, 0.0)).xyz), -L);
      s = c > lights[k].cosCutoff
              ? pow((c - lights[k].cosCutoff) / (1.0 - lights[k].cosCutoff), lights[k].exponent)
              : 0.0;
    }
    float NL = dot(N, L);
    vec3 diffuse = useDiffuse ? lights[k].diffuse * Kd * max(NL, 0.0) : vec3(0.0);
    vec3 specular = vec3(0.0);
    if (useSpecular && NL > 0.0)
      specular = lights[k].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    I += f * s * (diffuse + specular);
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
