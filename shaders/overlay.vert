// The viewer's cached panel (src/viewer/overlay_cache.cpp): one rectangle, no vertex buffer.
// The C++ side prepends the same preamble as for phong.vert (`#version 330 core`, #defines
// this program does not use, `#line 1`), so that errors name this file's own lines.

uniform vec4 rectNdc;  // x0, y0, x1, y1 in normalised device coordinates

void main() {
  // Triangle strip corners 0..3: (x0, y0), (x1, y0), (x0, y1), (x1, y1).
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  gl_Position = vec4(mix(rectNdc.xy, rectNdc.zw, corner), 0.0, 1.0);
}
