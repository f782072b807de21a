/* The speed baseline of `phong-demo render`: a bare C program that only creates the OSMesa
 * context, compiles an equivalent 4-light Phong shader and draws one full-screen frame at
 * 800x600 (then reads it back, so the frame is really finished). No files are read or written. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>  // brings <GL/gl.h>, which glext.h needs first

#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>

static const char* kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec2 p;\n"
    "out vec3 P; out vec3 N; out vec2 uv;\n"
    "void main() { P = vec3(p * 3.0, -6.0); N = vec3(0, 0, 1); uv = p * 0.5 + 0.5;\n"
    "  gl_Position = vec4(p, 0.5, 1.0); }\n";

static const char* kFragment =
    "#version 330 core\n"
    "in vec3 P; in vec3 N; in vec2 uv; out vec4 color;\n"
    "uniform vec3 Lpos[4]; uniform vec3 Il[4]; uniform vec3 C[4]; uniform vec3 Ldir;\n"
    "uniform float cosCutoff; uniform float n; uniform vec3 Ia; uniform sampler2D tex;\n"
    "void main() {\n"
    "  vec3 Kd = texture(tex, uv).rgb; vec3 V = normalize(-P); vec3 I = Ia * Kd;\n"
    "  for (int i = 0; i < 4; ++i) {\n"
    "    vec3 L = normalize(Lpos[i] - P); float d = length(Lpos[i] - P);\n"
    "    float fatt = 1.0 / (C[i].x + C[i].y * d + C[i].z * d * d);\n"
    "    float s = 1.0;\n"
    "    if (i == 3) { float c = dot(Ldir, -L);\n"
    "      s = c > cosCutoff ? pow((c - cosCutoff) / (1.0 - cosCutoff), n) : 0.0; }\n"
    "    float NdotL = max(dot(N, L), 0.0);\n"
    "    float spec = NdotL > 0.0 ? pow(max(dot(reflect(-L, N), V), 0.0), 32.0) : 0.0;\n"
    "    I += fatt * s * (Il[i] * Kd * NdotL + vec3(spec));\n"
    "  }\n"
    "  color = vec4(clamp(I, 0.0, 1.0), 1.0);\n"
    "}\n";

static GLuint compile(GLenum stage, const char* source) {
  GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, NULL);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    fprintf(stderr, "bare_osmesa: shader does not compile\n");
    exit(1);
  }
  return shader;
}

int main(void) {
  const int width = 800, height = 600;
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, NULL);
  unsigned char* buffer = malloc((size_t)width * height * 4);
  if (!context || !OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, width, height)) {
    fprintf(stderr, "bare_osmesa: no context\n");
    return 1;
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, kVertex));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragment));
  glLinkProgram(program);
  glUseProgram(program);

  const float light_positions[12] = {-8, 0, 0, 0, 4, 6, 0, 0, -6, 0, 0, 5};
  const float intensities[12] = {1, 0, 0, 1, 1, 1, 0, 1, 0, 0.3f, 0.5f, 0};
  const float attenuation[12] = {1, 0.3f, 0, 1, 0, 0, 1, 0.3f, 0, 1, 0, 0};
  glUniform3fv(glGetUniformLocation(program, "Lpos"), 4, light_positions);
  glUniform3fv(glGetUniformLocation(program, "Il"), 4, intensities);
  glUniform3fv(glGetUniformLocation(program, "C"), 4, attenuation);
  glUniform3f(glGetUniformLocation(program, "Ldir"), 0, 0, -1);
  glUniform1f(glGetUniformLocation(program, "cosCutoff"), 0.951f);
  glUniform1f(glGetUniformLocation(program, "n"), 0.5f);
  glUniform3f(glGetUniformLocation(program, "Ia"), 0.1f, 0.1f, 0.1f);

  unsigned char texels[64 * 64 * 4];
  for (int i = 0; i < 64 * 64 * 4; ++i) texels[i] = (unsigned char)(i * 7);
  GLuint texture;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);

  const float quad[12] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  GLuint vao, vbo;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, 0);

  glViewport(0, 0, width, height);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, buffer);
  OSMesaDestroyContext(context);
  free(buffer);
  return 0;
}
