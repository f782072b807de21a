// The lecture at every size the window takes: every step of both lessons, laid out as the window
// lays it out (viewSlide: the slide left of the docked panel, the code column beside it) at
// 1280×720, 1920×1080 and 3840×2160, UI scale 1, 1.5 and 2, the panel and the code each on and
// off. The layout (slide/slide_layout.h) is what the PNG and the window draw; here its boxes are
// checked: no two text boxes overlap, none is cut by the edge of its tile, side, band or column,
// and the caption's band covers no tile. With the panel off the window's slide is `render
// --captions --code`'s (viewer_slide_test), so the headless slides are checked too.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "slide/slide_layout.h"
#include "text/burned_text.h"
#include "viewer/panel.h"
#include "viewer/view_regions.h"
#include "viewer/viewer_state.h"

namespace phong {
namespace {

struct WindowSize {
  int width, height;
};

// The slide's area as the viewer takes it (viewer_frame.cpp's slideArea): left of the docked
// panel, never under a quarter of the window.
PixelSize slideAreaOf(WindowSize window, float ui_scale, bool panel) {
  PixelSize area{window.width, window.height};
  if (panel) {
    const int left = int(dockedPanelLeft(float(window.width), ui_scale));
    area.width = std::clamp(left, window.width / 4, window.width);
  }
  return area;
}

struct LessonFindings {
  std::vector<std::string> findings;
  int layouts = 0, boxes = 0;
};

LessonFindings findingsOfLesson(const std::string& path) {
  std::map<std::string, ModelData> models;
  ViewerState state;
  state.lesson = loadViewerLesson(path, {}, models);
  LessonFindings out;
  std::vector<std::string>& findings = out.findings;
  const int steps = int(state.lesson->slides.size());
  for (int step = 0; step < steps; ++step) {
    goToStep(state, step);
    for (const WindowSize window : {WindowSize{1280, 720}, {1920, 1080}, {3840, 2160}}) {
      for (const float ui_scale : {1.0f, 1.5f, 2.0f}) {
        for (const bool panel : {true, false}) {
          for (const bool code : {true, false}) {
            state.show_panel = panel;
            state.show_code = code;
            const PixelSize area = slideAreaOf(window, ui_scale, panel);
            const Slide slide = viewSlide(state, area);
            const SlideLayout layout = layOutSlide(slide, viewLegend(state, 255), 255);
            ++out.layouts;
            out.boxes += int(layout.boxes.size());
            char where[160];
            std::snprintf(where, sizeof where, "step %d at %dx%d, UI scale %.1f, panel %s, code %s",
                          step + 1, window.width, window.height, double(ui_scale),
                          panel ? "on" : "off", code ? "on" : "off");
            for (const std::string& finding : layoutFindings(layout)) {
              findings.push_back(std::string(where) + ": " + finding);
            }
            if (slide.code_width > 0 && layout.code_line_px < 10) {
              findings.push_back(std::string(where) + ": the code at " +
                                 std::to_string(layout.code_line_px) + " px");
            }
          }
        }
      }
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (std::size_t i = 0; i < std::min<std::size_t>(lines.size(), 40); ++i) {
    out += lines[i] + "\n";
  }
  if (lines.size() > 40) out += "... and " + std::to_string(lines.size() - 40) + " more\n";
  return out;
}

TEST(SlideLayout, EveryStepOfTheReportLessonAtEverySize) {
  const LessonFindings found = findingsOfLesson(PHONG_SOURCE_DIR "/assets/lessons/report.json");
  EXPECT_EQ(found.layouts, 10 * 36);  // 10 steps, 3 sizes × 3 scales × panel × code
  EXPECT_GT(found.boxes, 3 * found.layouts);
  EXPECT_TRUE(found.findings.empty()) << found.findings.size() << " findings:\n"
                                      << joined(found.findings);
}

TEST(SlideLayout, EveryStepOfTheModelsLessonAtEverySize) {
  const LessonFindings found = findingsOfLesson(PHONG_SOURCE_DIR "/assets/lessons/models.json");
  EXPECT_EQ(found.layouts, 6 * 36);
  EXPECT_GT(found.boxes, 2 * found.layouts);
  EXPECT_TRUE(found.findings.empty()) << found.findings.size() << " findings:\n"
                                      << joined(found.findings);
}

// The checks themselves can fail: a label wider than its tile is fitted, not left to run over;
// two boxes placed over each other, a box past its tile and a tile under the band are found.
TEST(SlideLayout, TheFindingsCatchWhatTheyNameAndLabelsAreFitted) {
  Slide slide;
  slide.scene.render.width = 400;
  slide.scene.render.height = 300;
  for (int i = 0; i < 4; ++i) slide.variants.push_back(slide.scene);
  slide.variant_labels = {"a label far too long to stand in a tile two hundred pixels wide", "b",
                          "c", "d"};
  slide.title = "Title";
  slide.caption = "A caption.";
  SlideLayout layout = layOutSlide(slide, std::nullopt, 0);
  EXPECT_TRUE(layoutFindings(layout).empty()) << joined(layoutFindings(layout));
  ASSERT_FALSE(layout.boxes.empty());
  const SlideBox& first = layout.boxes.front();
  EXPECT_LE(first.box.x + first.box.width, layout.tiles[0].frame.width);
  EXPECT_NE(first.texts[0].text.find("…"), std::string::npos) << first.texts[0].text;

  SlideLayout broken = layout;
  broken.boxes[1].box = broken.boxes[0].box;  // b's label over a's
  broken.boxes[2].box.width += 1000;          // c's past its tile
  broken.tiles[0].frame.height += 1000;       // tile 1 under the caption's band
  const std::vector<std::string> findings = layoutFindings(broken);
  const auto said = [&](const std::string& part) {
    return std::any_of(findings.begin(), findings.end(), [&](const std::string& line) {
      return line.find(part) != std::string::npos;
    });
  };
  EXPECT_TRUE(said("overlaps")) << joined(findings);
  EXPECT_TRUE(said("is cut")) << joined(findings);
  EXPECT_TRUE(said("the caption's band")) << joined(findings);
}

}  // namespace
}  // namespace phong
