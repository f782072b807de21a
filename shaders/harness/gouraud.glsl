// gouraud.glsl: Gouraud's vertex stage (docs/lighting.md, "Gouraud"), between harness/lights.glsl
// and the exercise file, phong.vert after it. The sum is made at each vertex by the file's own
// shade(), with the terms it sums chosen here: main() makes I = Ke + Kd·D + S of their
// interpolation, each clamped to [0, 1] at the vertex by shade() as fixed-function OpenGL clamps
// a vertex's primary and secondary colour.

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke);  // the exercise file's, after this one

// The term switches as the file reads them in this stage (the #defines at the end).
bool vertexAmbient, vertexDiffuse, vertexSpecular;

// shade() at the vertex with the ambient and diffuse terms alone, or with the specular alone.
vec3 shadeTerms(vec3 P, vec3 N, bool diffuse) {
  vertexAmbient = diffuse && useAmbient;
  vertexDiffuse = diffuse && useDiffuse;
  vertexSpecular = !diffuse && useSpecular;
  return shade(P, N, diffuse ? vec3(1.0) : vec3(0.0), vec3(0.0));
}

// The two sums at a vertex: D = Ia + Σ f_att·s·Il·max(N·L, 0), the light per unit Kd (shade()
// with Kd = 1), and S = Σ f_att·s·Is·Ks·max(R·V, 0)^α, the specular light (Kd = 0).
void gouraudVertex(vec3 P, vec3 N, out vec3 diffuseLight, out vec3 specularLight) {
  diffuseLight = shadeTerms(P, N, true);
  specularLight = shadeTerms(P, N, false);
}

#define useAmbient vertexAmbient
#define useDiffuse vertexDiffuse
#define useSpecular vertexSpecular
#define useEmissive false  // Ke is the pixel's: main() adds it
