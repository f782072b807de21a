// The GL tests' context, and one context and one compiled Renderer shared by every test of a
// suite: making them costs more than a whole table of frames. Derive a fixture from
// WithHeadlessGl<gtest base, W, H>.
#pragma once

#include <memory>

#include "platform/headless_context.h"
#include "render/renderer.h"
#include "util/paths.h"

namespace phong::test {

// The default headless backend, as `render` draws: EGL (Mesa's surfaceless platform), OSMesa
// only where EGL cannot make a context. The GL tests never need OSMesa: a build without it
// (PHONG_OSMESA=OFF, Mesa 25.1 and later) runs them all.
inline std::unique_ptr<HeadlessContext> makeTestContext(int width, int height) {
  return makeHeadlessContext(width, height, HeadlessOptions{});
}

template <typename TestBase, int Width, int Height>
class WithHeadlessGl : public TestBase {
 protected:
  static void SetUpTestSuite() {
    gl().context = makeTestContext(Width, Height);
    gl().renderer = std::make_unique<Renderer>(shaderDirectory());
    gl().compiled_in = std::make_unique<Renderer>(shaderDirectory(), LightCounts::CompiledIn);
  }
  static void TearDownTestSuite() {
    gl().renderer.reset();  // GL objects go before their context
    gl().compiled_in.reset();
    gl().context.reset();
  }
  // As `render` draws: light counts in uniforms.
  static Renderer& renderer() { return *gl().renderer; }
  // As the viewer draws: light counts compiled into the program.
  static Renderer& compiledInRenderer() { return *gl().compiled_in; }

 private:
  struct Shared {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<Renderer> compiled_in;
  };
  static Shared& gl() {
    static Shared shared;
    return shared;
  }
};

}  // namespace phong::test
