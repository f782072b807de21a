// WRONG (one mistake): the exponent α is doubled. The student read "the highlight is squared"
// somewhere and writes pow(max(R·V, 0), 2.0 * shininess): every highlight is too small.
// Style: one function with a while-free for loop and `break` at lightCount, MAX_LIGHTS bound.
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

uniform mat4 view;
uniform Light lights[MAX_LIGHTS];
uniform int lightCount;
uniform vec3 ambient, Ks;
uniform float shininess;
uniform vec4 baseColorFactor;
uniform vec3 emissiveFactor;
uniform sampler2D colorTex, emissiveTex;
uniform bool doubleSided;
uniform bool useAmbient, useDiffuse, useSpecular, useEmissive;

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 eye = normalize(-P);
  vec3 sum = vec3(0.0);
  if (useAmbient) sum += ambient * Kd;
  if (useEmissive) sum += Ke;
  for (int n = 0; n < MAX_LIGHTS; n++) {
    if (n >= lightCount) break;
    Light li = lights[n];
    if (!li.enabled) continue;
    vec3 L;
    float k = 1.0;
    if (li.position.w == 0.0) {
      L = normalize(vec3(view * vec4(li.position.xyz, 0.0)));
    } else {
      vec3 lpos = vec3(view * vec4(li.position.xyz, 1.0));
      vec3 v = lpos - P;
      float d = length(v);
      L = v / d;
      k = 1.0 / (li.attenuation[0] + li.attenuation[1] * d + li.attenuation[2] * d * d);
      if (li.spot) {
        float ct = dot(normalize(vec3(view * vec4(li.direction, 0.0))), -L);
        if (ct > li.cosCutoff)
          k *= pow((ct - li.cosCutoff) / (1.0 - li.cosCutoff), li.exponent);
        else
          k = 0.0;
      }
    }
    if (k <= 0.0) continue;
    float lambert = dot(N, L);
    if (useDiffuse) sum += k * li.diffuse * Kd * max(lambert, 0.0);
    if (useSpecular && lambert > 0.0) {
      float rv = max(dot(reflect(-L, N), eye), 0.0);
      sum += k * li.specular * Ks * pow(rv, 2.0 * shininess);
    }
  }
  return clamp(sum, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
