// CORRECT, lit in world space: the student brings P and N back to world space (view is a rigid
// transform: its inverse's rotation is the transpose) and takes the eye's position from
// inverse(view), so the lights are used as the scene gives them. The same sum, in another
// frame: it must get full marks within the grader's tolerance.
in vec3 vPositionEye;
in vec3 vNormalEye;
in vec2 vTexcoord;
out vec4 fragColor;

struct Light {
  bool enabled;
  int type;
  vec4 position;
  vec3 direction;
  vec3 diffuse;
  vec3 specular;
  vec3 attenuation;
  float cosCutoff;
  float exponent;
};

uniform mat4 view;
uniform Light lights[MAX_LIGHTS];
uniform int lightCount;
uniform vec3 ambient;
uniform vec3 Ks;
uniform float shininess;
uniform vec4 baseColorFactor;
uniform vec3 emissiveFactor;
uniform sampler2D colorTex;
uniform sampler2D emissiveTex;
uniform bool doubleSided;
uniform bool useAmbient, useDiffuse, useSpecular, useEmissive;

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  mat4 toWorld = inverse(view);
  vec3 Pw = (toWorld * vec4(P, 1.0)).xyz;
  vec3 Nw = normalize(mat3(toWorld) * N);
  vec3 eye = toWorld[3].xyz;
  vec3 V = normalize(eye - Pw);
  vec3 I = vec3(0.0);
  if (useAmbient) I += ambient * Kd;
  if (useEmissive) I += Ke;
  for (int i = 0; i < lightCount; ++i) {
    Light l = lights[i];
    if (!l.enabled) continue;
    vec3 L;
    float k = 1.0;
    if (l.type == 1) {
      L = normalize(-l.direction);
    } else {
      vec3 v = l.position.xyz - Pw;
      float d = length(v);
      L = v / d;
      k = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
      if (l.type == 2) {
        float cosTheta = dot(normalize(l.direction), -L);
        k = cosTheta > l.cosCutoff
                ? k * pow((cosTheta - l.cosCutoff) / (1.0 - l.cosCutoff), l.exponent)
                : 0.0;
      }
    }
    if (k <= 0.0) continue;
    float NdotL = dot(Nw, L);
    vec3 c = vec3(0.0);
    if (useDiffuse) c += l.diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0)
      c += l.specular * Ks * pow(max(dot(reflect(-L, Nw), V), 0.0), shininess);
    I += k * c;
  }
  return clamp(I, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  fragColor = vec4(shade(vPositionEye, N, Kd, Ke), 1.0);
}
