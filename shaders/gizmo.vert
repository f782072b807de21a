// The viewer's light gizmos: coloured world-space lines (src/viewer/gizmos.cpp).
// The C++ side prepends `#version 330 core`, the light-count #defines and `#line 1`, as for
// phong.vert.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColour;

uniform mat4 viewProjection;

out vec3 vColour;

void main() {
  vColour = aColour;
  gl_Position = viewProjection * vec4(aPosition, 1.0);
}
