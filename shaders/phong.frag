// Fragment stage: shade() is the Phong sum of docs/lighting.md, in eye space.
//
//   I = Ia·Ka + Ke + Σ f_att · s · ( Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α ),  clamped to [0, 1]
//
// This file is an exercise file: shade() and its helpers. What they read (the Light array,
// view, ambient, Ks, shininess, the term switches) is contract.glsl's, compiled before it; the
// fragment's inputs, textures and main() are the harness's (harness/main.frag), after it.
// Lights arrive in world space, in one array: point lights, then directional, then spots. Each
// says its type once, in `type`. Its position is also homogeneous, as the course writes it:
// w = 1 for a point or a spot, w = 0 for a directional light, whose xyz is then the way towards
// the light.
//
// The C++ side prepends `#version 330 core`, `#define MAX_LIGHTS`, `REPORT_EXACT` (0 or 1),
// `LIGHTING_MODEL`, then contract.glsl and harness/lights.glsl. The viewer, which draws one
// scene many times, also compiles the scene in: `LIGHT_COUNT`, and the bit masks `SPOT_LIGHTS`
// and `DIRECTIONAL_LIGHTS` (light i is a spot, a directional light), `SPECULAR_LIGHTS` (light i
// has Is·Ks ≠ 0) and `ENABLED_LIGHTS` (light i is on: one that is off adds nothing, and costs
// nothing), which this file reads below. The loop then unrolls, each light is read at a
// constant index, and what is constant for a light (its type, a zero specular term) is compiled
// out: about twice as fast per pixel on llvmpipe. Without them (one-frame `render`) one program
// serves every scene.
//
// Gouraud (LIGHTING_MODEL 4) sums at the vertices: this file's functions are then compiled into
// the vertex stage too, before phong.vert, with GOURAUD_VERTEX_STAGE defined (gouraudVertex).

#ifdef SPOT_LIGHTS
bool isSpot(int i) { return ((SPOT_LIGHTS >> i) & 1) != 0; }
bool isDirectional(int i) { return ((DIRECTIONAL_LIGHTS >> i) & 1) != 0; }
#else
bool isSpot(int i) { return lights[i].type == SPOT_LIGHT; }
bool isDirectional(int i) { return lights[i].type == DIRECTIONAL_LIGHT; }
#endif
#ifndef SPECULAR_LIGHTS
#define SPECULAR_LIGHTS -1  // every light: the mask is only a shortcut
#endif
bool hasSpecular(int i) { return ((SPECULAR_LIGHTS >> i) & 1) != 0; }
#ifndef ENABLED_LIGHTS
#define ENABLED_LIGHTS -1  // the viewer's: a light that is off adds 0 and is compiled out
#endif
bool mayBeOn(int i) { return ((ENABLED_LIGHTS >> i) & 1) != 0; }

// Which equations: the corrected model, or the report's code as written (docs/lighting.md,
// "The report's code as written"). REPORT_EXACT is prepended as 0 or 1; being a
// constant, the branch not taken is compiled out.
const bool CORRECTED = (REPORT_EXACT == 0);
// The other models of the ladder (docs/lighting.md), LIGHTING_MODEL prepended as 0 corrected,
// 1 report-exact, 2 Blinn-Phong, 3 flat, 4 Gouraud. A shader without these lines draws them as corrected.
#ifndef LIGHTING_MODEL
#define LIGHTING_MODEL 0
#endif
const bool BLINN_PHONG = (LIGHTING_MODEL == 2);  // the lobe max(N·H, 0)^α, H = normalize(L + V)

// f_att = 1 / (c0 + c1·d + c2·d²)
float attenuation(vec3 C, float d) {
  return 1.0 / (C.x + C.y * d + C.z * d * d);
}

// s = ((cosθ − cos ε) / (1 − cos ε))^n inside the cone, 0 outside; cosθ = D·(−L)
float spotFalloff(float cosTheta, float cosCutoff, float n) {
  if (!(cosTheta > cosCutoff)) return 0.0;
  return pow((cosTheta - cosCutoff) / (1.0 - cosCutoff), n);
}

// What one light brings to the sum: its direction L, its weight f_att · s, and its intensities.
// Each light type only differs in how it finds these; the Phong terms are shared (phongTerm).
struct Incidence {
  vec3 L;          // unit, fragment → light
  float weight;    // f_att · s; 0 for a disabled light
  vec3 Il;         // diffuse intensity
  vec3 Is;         // specular intensity
  bool lambert;    // false: the report's spot, which adds Il·Kd without N·L
  float fatt;      // f_att and s apart, as the false-colour maps show them (on or off)
  float s;
};

vec3 eyeDirection(vec3 d) { return vec3(view * vec4(d, 0.0)); }

// Light i as the corrected model sees it: L from the fragment towards the light, the distance d
// for f_att (a directional light has none: f_att = 1), and for a spot, s.
Incidence corrected(int i, vec3 P) {
  Light light = lights[i];
  // w from the type, a constant where the type is compiled in: the product by w then folds away.
  vec4 lightEye = view * vec4(light.position.xyz, isDirectional(i) ? 0.0 : 1.0);
  vec3 toLight = lightEye.xyz - P * lightEye.w;  // w = 0: already the way towards the light
  vec3 L = normalize(toLight);
  float fatt = isDirectional(i) ? 1.0 : attenuation(light.attenuation, distance(lightEye.xyz, P));
  float s = 1.0;
  if (isSpot(i)) {
    s = spotFalloff(dot(normalize(eyeDirection(light.direction)), -L), light.cosCutoff,
                    light.exponent);
  }
  float weight = fatt * s;
  return Incidence(L, light.enabled ? weight : 0.0, light.diffuse, light.specular, true, fatt, s);
}

// Light i as the report's code computes it (docs/lighting.md, "The report's code as written").
Incidence reportExact(int i, vec3 P) {
  Light light = lights[i];
  vec4 lightEye = view * light.position;
  if (isDirectional(i)) {
    // A light at infinity, attenuated anyway: fatt3 with its C = (1, 0.3, 0) and d the length
    // of the vector it wrote the light as.
    float fatt = attenuation(vec3(1.0, 0.3, 0.0), length(light.position.xyz));
    return Incidence(normalize(lightEye.xyz), light.enabled ? fatt : 0.0, light.diffuse,
                     light.specular, true, fatt, 1.0);
  }
  vec3 L = normalize(lightEye.xyz - P);
  if (isSpot(i)) {
    // D = normalize(view · (Pl4, 1)), then lp·Il4·Kd with no N·L, no attenuation, no specular.
    float lp = spotFalloff(dot(normalize(lightEye.xyz), -L), light.cosCutoff, light.exponent);
    return Incidence(L, light.enabled ? lp : 0.0, light.diffuse, vec3(0.0), false, 1.0, lp);
  }
  // d measured from the eye (length(Pl)), not from the fragment.
  float weight = attenuation(light.attenuation, length(lightEye.xyz));
  return Incidence(L, light.enabled ? weight : 0.0, light.diffuse, light.specular, true, weight,
                   1.0);
}

Incidence incidence(int i, vec3 P) { return CORRECTED ? corrected(i, P) : reportExact(i, P); }

// Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α, R = reflect(−L, N), Phong (not Blinn); no specular
// where N·L <= 0. The report's code leaves N·L unclamped: a light behind the surface subtracts.
// `specular` false: a light whose Is·Ks is 0, known when the program was built.
vec3 phongTerm(Incidence light, vec3 N, vec3 V, vec3 Kd, bool specular) {
  float NdotL = dot(N, light.L);
  float diffuseCos = !light.lambert ? 1.0 : (CORRECTED ? max(NdotL, 0.0) : NdotL);
  vec3 color = useDiffuse ? light.Il * Kd * diffuseCos : vec3(0.0);
  if (BLINN_PHONG) {
    // Blinn-Phong's lobe, around N: max(N·H, 0)^α with H = normalize(L + V), where N·L > 0.
    if (specular && useSpecular && NdotL > 0.0)
      color += light.Is * Ks * pow(max(dot(N, normalize(light.L + V)), 0.0), shininess);
    return color;
  }
  if (specular && useSpecular && NdotL > 0.0) {
    vec3 R = reflect(-light.L, N);
    color += light.Is * Ks * pow(max(dot(R, V), 0.0), shininess);
  }
  return color;
}

// f_att · s · (the Phong terms) of one light.
vec3 contribution(Incidence light, vec3 N, vec3 V, vec3 Kd, bool specular) {
  return light.weight > 0.0 ? light.weight * phongTerm(light, N, V, Kd, specular) : vec3(0.0);
}

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {
  vec3 V = normalize(-P);
  vec3 color = vec3(0.0);
  if (useAmbient) color += ambient * Kd;  // Ia·Ka with Ka = Kd
  if (useEmissive) color += Ke;
  // One loop, one copy of the Phong terms (llvmpipe's JIT time grows with every inlined copy).
  for (int i = 0; i < LIGHT_COUNT; ++i) {
    if (mayBeOn(i)) color += contribution(incidence(i, P), N, V, Kd, hasSpecular(i));
  }
  return clamp(color, 0.0, 1.0);
}

#ifdef GOURAUD_VERTEX_STAGE
// Gouraud: the sum at a vertex (P, N of the vertex, eye space), split where the pixel's Kd goes:
// the light per unit Kd, Ia + Σ f_att·s·Il·max(N·L, 0), and the specular light,
// Σ f_att·s·Is·Ks·max(R·V, 0)^α. main() makes I = Ke + Kd·(the first) + (the second), each
// interpolated across the triangle, and clamps the pixel's sum (fixed-function OpenGL's separate
// specular colour, without its clamp at each vertex). The same functions as shade()'s: Kd = 1
// leaves the diffuse term alone, Kd = 0 and the specular flag the specular term alone.
void gouraudVertex(vec3 P, vec3 N, out vec3 diffuseLight, out vec3 specularLight) {
  vec3 V = normalize(-P);
  diffuseLight = useAmbient ? ambient : vec3(0.0);  // Ia·Ka, Ka = Kd applied per pixel
  specularLight = vec3(0.0);
  for (int i = 0; i < LIGHT_COUNT; ++i) {
    if (!mayBeOn(i)) continue;
    Incidence light = incidence(i, P);
    diffuseLight += contribution(light, N, V, vec3(1.0), false);
    specularLight += contribution(light, N, V, vec3(0.0), hasSpecular(i));
  }
}
#endif

#ifndef GOURAUD_VERTEX_STAGE  // the fragment stage's own: the maps
#ifdef SHOW_MAP
// False-colour maps (docs/inspector.md): one quantity of the sum instead of the colour, from the
// functions above. SHOW_MAP is 1 N·L, 2 f_att, 3 s, 4 max(R·V, 0) (0 where N·L <= 0), each of
// light mapLight, or 5 the normals as (N + 1) / 2; a value goes through the colour table the C++
// side makes from the CPU's (shading/false_colour.h), over mapRange.
uniform int mapLight;
uniform vec2 mapRange;
uniform sampler2D mapColours;

vec3 showMap(vec3 P, vec3 N) {
  if (SHOW_MAP == 5) return 0.5 * (N + 1.0);
  Incidence light = incidence(mapLight, P);
  float NdotL = dot(N, light.L);
  float value = NdotL;
  if (SHOW_MAP == 2) value = light.fatt;
  if (SHOW_MAP == 3) value = light.s;
  if (SHOW_MAP == 4) {
    value = light.lambert && NdotL > 0.0 ? max(dot(reflect(-light.L, N), normalize(-P)), 0.0)
                                         : 0.0;
  }
  float t = clamp((value - mapRange.x) / (mapRange.y - mapRange.x), 0.0, 1.0);
  float size = float(textureSize(mapColours, 0).x);
  return texture(mapColours, vec2((t * (size - 1.0) + 0.5) / size, 0.5)).rgb;
}
#endif

#endif  // GOURAUD_VERTEX_STAGE
