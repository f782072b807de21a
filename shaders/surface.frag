// The pixel inspector's probe (phong-demo inspect): what shade() is given at each pixel, into
// four float targets, with no lighting: P and N in eye space, Kd and Ke, and in their spare
// channels the triangle (gl_PrimitiveID) and which primitive of the model (drawIndex), whose
// vertices Gouraud's reference sums the light at. The lines that find them
// are phong.frag's main() as written; the lighting of the point is the CPU reference's
// (shading/phong_reference.h), never computed here. Alpha 1 marks the surface; the background
// is cleared to 0. The C++ side prepends the same preamble as phong.frag's.

in vec3 vPositionEye;
in vec3 vNormalEye;
in vec2 vTexcoord;

layout(location = 0) out vec4 positionOut;  // P, eye space
layout(location = 1) out vec4 normalOut;    // N as shade() receives it (unit, turned for a back
                                            // face), the triangle's number in its primitive
layout(location = 2) out vec4 kdOut;        // K_d = base-colour texture × factor, drawIndex
layout(location = 3) out vec4 keOut;        // K_e = emissive texture × factor

uniform vec4 baseColorFactor;
uniform vec3 emissiveFactor;
uniform sampler2D colorTex;
uniform sampler2D emissiveTex;
uniform bool doubleSided;
uniform int drawIndex;  // the primitive of the model drawn (the renderer's count)

void main() {
  vec3 Kd = texture(colorTex, vTexcoord).rgb * baseColorFactor.rgb;
  vec3 Ke = texture(emissiveTex, vTexcoord).rgb * emissiveFactor;
  vec3 N = normalize(vNormalEye);
  if (doubleSided && !gl_FrontFacing) N = -N;
#if LIGHTING_MODEL == 3
  N = normalize(cross(dFdx(vPositionEye), dFdy(vPositionEye)));  // flat: as phong.frag's
#endif
  positionOut = vec4(vPositionEye, 1.0);
  normalOut = vec4(N, float(gl_PrimitiveID));  // exact in a float up to 2^24 triangles
  kdOut = vec4(Kd, float(drawIndex));
  keOut = vec4(Ke, 1.0);
}
