// contract.glsl: what phong-demo gives your shade(). It is compiled before your file: declare
// none of it again. Everything is in eye space (the eye at the origin), docs/lighting.md.
//
// Your file defines one function (and any helpers it calls):
//
//   vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke)
//
//   P   the surface point, eye space: the view vector is V = normalize(-P)
//   N   the unit normal at P, eye space (turned to the eye on a double-sided back face)
//   Kd  the diffuse reflectance, the texture's colour (the ambient one too: Ka = Kd)
//   Ke  the light the surface emits
//
// and returns the colour I, clamped to [0, 1].

// One light of the scene, in world space as the scene file writes it.
struct Light {
  bool enabled;      // false: the light adds nothing
  int type;          // POINT_LIGHT, DIRECTIONAL_LIGHT or SPOT_LIGHT
  vec4 position;     // P_l with w = 1; a directional light: the way towards it, with w = 0
  vec3 direction;    // a spot's axis D, the way its light travels
  vec3 diffuse;      // I_l, the diffuse intensity
  vec3 specular;     // I_s, the specular intensity
  vec3 attenuation;  // C = (c0, c1, c2) of f_att = 1 / (c0 + c1·d + c2·d²)
  bool spot;         // type == SPOT_LIGHT
  float cosCutoff;   // cos ε: the spot lights only where D·(−L) > cos ε
  float exponent;    // n, the spot's falloff exponent
};

const int POINT_LIGHT = 0;  // Light.type
const int DIRECTIONAL_LIGHT = 1;
const int SPOT_LIGHT = 2;

uniform mat4 view;                 // world → eye space: view * light.position is P_l in eye space
uniform Light lights[MAX_LIGHTS];  // the lights: points first, then directional, then spots
uniform int lightCount;            // how many of lights[] the scene has
uniform vec3 ambient;              // I_a, the ambient intensity
uniform vec3 Ks;                   // the specular reflectance
uniform float shininess;           // α, the specular exponent
uniform bool useAmbient;           // which terms are summed: the viewer's keys turn them off
uniform bool useDiffuse;
uniform bool useSpecular;
uniform bool useEmissive;
