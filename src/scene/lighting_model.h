// The lighting model (docs/lighting.md) is two questions: which rung of the shading ladder a
// course climbs (flat, Gouraud, Phong, Blinn-Phong), and whose code sums the terms: the corrected
// model's, or the report's code as written (a teaching aid). The report's code is a Phong model
// with its slips: the code axis exists on the phong rung alone.
//
// Each rung and each code is listed once, in the tables below: their names (files, the command
// line), the help text, the viewer panel's entries and formulas, and the ladder's order
// (Shift+M). Everything else is derived from them. Plain data: no GL, no UI.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

enum class Rung { Flat, Gouraud, Phong, BlinnPhong };
enum class Code { Corrected, Report };

struct LightingModel {
  Rung rung = Rung::Phong;
  Code code = Code::Corrected;
};
constexpr bool operator==(LightingModel a, LightingModel b) {
  return a.rung == b.rung && a.code == b.code;
}
constexpr bool operator!=(LightingModel a, LightingModel b) { return !(a == b); }
constexpr bool operator<(LightingModel a, LightingModel b) {
  return a.rung != b.rung ? a.rung < b.rung : a.code < b.code;
}

// The one rung with a code axis: the report's code is a Phong model.
constexpr Rung kCodeAxisRung = Rung::Phong;
// False for the report's code on another rung: no model (validateScene refuses it).
constexpr bool isDefined(LightingModel m) {
  return m.code == Code::Corrected || m.rung == kCodeAxisRung;
}

struct LightingRung {
  Rung rung;
  const char* name;     // `lighting_model`, --lighting-model; the panel's label, Shift+M's
  const char* help;     // what --help says of it
  const char* formula;  // the panel's: what it sums
};

// The ladder, in the order a course climbs it.
inline constexpr LightingRung kLightingRungs[] = {
    {Rung::Flat, "flat", "one normal per face",
     "Flat: the Phong sum with one normal per face\n"
     "N = normalize(dP/dx × dP/dy), the face's own, not the interpolated one"},
    {Rung::Gouraud, "gouraud", "the sum at the vertices, interpolated",
     "Gouraud: the Phong sum at the vertices, interpolated\n"
     "I = Ke + Kd·lerp(Ia + Σ f_att·s·Il·max(N·L, 0)) + lerp(Σ f_att·s·Is·Ks·max(R·V, 0)^α)\n"
     "a highlight between vertices is lost or smeared along the triangle"},
    {Rung::Phong, "phong", "per pixel; the default",
     "I = Ia·Ka + Ke + Σ over lights of f_att · s · (Il·Kd·max(N·L, 0) + Is·Ks·max(R·V, 0)^α)\n"
     "f_att = 1 / (c0 + c1·d + c2·d²), d = |Lpos − P|: light to fragment\n"
     "directional: f_att = 1, s = 1\n"
     "spot: s = ((cos θ − cos ε) / (1 − cos ε))^n inside the cone (θ: angle from the axis D)"},
    {Rung::BlinnPhong, "blinn-phong", "the lobe max(N·H, 0)^α",
     "Blinn-Phong: the Phong sum with the lobe around N\n"
     "spec = max(N·H, 0)^α, H = normalize(L + V), where N·L > 0\n"
     "its highlight is wider at one α: about α·4 matches Phong's size"},
};

struct LightingCode {
  Code code;
  // On the code axis's rung a model is named by its code: "corrected" (what files write for the
  // default) or "report-exact". Any name is read as well as the rung's ("phong").
  const char* name;
  const char* help;
  const char* formula;  // nullptr: the rung's
};

// The corrected code first: the default.
inline constexpr LightingCode kLightingCodes[] = {
    {Code::Corrected, "corrected", "", nullptr},
    {Code::Report, "report-exact", "the report's code as written, a Phong model",
     "The report's code as written (a teaching aid):\n"
     "d = |Lpos|: eye to light, so f_att is the same over the whole surface\n"
     "N·L is not clamped: a light behind a face subtracts colour\n"
     "the directional light is attenuated too\n"
     "spot: s · Il · Kd, with neither N·L nor f_att; axis D = eye → light"},
};

// Its name in files and on the command line: "flat", "corrected", "report-exact", ...
const char* toString(LightingModel model);
// The model of that name: a rung's ("phong" too), or a code's, on the code axis's rung.
std::optional<LightingModel> lightingModelFromName(std::string_view name);
// "flat, gouraud, phong (also: corrected), blinn-phong or report-exact": the names, for errors.
std::string lightingModelNames();
// The names, each with what it is, for --help.
std::string lightingModelHelp();

// Every model, in Shift+M's order and the panel's: each rung (the corrected code), then the
// other codes on the code axis's rung.
const std::vector<LightingModel>& lightingLadder();
// Its entry there: the rung's name ("phong"), or the code's where it is not the default.
const char* lightingModelTitle(LightingModel model);
// "flat, gouraud, phong, blinn-phong, report-exact": the ladder's titles, in order.
const char* lightingLadderText();
// What the model sums, for the panel.
const char* lightingFormula(LightingModel model);

// The label of one side of a comparison with `other`: where both have one code, the rung's
// title ("blinn-phong" | "phong"); else the model's name ("corrected" | "report-exact").
const char* comparisonLabel(LightingModel side, LightingModel other);

// Why `model` is no model ("" when it is one): the report's code on another rung.
std::string lightingModelProblem(LightingModel model);

}  // namespace phong
