// The lighting model's one table (scene/lighting_model.h) without GL: the names files and the
// command line use, the ladder made from it, and the report's code on the phong rung alone.
#include <iterator>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "scene/scene_json.h"
#include "util/error.h"

namespace phong {
namespace {

Scene parse(const std::string& text) { return parseScene(text, "scene.json", "/models"); }

// Every name a file or the command line has ever used reads as before and is written back as
// before; the ladder is the rungs, then the report's code.
TEST(LightingModelTable, NamesReadAndWriteAsBeforeAndTheLadderComesFromIt) {
  const std::pair<const char*, LightingModel> names[] = {
      {"corrected", {Rung::Phong, Code::Corrected}},
      {"phong", {Rung::Phong, Code::Corrected}},
      {"report-exact", {Rung::Phong, Code::Report}},
      {"blinn-phong", {Rung::BlinnPhong}},
      {"gouraud", {Rung::Gouraud}},
      {"flat", {Rung::Flat}}};
  for (const auto& [name, model] : names) {
    EXPECT_EQ(lightingModelFromName(name), model) << name;
    const std::string file =
        R"({"mesh": "m.gltf", "lighting_model": ")" + std::string(name) + R"("})";
    const Scene scene = parse(file);
    EXPECT_EQ(scene.lighting_model, model) << name;
    const std::string written = std::string(name) == "phong" ? "corrected" : name;
    EXPECT_NE(sceneToJson(scene).find(R"("lighting_model": ")" + written + R"(")"),
              std::string::npos)
        << name;
  }
  EXPECT_FALSE(lightingModelFromName("blinn"));
  EXPECT_STREQ(lightingLadderText(), "flat, gouraud, phong, blinn-phong, report-exact");
  EXPECT_EQ(lightingModelNames(),
            "flat, gouraud, phong (also: corrected), blinn-phong or report-exact");
  // Every model there is, each once: the rungs with the corrected code, and the report's code.
  EXPECT_EQ(lightingLadder().size(), std::size(kLightingRungs) + std::size(kLightingCodes) - 1);
  for (const LightingModel& model : lightingLadder()) {
    EXPECT_TRUE(isDefined(model));
    EXPECT_EQ(lightingModelFromName(toString(model)), model);
    EXPECT_NE(std::string(lightingFormula(model)), "");
  }
}

TEST(LightingModelTable, TheReportsCodeOnAnotherRungIsRefusedInOneLine) {
  Scene scene = parse(R"({"mesh": "m.gltf"})");
  for (const LightingRung& rung : kLightingRungs) {
    scene.lighting_model = {rung.rung, Code::Report};
    if (rung.rung == kCodeAxisRung) {
      EXPECT_NO_THROW(validateScene(scene, "scene.json"));
      continue;
    }
    try {
      validateScene(scene, "scene.json");
      ADD_FAILURE() << rung.name << " with the report's code passed";
    } catch (const Error& error) {
      EXPECT_EQ(std::string(error.what()),
                std::string("scene.json: lighting_model: report-exact is the report's code, a "
                            "phong model: there is no ") +
                    rung.name + " with it");
    }
  }
}

}  // namespace
}  // namespace phong
