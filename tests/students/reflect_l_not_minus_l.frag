// WRONG (one mistake): R = reflect(L, N) instead of reflect(-L, N). GLSL's reflect(I, N) wants
// the incident vector, pointing at the surface; L points away from it, so R comes out mirrored
// (R = -(the right R)) and the highlight lands on the far side from where it belongs.
// Style: helpers, `type` read, a switch on the type.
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
uniform bool useAmbient;
uniform bool useDiffuse;
uniform bool useSpecular;
uniform bool useEmissive;

float fatt(vec3 c, float d) { return 1.0 / (c.x + c.y * d + c.z * d * d); }

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;
  if (useEmissive) color += Ke;
  for (int i = 0; i < lightCount; ++i) {
    if (!lights[i].enabled) continue;
    vec3 L;
    float w = 1.0;
    switch (lights[i].type) {
      case 1:
        L = normalize(mat3(view) * lights[i].position.xyz);
        break;
      case 2: {
        vec3 Pl = (view * vec4(lights[i].position.xyz, 1.0)).xyz;
        L = normalize(Pl - P);
        w = fatt(lights[i].attenuation, length(Pl - P));
        float c = dot(normalize(mat3(view) * lights[i].direction), -L);
        w *= c > lights[i].cosCutoff
                 ? pow((c - lights[i].cosCutoff) / (1.0 - lights[i].cosCutoff), lights[i].exponent)
                 : 0.0;
        break;
      }
      default: {
        vec3 Pl = (view * vec4(lights[i].position.xyz, 1.0)).xyz;
        L = normalize(Pl - P);
        w = fatt(lights[i].attenuation, length(Pl - P));
      }
    }
    if (w <= 0.0) continue;
    float NdotL = dot(N, L);
    vec3 c = vec3(0.0);
    if (useDiffuse) c += lights[i].diffuse * Kd * max(NdotL, 0.0);
    if (useSpecular && NdotL > 0.0) {
      vec3 R = reflect(L, N);
      c += lights[i].specular * Ks * pow(max(dot(R, V), 0.0), shininess);
    }
    color += w * c;
  }
  return clamp(color, 0.0, 1.0);
}

void main() {
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
  fragColor = vec4(shade(vPositionEye, N, texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb,
                         texture(emissiveTex, vTexcoord).rgb * emissiveFactor), 1.0);
}
