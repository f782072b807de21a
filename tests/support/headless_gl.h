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
  }
  static void TearDownTestSuite() {
    gl().renderer.reset();  // GL objects go before their context
    gl().context.reset();
  }
  static Renderer& renderer() { return *gl().renderer; }

 private:
  struct Shared {
    std::unique_ptr<OsMesaContext> context;
    std::unique_ptr<Renderer> renderer;
  };
  static Shared& gl() {
    static Shared shared;
    return shared;
  }
};

}  // namespace phong::test
