// Vertex stage: positions and normals to eye space, where shade() works.
// The C++ side prepends `#version 330 core`, the MAX_LIGHTS and REPORT_EXACT #defines and
// `#line 1` (the same preamble as phong.frag's).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexcoord;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normalMatrix;  // inverse transpose of mat3(view * model)

out vec3 vPositionEye;
out vec3 vNormalEye;
out vec2 vTexcoord;

void main() {
  vec4 positionEye = view * model * vec4(aPosition, 1.0);
  vPositionEye = positionEye.xyz;
  vNormalEye = normalMatrix * aNormal;
  vTexcoord = aTexcoord;
  gl_Position = projection * positionEye;
}
