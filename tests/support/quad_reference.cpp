#include "support/quad_reference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include "shading/phong_reference.h"

namespace phong::test {

ImageRGBA8 makeGradientTexture(int size) {
  ImageRGBA8 image;
  image.width = image.height = size;
  image.pixels.resize(std::size_t(size) * size * 4);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float u = (x + 0.5f) / size, v = (y + 0.5f) / size;
      std::uint8_t* p = image.pixel(x, y);
      p[0] = std::uint8_t(std::lround(255 * (0.2f + 0.8f * u)));
      p[1] = std::uint8_t(std::lround(255 * (0.3f + 0.7f * v)));
      p[2] = std::uint8_t(std::lround(255 * (0.5f + 0.4f * std::sin(3.0f * (u + v)))));
      p[3] = 255;
    }
  }
  return image;
}

ModelData makeQuadModel(const glm::vec4& base_color_factor, const glm::vec3& emissive_factor,
                        bool double_sided) {
  ModelData model;
  PrimitiveData quad;
  const float h = kQuadHalfSize;
  const glm::vec3 normal(0, 0, 1);
  quad.vertices = {{{-h, h, 0}, normal, {0, 0}},
                   {{-h, -h, 0}, normal, {0, 1}},
                   {{h, -h, 0}, normal, {1, 1}},
                   {{h, h, 0}, normal, {1, 0}}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  quad.material = 0;
  model.primitives.push_back(quad);

  TextureData texture;
  texture.image = makeGradientTexture(64);
  const int kLinear = 0x2601, kClampToEdge = 0x812F;  // GL_LINEAR, GL_CLAMP_TO_EDGE
  texture.sampler = {kClampToEdge, kClampToEdge, kLinear, kLinear};
  model.textures.push_back(texture);

  MaterialData material;
  material.base_color_factor = base_color_factor;
  material.base_color_texture = 0;
  material.emissive_factor = emissive_factor;
  material.emissive_texture = emissive_factor == glm::vec3(0.0f) ? -1 : 0;
  material.double_sided = double_sided;
  model.materials.push_back(material);
  model.bounds = {{-h, -h, 0}, {h, h, 0}};
  return model;
}

namespace {

// GL_LINEAR with CLAMP_TO_EDGE: texel centres at (i + 0.5) / size.
glm::vec3 sampleBilinear(const ImageRGBA8& image, glm::vec2 uv) {
  const float fx = uv.x * image.width - 0.5f, fy = uv.y * image.height - 0.5f;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const float ax = fx - x0, ay = fy - y0;
  auto texel = [&](int x, int y) {
    x = std::clamp(x, 0, image.width - 1);
    y = std::clamp(y, 0, image.height - 1);
    const std::uint8_t* p = image.pixel(x, y);
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
  };
  return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), ax),
                  glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), ax), ay);
}

struct QuadHit {
  bool hit = false;
  glm::vec3 position_eye{0.0f};
  glm::vec2 uv{0.0f};
  glm::vec2 local{0.0f};  // in the quad's plane, model space
};

class QuadInEyeSpace {
 public:
  QuadInEyeSpace(const Scene& scene) {
    const glm::mat4 model_view = scene.camera.view() * scene.transform.matrix();
    model_view_ = model_view;
    to_local_ = glm::inverse(model_view);
    origin_ = glm::vec3(model_view * glm::vec4(0, 0, 0, 1));
    normal_ =
        glm::normalize(glm::transpose(glm::inverse(glm::mat3(model_view))) * glm::vec3(0, 0, 1));
    tan_half_fov_ = std::tan(glm::radians(scene.camera.fov_y_deg) * 0.5f);
    aspect_ = float(scene.render.width) / float(scene.render.height);
    width_ = scene.render.width;
    height_ = scene.render.height;
    near_ = scene.camera.near_plane;
    far_ = scene.camera.far_plane;
  }

  // The ray through (px, py) in pixels, y down from the top row.
  QuadHit cast(float px, float py) const {
    const float ndc_x = 2.0f * px / width_ - 1.0f, ndc_y = 1.0f - 2.0f * py / height_;
    const glm::vec3 dir(ndc_x * tan_half_fov_ * aspect_, ndc_y * tan_half_fov_, -1.0f);
    QuadHit out;
    const float denom = glm::dot(dir, normal_);
    if (std::fabs(denom) < 1e-8f) return out;
    const float t = glm::dot(origin_, normal_) / denom;  // depth along -z, since dir.z = -1
    if (t < near_ || t > far_) return out;
    const glm::vec3 p = t * dir;
    const glm::vec3 local = glm::vec3(to_local_ * glm::vec4(p, 1.0f));
    const float h = kQuadHalfSize;
    if (std::fabs(local.x) > h || std::fabs(local.y) > h) return out;
    out.hit = true;
    out.position_eye = p;
    out.uv = {(local.x + h) / (2 * h), (h - local.y) / (2 * h)};
    out.local = glm::vec2(local);
    return out;
  }

  // The eye-space corners of the triangle of makeQuadModel's (indices 0 1 2, 0 2 3) the hit is
  // in: the diagonal from (-h, h) to (h, -h) parts them, x + y < 0 the first.
  std::array<SurfaceVertex, 3> triangle(const QuadHit& hit) const {
    const float h = kQuadHalfSize;
    const glm::vec2 corners[4] = {{-h, h}, {-h, -h}, {h, -h}, {h, h}};
    const int first[3] = {0, 1, 2}, second[3] = {0, 2, 3};
    const int* indices = hit.local.x + hit.local.y < 0.0f ? first : second;
    std::array<SurfaceVertex, 3> out;
    for (int k = 0; k < 3; ++k) {
      const glm::vec2 corner = corners[indices[k]];
      out[std::size_t(k)].position_eye =
          glm::vec3(model_view_ * glm::vec4(corner.x, corner.y, 0.0f, 1.0f));
      out[std::size_t(k)].normal_eye = normal_;  // the vertex normal, as the vertex stage turns it
    }
    return out;
  }

  glm::vec3 normal() const { return normal_; }

 private:
  glm::mat4 model_view_, to_local_;
  glm::vec3 origin_, normal_;
  float tan_half_fov_, aspect_, near_, far_;
  int width_, height_;
};

}  // namespace

ReferenceFrame renderReference(const Scene& scene, const ModelData& quad) {
  const int width = scene.render.width, height = scene.render.height;
  const QuadInEyeSpace plane(scene);
  const glm::mat4 view = scene.camera.view();
  const MaterialData& material = quad.materials.at(0);
  const ImageRGBA8& texture = quad.textures.at(0).image;
  ReferenceFrame frame;
  frame.image.width = width;
  frame.image.height = height;
  frame.image.pixels.assign(std::size_t(width) * height * 4, 255);
  frame.interior.assign(std::size_t(width) * height, false);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const QuadHit hit = plane.cast(x + 0.5f, y + 0.5f);
      glm::vec3 color = scene.render.background;
      // Seen from behind, a single-sided face is culled; a double-sided one turns its normal.
      const bool back_facing = glm::dot(plane.normal(), -hit.position_eye) < 0.0f;
      if (hit.hit && !(back_facing && !material.double_sided)) {
        SurfaceSample sample;
        sample.position_eye = hit.position_eye;
        sample.normal_eye = back_facing ? -plane.normal() : plane.normal();
        const glm::vec3 texel = sampleBilinear(texture, hit.uv);
        sample.kd = texel * glm::vec3(material.base_color_factor);
        sample.ke = material.emissive_texture >= 0 ? texel * material.emissive_factor
                                                   : material.emissive_factor;
        if (scene.lighting_model == LightingModel{Rung::Gouraud})
          sample.triangle = plane.triangle(hit);
        color = shadeReference(scene, view, sample);
        bool interior = true;
        for (int dy = -1; dy <= 1 && interior; ++dy) {
          for (int dx = -1; dx <= 1 && interior; ++dx) {
            interior = plane.cast(x + 0.5f + dx, y + 0.5f + dy).hit;
          }
        }
        frame.interior[std::size_t(y) * width + x] = interior;
        frame.interior_count += interior ? 1 : 0;
      }
      std::uint8_t* p = frame.image.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        p[c] = std::uint8_t(std::lround(std::clamp(color[c], 0.0f, 1.0f) * 255.0f));
      }
    }
  }
  return frame;
}

PixelAgreement compareInterior(const ReferenceFrame& reference, const ImageRGBA8& actual,
                               int tolerance) {
  PixelAgreement agreement;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      if (!reference.interior[std::size_t(y) * actual.width + x]) continue;
      const std::uint8_t* e = reference.image.pixel(x, y);
      const std::uint8_t* a = actual.pixel(x, y);
      int worst = 0;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(e[c]) - int(a[c])));
      ++agreement.compared;
      agreement.within += worst <= tolerance ? 1 : 0;
      if (worst > agreement.worst) {
        agreement.worst = worst;
        agreement.worst_x = x;
        agreement.worst_y = y;
      }
    }
  }
  return agreement;
}

}  // namespace phong::test
