// Lesson files: the shipped report lesson reads and resolves to its steps' scenes; each step is
// the previous one with its "set" applied; every malformed file is one error naming the file and
// the field; a step file name is its number and its title.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "scene/lesson.h"
#include "slide/lesson_slides.h"
#include "support/temp_path.h"
#include "util/error.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
const std::string kSource = PHONG_SOURCE_DIR;

std::string errorOf(const std::string& text) {
  try {
    parseLesson(text, "lesson.json");
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

const char kScene[] = R"("scene": "../scenes/report.json")";

TEST(Lesson, TheReportLessonResolvesStepByStep) {
  const std::string path = kSource + "/assets/lessons/report.json";
  ASSERT_TRUE(isLessonFile(path));
  EXPECT_FALSE(isLessonFile(kSource + "/assets/scenes/report.json"));
  const Lesson lesson = loadLesson(path);
  ASSERT_GE(lesson.steps.size(), 10u);
  std::map<std::string, ModelData> models;
  const std::vector<Slide> slides = loadLessonSlides(lesson, models);
  ASSERT_EQ(slides.size(), lesson.steps.size());
  EXPECT_EQ(models.size(), 1u);  // one mesh, loaded once for every step
  // Step 1: the guided light alone; step 2 keeps step 1's changes and adds its own.
  EXPECT_TRUE(slides[0].scene.lights[0].enabled);
  EXPECT_FALSE(slides[0].scene.lights[1].enabled);
  EXPECT_FALSE(slides[1].scene.lights[0].enabled);
  EXPECT_TRUE(slides[1].scene.lights[1].enabled);
  EXPECT_FALSE(slides[1].scene.lights[2].enabled);
  // The attenuation step: the report's (0, 0, -6) and (0, 0, -12), C = (1, 0.3, 0), side by
  // side; the variants' changes stay in their tiles (the next step starts from the step's own).
  ASSERT_EQ(slides[2].variants.size(), 3u);
  EXPECT_EQ(slides[2].variants[0].lights[1].position, glm::vec3(0, 0, -6));
  EXPECT_EQ(slides[2].variants[1].lights[1].position, glm::vec3(0, 0, -12));
  EXPECT_EQ(slides[2].variants[1].lights[1].attenuation, glm::vec3(1, 0.3f, 0));
  EXPECT_EQ(slides[3].scene.lights[1].position, glm::vec3(0, 0, -6));
  ASSERT_TRUE(lesson.steps[2].grid.difference.has_value());
  EXPECT_EQ(*lesson.steps[2].grid.difference, (std::array<int, 2>{0, 1}));
  // The four curves in one step.
  ASSERT_EQ(slides[3].variants.size(), 4u);
  EXPECT_EQ(slides[3].variants[2].lights[1].attenuation, glm::vec3(1, 0, 1));
  // The report's directional light as written: from (0, 0, 6), w = 0.
  EXPECT_EQ(slides[0].scene.lights[2].direction, glm::vec3(0, 0, -6));
  // Each place where the report's code departs from its equations: the corrected model beside
  // the report's code, with claims the tests check (cli_lesson_test).
  int compared = 0;
  for (std::size_t i = 0; i < slides.size(); ++i) {
    const Slide& slide = slides[i];
    if (slide.variants.size() < 2) continue;
    if (slide.variants[0].lighting_model != LightingModel{Rung::Phong, Code::Corrected} ||
        slide.variants[1].lighting_model != LightingModel{Rung::Phong, Code::Report}) {
      continue;
    }
    ++compared;
    EXPECT_GE(lesson.steps[i].claims.size(), 3u) << lesson.steps[i].title;
  }
  EXPECT_EQ(compared, 4);
  EXPECT_EQ(stepFileStem(lesson, 0), "01-the-guided-light-alone");
  // The report's symbols by name in a file name (ε, π), an accent without it, N·L as words.
  EXPECT_EQ(stepFileStem(lesson, 5), "06-the-spot-il4-epsilon-pi-10-n-0-5-at-0-0-5-and-at-0-0-2-5");
  Lesson titled = lesson;
  titled.steps[0].title = "Blinn-Phong at the α that matches: iluminación, N·L";
  EXPECT_EQ(stepFileStem(titled, 0), "01-blinn-phong-at-the-alpha-that-matches-iluminacion-n-l");
}

TEST(Lesson, AStepComparedWithAnotherCarriesThatStepsScene) {
  const fs::path dir = test::uniqueTempPath("phong_lesson");
  fs::create_directories(dir);
  const std::string path = (dir / "two.json").string();
  std::ofstream(path) << R"({"title": "t", "steps": [
    {"title": "near", "caption": "Near.", "scene": ")"
                      << kSource << R"(/assets/scenes/report.json", "compare": 2},
    {"title": "far", "caption": "Far.", "set": {"lights[1].position": [0, 0, -12]}}]})";
  std::map<std::string, ModelData> models;
  const std::vector<Slide> slides = loadLessonSlides(loadLesson(path), models);
  ASSERT_TRUE(slides[0].split_right.has_value());
  EXPECT_EQ(slides[0].split_right->lights[1].position, glm::vec3(0, 0, -12));
  EXPECT_EQ(slides[0].right_label, "step 2: far");
  EXPECT_EQ(slides[0].left_label, "step 1");
  fs::remove_all(dir);
}

TEST(Lesson, EveryMalformedFileIsOneErrorNamingTheField) {
  const std::string scene = kScene;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[]", "lesson.json: top level: must be an object"},
      {R"({"title": "t"})", "lesson.json: steps: must be an array"},
      {R"({"title": "t", "steps": []})", "lesson.json: steps: must hold at least one step"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b."}]})",
       "lesson.json: steps[0]: the first step needs a scene"},
      {R"({"title": "t", "steps": [{"title": "a", )" + scene + "}]}",
       "lesson.json: steps[0]: needs a caption"},
      {R"({"title": "t", "steps": [{"title": 3, "caption": "b.", )" + scene + "}]}",
       "lesson.json: steps[0].title: must be a string"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "A. B. C. D.", )" + scene + "}]}",
       "lesson.json: steps[0].caption: has 4 sentences; a caption has one to three"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "colour": 1, )" + scene + "}]}",
       "lesson.json: steps[0].colour: unknown key"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "compare": 1, )" + scene + "}]}",
       "lesson.json: steps[0].compare: a step cannot be compared with itself"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "compare": 5, )" + scene + "}]}",
       "lesson.json: steps[0].compare: step 5 does not exist (steps 1 to 1)"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "compare": "blinn", )" + scene +
           "}]}",
       "lesson.json: steps[0].compare: must be a lighting model"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "set": {"lights[": 1}, )" +
           scene + "}]}",
       "lesson.json: steps[0].set: "},
      {R"({"title": "t", "title": "u", "steps": []})", "lesson.json: "},
      // A map claim on a grid must name its tile (tile 1 by default would be a guess).
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "variants": [{"label": "x"},
          {"label": "y"}], "claims": [{"map": "n_dot_l:0", "range": [0, 1]}], )" +
           scene + "}]}",
       "lesson.json: steps[0].claims[0]: a map claim on a step of 2 tiles needs \"tile\": which "
       "one (1 to 2)"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "variants": [{"label": "x"}], )" +
           scene + "}]}",
       "lesson.json: steps[0].variants: a grid shows 2 to 4 variants, not 1"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "variants": [{"label": "x"},
           {"label": "x"}], )" +
           scene + "}]}",
       "lesson.json: steps[0].variants: two variants are labelled 'x'"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "variants": [{"label": "x"},
           {"label": "y"}], "difference": [1, 3], )" +
           scene + "}]}",
       "lesson.json: steps[0].variants: difference: variant 3 does not exist (there are 2)"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "compare": "report-exact",
           "variants": [{"label": "x"}, {"label": "y"}], )" +
           scene + "}]}",
       "lesson.json: steps[0]: has both compare and variants"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "difference": [1, 2], )" +
           scene + "}]}",
       "lesson.json: steps[0].difference: is the difference of two variants"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "claims": [{"brighter": [1, 2]}], )" +
           scene + "}]}",
       "lesson.json: steps[0].claims[0].brighter[1]: tile 2 does not exist (this step shows 1 "
       "tile)"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "claims": [{"brightest": 300}], )" +
           scene + "}]}",
       "lesson.json: steps[0].claims[0].brightest: must be 1 to 254"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "claims": [{"map": "n_dot_l:0",
           "over": "rim", "range": [0, 1]}], )" +
           scene + "}]}",
       "lesson.json: steps[0].claims[0].over: must be \"model\""},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "claims": [{"glows": 1}], )" +
           scene + "}]}",
       "lesson.json: steps[0].claims[0]: must be one of brightest, dim, brighter, map, differ, "
       "same"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "claims": [{"map": "n_dot_l:0",
           "range": [1, 0]}], )" +
           scene + "}]}",
       "lesson.json: steps[0].claims[0].range: LOW is above HIGH"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "code": [], )" + scene + "}]}",
       "lesson.json: steps[0].code: must be an array of one or two {file, part, highlight}"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "code": [{"file": "x.frag"}], )" +
           scene + "}]}",
       "lesson.json: steps[0].code[0]: needs a file and a part"},
      {R"({"title": "t", "steps": [{"title": "a", "caption": "b.",
           "code": [{"file": "x.frag", "part": "shade(); x"}], )" +
           scene + "}]}",
       "lesson.json: steps[0].code[0].part: must be a function's or a part's name"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string error = errorOf(text);
    EXPECT_EQ(error.rfind(expected, 0), 0u) << text << "\n  gave: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(Lesson, ASetOnAFieldTheSceneLacksNamesTheStep) {
  const fs::path dir = test::uniqueTempPath("phong_lesson");
  fs::create_directories(dir);
  const std::string path = (dir / "bad.json").string();
  std::ofstream(path) << R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "scene": ")"
                      << kSource << R"(/assets/scenes/report.json",
    "set": {"lights[9].enabled": false}}]})";
  std::map<std::string, ModelData> models;
  try {
    loadLessonSlides(loadLesson(path), models);
    ADD_FAILURE() << "a light past the last one was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()).rfind(path + ": steps[0].set: ", 0), 0u) << error.what();
  }
  fs::remove_all(dir);
}

// A step's code is cut from the file when the slides are loaded: the function with the comment
// above it, a `// part:` section of the report's code, and the lines that hold each highlight;
// a function or a highlight the file no longer has is refused, naming the step and the file.
TEST(Lesson, AStepsCodeIsCutFromTheFileAndAnAbsentPartIsRefused) {
  const fs::path dir = test::uniqueTempPath("phong_lesson_code");
  fs::create_directories(dir);
  const std::string frag = kSource + "/shaders/phong.frag";
  const std::string report = kSource + "/assets/report/report_code.glsl";
  const auto lesson = [&](const std::string& code) {
    const std::string path = (dir / "code.json").string();
    std::ofstream(path)
        << R"js({"title": "t", "steps": [{"title": "a", "caption": "b.", "scene": ")js" << kSource
        << R"js(/assets/scenes/report.json", "code": [)js" << code << "]}]}";
    return path;
  };
  std::map<std::string, ModelData> models;
  const std::string both = R"js({"file": ")js" + frag +
                           R"js(", "part": "attenuation", "highlight": ["C.z * d * d"]},
      {"file": ")js" + report +
                           R"js(", "part": "attenuation", "highlight": ["length (PI)"],
       "label": "the report's code as written"
})js";
  const std::vector<Slide> slides = loadLessonSlides(loadLesson(lesson(both)), models);
  ASSERT_EQ(slides.at(0).code.size(), 2u);
  const CodeExcerpt& ours = slides[0].code[0];
  EXPECT_EQ(ours.title, "phong.frag: attenuation()");
  EXPECT_EQ(ours.lines.front(), "// f_att = 1 / (c0 + c1·d + c2·d²)");  // the comment above
  EXPECT_EQ(ours.lines.back(), "}");
  EXPECT_EQ(std::count(ours.highlighted.begin(), ours.highlighted.end(), true), 1);
  const CodeExcerpt& theirs = slides[0].code[1];
  EXPECT_EQ(theirs.title, "the report's code as written: attenuation");
  EXPECT_EQ(theirs.lines.front().rfind("vec3 C = vec3 (1.0, 0.3, 0.0);", 0), 0u);
  EXPECT_EQ(theirs.lines.back(), "color+= fatt*Il*Kd*dot(N,L);");  // up to the next part
  EXPECT_TRUE(theirs.highlighted.at(2));                           // float d = length (PI);
  for (const auto& [code, says] : std::vector<std::pair<std::string, std::string>>{
           {R"js({"file": ")js" + frag + R"js(", "part": "shadeTwice"})js",
            "has no function shadeTwice() and no `// part: shadeTwice` section"},
           {R"js({"file": ")js" + frag +
                R"js(", "part": "attenuation", "highlight": ["pow(d, 2)"]})js",
            "no line of attenuation holds `pow(d, 2)` (highlight)"},
           {R"js({"file": ")js" + frag + R"js(x", "part": "attenuation"})js", "x"}}) {
    try {
      loadLessonSlides(loadLesson(lesson(code)), models);
      ADD_FAILURE() << code << " was taken";
    } catch (const Error& error) {
      const std::string what = error.what();
      EXPECT_EQ(what.rfind((dir / "code.json").string() + ": steps[0].code[0]: ", 0), 0u) << what;
      EXPECT_NE(what.find(says), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  // Where the code is optional (the viewer, inspect, render without --code), it is left out
  // and the step stays.
  const std::vector<Slide> kept = loadLessonSlides(
      loadLesson(lesson(R"js({"file": ")js" + frag + R"js(", "part": "shadeTwice"})js")), models,
      {}, StepCodeNeed::Optional);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_TRUE(kept[0].code.empty());
  fs::remove_all(dir);
}

// A scene path a lesson gets wrong is said with the step, the field and the path as resolved
// (a lesson's paths are relative to its folder), in one line.
TEST(Lesson, AMissingSceneIsSaidWithItsStepFieldAndResolvedPath) {
  const fs::path dir = test::uniqueTempPath("phong_lesson_scene");
  fs::create_directories(dir / "lessons");
  const std::string path = (dir / "lessons" / "l.json").string();
  std::ofstream(path) << R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "scene": )"
                         R"("../scenes/gone.json"}]})";
  std::map<std::string, ModelData> models;
  try {
    loadLessonSlides(loadLesson(path), models);
    ADD_FAILURE() << "a lesson whose scene is gone was read";
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_EQ(what, path + ": steps[0].scene: ../scenes/gone.json (" +
                        (dir / "scenes" / "gone.json").string() +
                        ", relative to the lesson's folder): not found");
  }
  fs::remove_all(dir);
}

// The shipped lessons show the exercise: every excerpt is cut from a file as a student or a
// course reads it, none shows the tool's machinery (the preprocessor, the light masks, the
// compiled-in lights, the term juggling of a rung), and Blinn-Phong's lobe is shown as that model
// draws the solution (its H), not as a copy.
TEST(Lesson, NoExcerptOfTheShippedLessonsShowsTheHarnessesMachinery) {
  const std::vector<std::string> machinery = {
      "#if",         "#define",    "#ifdef",         "LIGHT_COUNT", "_LIGHTS",      "mayBeOn",
      "hasSpecular", "compiledIn", "LIGHTING_MODEL", "SHOW_MAP",    "REPORT_EXACT", "CORRECTED"};
  std::map<std::string, ModelData> models;
  int excerpts = 0;
  bool blinn_h = false;
  for (const char* name : {"report.json", "models.json"}) {
    const std::vector<Slide> slides =
        loadLessonSlides(loadLesson(kSource + "/assets/lessons/" + name), models);
    for (const Slide& slide : slides) {
      for (const CodeExcerpt& excerpt : slide.code) {
        ++excerpts;
        for (const std::string& line : excerpt.lines) {
          for (const std::string& word : machinery) {
            EXPECT_EQ(line.find(word), std::string::npos)
                << name << ": " << excerpt.title << ": " << line;
          }
          if (excerpt.title.find("Blinn-Phong") != std::string::npos &&
              line.find("vec3 H = normalize(L + V);") != std::string::npos)
            blinn_h = true;
        }
      }
    }
  }
  EXPECT_GE(excerpts, 16);
  EXPECT_TRUE(blinn_h) << "Blinn-Phong's excerpt is the solution with the catalogue's edit";
}

}  // namespace
}  // namespace phong
