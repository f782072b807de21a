// WRONG (one mistake): the spot's cone never cuts off. The falloff is written
// s = pow(max(cosθ, 0), n), the fixed-function way, and there is no cosθ > cos ε test at all, so
// a spot lights the whole half-space in front of it, like a point light dimmed towards the side.
// Style: one function, ternaries, the homogeneous product for L, `spot` for the type.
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
  vec3 total = (useAmbient ? ambient * Kd : vec3(0.0)) + (useEmissive ? Ke : vec3(0.0));
  vec3 V = normalize(-P);
  for (int j = 0; j < lightCount; j++) {
    if (!lights[j].enabled) continue;
    vec4 lp = view * lights[j].position;
    vec3 toL = lp.xyz - P * lp.w;
    vec3 L = normalize(toL);
    float dist = lp.w * length(toL);
    vec3 C = lights[j].attenuation;
    float att = 1.0 / (C.x + C.y * dist + C.z * dist * dist);
    vec3 axis = normalize((view * vec4(lights[j].direction, 0.0)).xyz);
    float spotF = lights[j].spot ? pow(max(dot(axis, -L), 0.0), lights[j].exponent) : 1.0;
    float ndl = dot(N, L);
    vec3 dif = useDiffuse ? lights[j].diffuse * Kd * max(ndl, 0.0) : vec3(0.0);
    vec3 spe = (useSpecular && ndl > 0.0)
                   ? lights[j].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess)
                   : vec3(0.0);
    total += att * spotF * (dif + spe);
  }
  return clamp(total, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
