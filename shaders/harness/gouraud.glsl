// gouraud.glsl: Gouraud's vertex stage (docs/lighting.md, "Gouraud"), between harness/lights.glsl
// and the exercise file, phong.vert after it. The sum is made at each vertex by the file's own
// shade(), called twice with the terms it sums chosen here, and split where the pixel's Kd goes:
// the light per unit Kd, Ia + Σ f_att·s·Il·max(N·L, 0) (Kd = 1), and the specular light,
// Σ f_att·s·Is·Ks·max(R·V, 0)^α (Kd = 0). Each is clamped to [0, 1] by shade(), as fixed-function
// OpenGL clamps a vertex's primary and secondary colour; main() makes I = Ke + Kd·(the first) +
// (the second) of their interpolation, clamped.

vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke);  // the exercise file's, after this one

// The term switches as the file reads them in this stage (the #defines below).
bool vertexAmbient, vertexDiffuse, vertexSpecular;

void gouraudVertex(vec3 P, vec3 N, out vec3 diffuseLight, out vec3 specularLight) {
  vertexAmbient = useAmbient;  // Ia·Ka, Ka = Kd applied per pixel
  vertexDiffuse = useDiffuse;
  vertexSpecular = false;
  diffuseLight = shade(P, N, vec3(1.0), vec3(0.0));
  vertexAmbient = false;
  vertexDiffuse = false;
  vertexSpecular = useSpecular;
  specularLight = shade(P, N, vec3(0.0), vec3(0.0));
}

#define useAmbient vertexAmbient
#define useDiffuse vertexDiffuse
#define useSpecular vertexSpecular
#define useEmissive false  // Ke is the pixel's: main() adds it
