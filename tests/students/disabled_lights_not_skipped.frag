// WRONG (one mistake): disabled lights are not skipped. The struct declares `enabled` but the
// loop never reads it, so a light switched off in the scene still shines.
// Style: one function, the homogeneous product, `spot` read; terms summed per light.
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
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;
  if (useEmissive) color += Ke;
  vec3 V = normalize(-P);
  for (int i = 0; i < lightCount; ++i) {
    Light li = lights[i];
    vec4 q = view * li.position;
    vec3 toLight = q.xyz - q.w * P;
    vec3 L = normalize(toLight);
    float d = q.w * length(toLight);
    float att = 1.0 / (li.attenuation.x + li.attenuation.y * d + li.attenuation.z * d * d);
    float spotFactor = 1.0;
    if (li.spot) {
      vec3 D = normalize(vec3(view * vec4(li.direction, 0.0)));
      float cosTheta = dot(D, -L);
      spotFactor = cosTheta > li.cosCutoff
                       ? pow((cosTheta - li.cosCutoff) / (1.0 - li.cosCutoff), li.exponent)
                       : 0.0;
    }
    float NdotL = dot(N, L);
    vec3 lit = vec3(0.0);
    if (useDiffuse) lit += li.diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0)
      lit += li.specular * Ks * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    if (att * spotFactor > 0.0) color += att * spotFactor * lit;
  }
  return clamp(color, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
