// Vertex stage: positions and normals to eye space, where shade() works.
// The C++ side prepends `#version 330 core`, the MAX_LIGHTS and REPORT_EXACT #defines and
// `#line 1` (the same preamble as phong.frag's). For Gouraud (LIGHTING_MODEL 4) the exercise file
// comes first in this stage, GOURAUD_VERTEX_STAGE defined, inside contract.glsl and
// harness/gouraud.glsl: they declare the lights, `view` among the uniforms, and gouraudVertex(),
// the sum at this vertex (a whole file of its own declares them itself).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexcoord;

uniform mat4 model;
#ifndef GOURAUD_VERTEX_STAGE
uniform mat4 view;
#endif
uniform mat4 projection;
uniform mat3 normalMatrix;  // inverse transpose of mat3(view * model)

out vec3 vPositionEye;
out vec3 vNormalEye;
out vec2 vTexcoord;
#if LIGHTING_MODEL == 4
out vec3 vLitDiffuse;
out vec3 vLitSpecular;
#endif

void main() {
  vec4 positionEye = view * model * vec4(aPosition, 1.0);
  vPositionEye = positionEye.xyz;
  vNormalEye = normalMatrix * aNormal;
  vTexcoord = aTexcoord;
#if LIGHTING_MODEL == 4
  gouraudVertex(vPositionEye, normalize(vNormalEye), vLitDiffuse, vLitSpecular);
#endif
  gl_Position = projection * positionEye;
}
