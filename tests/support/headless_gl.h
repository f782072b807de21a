// One OSMesa context and one compiled Renderer shared by every test of a suite: making them costs
// more than a whole table of frames. Derive a fixture from WithHeadlessGl<gtest base, W, H>.
#pragma once

#include <memory>

#include "platform/osmesa_context.h"
#include "render/renderer.h"
#include "util/paths.h"

namespace phong::test {

template <typename TestBase, int Width, int Height>
class WithHeadlessGl : public TestBase {
 protected:
  static void SetUpTestSuite() {
    gl().context = std::make_unique<OsMesaContext>(Width, Height);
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
    std::unique_ptr<OsMesaContext> context;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<Renderer> compiled_in;
  };
  static Shared& gl() {
    static Shared shared;
    return shared;
  }
};

}  // namespace phong::test
