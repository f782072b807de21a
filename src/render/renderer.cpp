#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "render/gpu_model.h"
#include "util/error.h"
#include "util/paths.h"

namespace phong {
Renderer::Renderer(const std::string& shader_dir, LightCounts counts)
    : Renderer(phongShaderFiles(shader_dir), counts) {}

Renderer::Renderer(ShaderFiles files, LightCounts counts)
    : files_(std::move(files)), counts_(counts) {
  variant(variantFor(Scene{}));  // a broken shader fails here, not at the first frame
}

Renderer::~Renderer() = default;

void Renderer::setModel(const ModelData& model, BufferUpload upload) {
  model_.reset();  // the old model's memory goes before the new one's is taken
  model_ = std::make_unique<GpuModel>(model, upload);
  checkGlError("uploading the model");
}

void Renderer::setModel(std::shared_ptr<const ModelData> model) {
  model_.reset();
  model_ = std::make_unique<GpuModel>(std::move(model));
  checkGlError("uploading the model");
}

ShaderVariant Renderer::variantFor(const Scene& scene) const {
  ShaderVariant key(scene.lighting_model);
  key.encoding = scene.render.encoding;
  if (counts_ == LightCounts::CompiledIn) {
    static_assert(kMaxLights <= 31, "a light's bit must fit the masks");
    const std::vector<int> order = shaderLightOrder(scene);
    const bool material_specular = scene.material.specular != glm::vec3(0.0f);
    key.light_count = 0;
    for (std::size_t k = 0; k < scene.lights.size(); ++k) {
      if (order[k] < 0) continue;
      const Light& light = scene.lights[k];
      const unsigned bit = 1u << order[k];
      if (light.type == LightType::Spot) key.spot_lights |= bit;
      if (light.type == LightType::Directional) key.directional_lights |= bit;
      if (material_specular && light.specular != glm::vec3(0.0f)) key.specular_lights |= bit;
      if (light.specular != glm::vec3(0.0f)) key.specular_intensity_lights |= bit;
      if (light.enabled) key.enabled_lights |= bit;
      ++key.light_count;
    }
    key.color_texture = !model_ || model_->samplesColorTexture();
    key.emissive_texture = !model_ || model_->samplesEmissiveTexture();
  }
  return key;
}

Renderer::Variant* Renderer::tryVariant(const ShaderVariant& key, std::string* new_error) {
  auto it = variants_.find(key);
  if (it == variants_.end()) {
    if (failed_.count(key) != 0) return nullptr;
    Variant built;
    try {
      built.program = buildProgram(files_, key);
      built.uniforms =
          PhongUniforms::lookUp(built.program.get(), shaderDisplayName(files_.fragment_path));
    } catch (const Error& error) {
      failed_.emplace(key, error.what());
      if (new_error != nullptr) *new_error = error.what();
      return nullptr;
    }
    it = variants_.emplace(key, std::move(built)).first;
  }
  current_ = key;
  return &it->second;
}

Renderer::Variant& Renderer::variant(const ShaderVariant& key) {
  if (Variant* v = tryVariant(key, nullptr)) return *v;
  // buildProgram's error names the file and line first: thrown again as it was.
  throw Error("", failed_.at(key));
}

GLuint Renderer::program(const Scene& scene) { return variant(variantFor(scene)).program.get(); }

GLuint Renderer::program(LightingModel model) {
  Scene scene;
  scene.lighting_model = model;
  return program(scene);
}

std::string Renderer::reloadShaders() {
  const ShaderVariant key = currentVariant();
  Variant rebuilt;
  try {
    rebuilt.program = buildProgram(files_, key);
    rebuilt.uniforms =
        PhongUniforms::lookUp(rebuilt.program.get(), shaderDisplayName(files_.fragment_path));
  } catch (const Error& error) {
    return error.what();
  }
  variants_.clear();  // every old program is deleted here, exactly once
  variants_.emplace(key, std::move(rebuilt));
  failed_.clear();  // the files changed: what failed may build now
  current_ = key;
  return "";
}

void Renderer::draw(const Scene& scene, int width, int height) {
  // Built before anything is drawn: a failure leaves the framebuffer as it was.
  drawWith(variant(variantFor(scene)), scene, width, height);
}

bool Renderer::drawOrFallBack(const Scene& scene, int width, int height, std::string* new_error) {
  new_error->clear();
  if (Variant* v = tryVariant(variantFor(scene), new_error)) {
    drawWith(*v, scene, width, height);
    return true;
  }
  // The last program that built; the constructor built one, so there is always one.
  drawWith(variant(currentVariant()), scene, width, height);
  return false;
}

bool Renderer::prewarm(const Scene& scene, int width, int height) {
  const std::optional<ShaderVariant> in_use = current_;
  const ShaderVariant key = variantFor(scene);
  const bool failed_before = failed_.count(key) != 0;
  Variant* v = tryVariant(key, nullptr);
  current_ = in_use;
  if (v == nullptr) {
    // Not remembered as failed: the real draw compiles it again and reports the error, once.
    if (!failed_before) failed_.erase(key);
    return false;
  }
  GLboolean scissor = GL_FALSE;
  GLint box[4];
  glGetBooleanv(GL_SCISSOR_TEST, &scissor);
  glGetIntegerv(GL_SCISSOR_BOX, box);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 1, 1);  // the clear and the draw touch this pixel only
  drawWith(*v, scene, width, height);
  glScissor(box[0], box[1], box[2], box[3]);
  if (!scissor) glDisable(GL_SCISSOR_TEST);
  return true;
}

void Renderer::prewarmBeforeModel(LightingModel lighting_model, int width, int height) {
  if (model_) return;
  PrimitiveData triangle;
  triangle.vertices = {Vertex{{-1.0f, -1.0f, 0.0f}}, Vertex{{1.0f, -1.0f, 0.0f}},
                       Vertex{{0.0f, 1.0f, 0.0f}}};
  triangle.indices = {0, 1, 2};
  ModelData placeholder;
  placeholder.primitives.push_back(std::move(triangle));
  Scene scene;
  scene.lighting_model = lighting_model;
  setModel(placeholder, BufferUpload::Copy);
  prewarm(scene, width, height);
  model_.reset();
}

ShaderVariant Renderer::currentVariant() const {
  return current_ ? *current_ : variantFor(Scene{});
}

LightingModel Renderer::currentLightingModel() const { return currentVariant().lighting_model; }

namespace {

// SHOW_MAP of phong.frag for the maps it draws itself; 0 for those drawn as a shaded frame.
int showMapCode(MapSpec::Kind kind) {
  switch (kind) {
    case MapSpec::Kind::NdotL:
      return 1;
    case MapSpec::Kind::Attenuation:
      return 2;
    case MapSpec::Kind::Spot:
      return 3;
    case MapSpec::Kind::RdotV:
      return 4;
    case MapSpec::Kind::Normals:
      return 5;
    default:
      return 0;
  }
}

// light:K and term:T are sums the shaded frame already makes: the scene with only that light
// (and no ambient or emissive term), or only that term, as mapColour takes them.
Scene sceneForColourMap(const Scene& scene, const MapSpec& spec) {
  Scene out = scene;
  if (spec.kind == MapSpec::Kind::Light) {
    for (std::size_t k = 0; k < out.lights.size(); ++k) {
      out.lights[k].enabled = out.lights[k].enabled && int(k) == spec.light;
    }
    out.terms.ambient = out.terms.emissive = false;
  } else {
    out.terms.ambient = out.terms.ambient && spec.term == "ambient";
    out.terms.diffuse = out.terms.diffuse && spec.term == "diffuse";
    out.terms.specular = out.terms.specular && spec.term == "specular";
    out.terms.emissive = out.terms.emissive && spec.term == "emissive";
  }
  return out;
}

constexpr int kMapColourEntries = 1024;  // linear between entries: within 1/255 of viridis()

}  // namespace

void Renderer::drawMap(const Scene& scene, int width, int height, const MapSpec& spec) {
  checkMapSpec(spec, scene, "drawing the map");
  const int code = showMapCode(spec.kind);
  if (code == 0) {
    draw(sceneForColourMap(scene, spec), width, height);
    return;
  }
  if (!map_colours_) {
    std::vector<float> table;
    for (int i = 0; i < kMapColourEntries; ++i) {
      const glm::vec3 c = viridis(float(i) / float(kMapColourEntries - 1));
      table.insert(table.end(), {c.r, c.g, c.b, 1.0f});
    }
    map_colours_ = GlTexture(genTexture());
    glBindTexture(GL_TEXTURE_2D, map_colours_.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kMapColourEntries, 1, 0, GL_RGBA, GL_FLOAT,
                 table.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  ShaderVariant key = variantFor(scene);
  key.map = code;
  drawWith(variant(key), scene, width, height, 1.0f, &spec);
}

void Renderer::drawWith(Variant& v, const Scene& scene, int width, int height, float clear_alpha,
                        const MapSpec* map) {
  glViewport(viewport_origin_.x, viewport_origin_.y, width, height);
  const glm::vec3& background = scene.render.background;
  glClearColor(background.r, background.g, background.b, clear_alpha);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!model_) return;

  glUseProgram(v.program.get());
  const glm::mat4 model_matrix = scene.transform.matrix();
  v.uniforms.setScene(scene, model_matrix, float(width) / float(height));
  if (map != nullptr) {
    const std::pair<float, float> range = mapRange(*map).value_or(std::make_pair(0.0f, 1.0f));
    const std::vector<int> order = shaderLightOrder(scene);
    const int light = map->light < int(order.size()) ? order[std::size_t(map->light)] : 0;
    // Looked up once, with the program (phong_uniforms.h), as every other uniform.
    glUniform1i(v.uniforms.map_light, std::max(light, 0));
    glUniform2f(v.uniforms.map_range, range.first, range.second);
    glUniform1i(v.uniforms.map_colours, 2);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, map_colours_.get());
  }
  // A mirroring model transform (negative scale) turns counter-clockwise faces clockwise.
  glFrontFace(glm::determinant(glm::mat3(model_matrix)) < 0.0f ? GL_CW : GL_CCW);
  glCullFace(GL_BACK);
  int draw_index = 0;
  for (const GpuPrimitive& primitive : model_->primitives()) {
    if (v.uniforms.draw_index >= 0) glUniform1i(v.uniforms.draw_index, draw_index++);
    if (primitive.material.double_sided) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
    }
    glUniform1i(v.uniforms.double_sided, primitive.material.double_sided);
    glUniform4fv(v.uniforms.base_color_factor, 1,
                 glm::value_ptr(primitive.material.base_color_factor));
    glUniform3fv(v.uniforms.emissive_factor, 1, glm::value_ptr(primitive.material.emissive_factor));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, primitive.color_texture);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, primitive.emissive_texture);
    primitive.draw();
  }
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_CULL_FACE);  // leave no state behind for the viewer's gizmos and panel
}

namespace {

// The triangles the probe names (gl_PrimitiveID in a primitive, drawIndex), read from the
// model's own GPU buffers: the indices and vertices as the vertex stage fetched them, each
// triangle once per probe however many pixels it covers. No CPU copy of the model is kept.
class TriangleReader {
 public:
  explicit TriangleReader(const GpuModel* model) : model_(model) {}

  // In eye space, as phong.vert places them: P = view · model · position, N = normalMatrix · N.
  const std::array<SurfaceVertex, 3>& at(const Scene& scene, int primitive, int triangle) {
    const auto key = std::make_pair(primitive, triangle);
    const auto found = read_.find(key);
    if (found != read_.end()) return found->second;
    static const std::vector<GpuPrimitive> kNone;
    const std::vector<GpuPrimitive>& primitives = model_ != nullptr ? model_->primitives() : kNone;
    if (primitive < 0 || std::size_t(primitive) >= primitives.size()) {
      throw Error("GL", "the probe names primitive " + std::to_string(primitive) +
                            ", which the model does not have");
    }
    const GpuPrimitive& gpu = primitives[std::size_t(primitive)];
    if (triangle < 0 || (std::size_t(triangle) + 1) * 3 > std::size_t(gpu.index_count)) {
      throw Error("GL", "the probe names triangle " + std::to_string(triangle) + " of primitive " +
                            std::to_string(primitive) + ", which has " +
                            std::to_string(gpu.index_count / 3));
    }
    std::uint32_t corners[3] = {std::uint32_t(triangle) * 3, std::uint32_t(triangle) * 3 + 1,
                                std::uint32_t(triangle) * 3 + 2};
    if (gpu.indexed) {
      glBindBuffer(GL_COPY_READ_BUFFER, gpu.index_buffer.get());
      glGetBufferSubData(GL_COPY_READ_BUFFER, GLintptr(corners[0]) * 4, sizeof corners, corners);
    }
    const glm::mat4 model_view = scene.camera.view() * scene.transform.matrix();
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model_view)));
    std::array<SurfaceVertex, 3>& out = read_[key];
    glBindBuffer(GL_COPY_READ_BUFFER, gpu.vertex_buffer.get());
    for (std::size_t k = 0; k < 3; ++k) {
      Vertex vertex;
      glGetBufferSubData(GL_COPY_READ_BUFFER, GLintptr(corners[k]) * GLintptr(sizeof(Vertex)),
                         sizeof(Vertex), &vertex);
      out[k].position_eye = glm::vec3(model_view * glm::vec4(vertex.position, 1.0f));
      out[k].normal_eye = normal_matrix * vertex.normal;
    }
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    return out;
  }

 private:
  const GpuModel* model_;
  std::map<std::pair<int, int>, std::array<SurfaceVertex, 3>> read_;
};

}  // namespace

std::vector<std::optional<SurfaceSample>> Renderer::probeRegion(const Scene& scene, int width,
                                                                int height, int x0, int y0,
                                                                int region_width,
                                                                int region_height) {
  // The flat model's probe finds N as its phong.frag does, one normal per face.
  const bool flat = scene.lighting_model.rung == Rung::Flat;
  std::unique_ptr<Variant>& probe = probes_[flat ? 1 : 0];
  if (!probe) {
    probe = std::make_unique<Variant>();
    // The data folder's surface.frag, beside phong.vert: the Phong fragment shader may be a
    // student's file anywhere (view --shader).
    const ShaderFiles files{files_.vertex_path,
                            parentDirectory(files_.vertex_path) + "/surface.frag"};
    probe->program = buildProgram(files, ShaderVariant({flat ? Rung::Flat : Rung::Phong}));
    probe->uniforms =
        PhongUniforms::lookUp(probe->program.get(), shaderDisplayName(files.fragment_path));
  }
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  // Four RGBA32F targets and a depth buffer, for this one probe.
  GlRenderbuffer targets[4], depth;
  GLuint name = 0;
  glGenFramebuffers(1, &name);
  const GlFramebuffer framebuffer(name);
  glBindFramebuffer(GL_FRAMEBUFFER, name);
  const GLenum attachments[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                                 GL_COLOR_ATTACHMENT3};
  for (int i = 0; i < 5; ++i) {
    GLuint buffer = 0;
    glGenRenderbuffers(1, &buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, buffer);
    glRenderbufferStorage(GL_RENDERBUFFER, i < 4 ? GL_RGBA32F : GL_DEPTH_COMPONENT24, width,
                          height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, i < 4 ? attachments[i] : GL_DEPTH_ATTACHMENT,
                              GL_RENDERBUFFER, buffer);
    (i < 4 ? targets[i] : depth) = GlRenderbuffer(buffer);
  }
  glDrawBuffers(4, attachments);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    throw Error("GL", "the inspector's float framebuffer is incomplete");
  }
  const glm::ivec2 origin = viewport_origin_;
  viewport_origin_ = glm::ivec2(0);  // the probe's own framebuffer is the frame alone
  drawWith(*probe, scene, width, height, 0.0f);
  viewport_origin_ = origin;
  // Only the region is read back: one pixel for the inspector, the whole frame for a map.
  const std::size_t pixels = std::size_t(region_width) * std::size_t(region_height);
  std::vector<float> values[4];
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  for (int i = 0; i < 4; ++i) {
    values[i].resize(pixels * 4);
    glReadBuffer(attachments[i]);
    // GL counts rows up from the bottom: the region's bottom row is image row y0 + region_height
    // − 1.
    glReadPixels(x0, height - y0 - region_height, region_width, region_height, GL_RGBA, GL_FLOAT,
                 values[i].data());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
  checkGlError("probing the surface");
  std::vector<std::optional<SurfaceSample>> samples(pixels);
  TriangleReader triangles(model_.get());
  for (int y = 0; y < region_height; ++y) {
    for (int x = 0; x < region_width; ++x) {
      // GL counts rows up from the bottom; images, and these samples, from the top.
      const std::size_t gl =
          (std::size_t(region_height - 1 - y) * std::size_t(region_width) + std::size_t(x)) * 4;
      if (values[0][gl + 3] < 0.5f) continue;  // the background
      const auto at = [&](int i) {
        return glm::vec3(values[i][gl], values[i][gl + 1], values[i][gl + 2]);
      };
      SurfaceSample& sample =
          samples[std::size_t(y) * std::size_t(region_width) + std::size_t(x)].emplace();
      sample.position_eye = at(0);
      sample.normal_eye = at(1);
      sample.kd = at(2);
      sample.ke = at(3);
      // Gouraud's reference needs the point's triangle. The inspector's one pixel always
      // carries it (a later switch to Gouraud explains the same pick); a region, under Gouraud.
      if (scene.lighting_model.rung == Rung::Gouraud || pixels == 1) {
        sample.triangle = triangles.at(scene, int(std::lround(values[2][gl + 3])),
                                       int(std::lround(values[1][gl + 3])));
      }
    }
  }
  return samples;
}

std::optional<SurfaceSample> Renderer::probeSurface(const Scene& scene, int width, int height,
                                                    int x, int y) {
  return probeRegion(scene, width, height, x, y, 1, 1).front();
}

std::vector<std::optional<SurfaceSample>> Renderer::probeSurfaces(const Scene& scene, int width,
                                                                  int height) {
  return probeRegion(scene, width, height, 0, 0, width, height);
}

}  // namespace phong
