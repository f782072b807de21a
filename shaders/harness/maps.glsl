// maps.glsl: the false-colour maps (docs/inspector.md), compiled after the exercise file when
// SHOW_MAP is defined: one quantity of the sum instead of the colour, taken from the file's own
// helpers (the solution's toLight, lightAttenuation and lightSpot), so that a map shows what
// the file computes, the report's slips too. SHOW_MAP is 1 N·L, 2 f_att, 3 s, 4 max(R·V, 0)
// (0 where N·L <= 0), each of light mapLight, or 5 the normals as (N + 1) / 2; a value goes
// through the colour table the C++ side makes from the CPU's (shading/false_colour.h), over
// mapRange.

uniform int mapLight;
uniform vec2 mapRange;
uniform sampler2D mapColours;

float mapValue(vec3 P, vec3 N) {
  Light light = lights[mapLight];
  vec3 L = toLight(light, P);
  if (SHOW_MAP == 2) return lightAttenuation(light, P);
  if (SHOW_MAP == 3) return lightSpot(light, L);
  if (SHOW_MAP == 4) return dot(N, L) > 0.0 ? max(dot(reflect(-L, N), normalize(-P)), 0.0) : 0.0;
  return dot(N, L);
}

vec3 showMap(vec3 P, vec3 N) {
  if (SHOW_MAP == 5) return 0.5 * (N + 1.0);
  float t = clamp((mapValue(P, N) - mapRange.x) / (mapRange.y - mapRange.x), 0.0, 1.0);
  float size = float(textureSize(mapColours, 0).x);
  return texture(mapColours, vec2((t * (size - 1.0) + 0.5) / size, 0.5)).rgb;
}
