// WRONG (one mistake): the distance d for f_att is measured from the eye, d = length(Pl) in eye
// space (the report's first slip), not from the fragment, d = |Pl − P|. The attenuation comes
// out uniform over the surface.
// Style: one function, the homogeneous product, `spot` read; short names.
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
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  vec3 V = normalize(-P);
  for (int i = 0; i < lightCount; i++) {
    if (!lights[i].enabled) continue;
    vec4 q = view * lights[i].position;
    vec3 L = normalize(q.xyz - P * q.w);
    float d = length(q.xyz) * q.w;  // how far the light is
    vec3 C = lights[i].attenuation;
    float f = 1.0 / (C.x + C.y * d + C.z * d * d);
    if (lights[i].spot) {
      float ct = dot(normalize(mat3(view) * lights[i].direction), -L);
      f *= ct > lights[i].cosCutoff
               ? pow((ct - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff), lights[i].exponent)
               : 0.0;
    }
    if (f <= 0.0) continue;
    float nl = dot(N, L);
    vec3 t = useDiffuse ? lights[i].diffuse * Kd * max(nl, 0.0) : vec3(0.0);
    if (useSpecular && nl > 0.0)
      t += lights[i].specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    I += f * t;
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
