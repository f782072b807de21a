#include "scene/lighting_model.h"

namespace phong {
namespace {

const LightingRung& rungEntry(Rung rung) {
  for (const LightingRung& entry : kLightingRungs) {
    if (entry.rung == rung) return entry;
  }
  return kLightingRungs[0];  // unreachable: every rung is in the table
}

const LightingCode& codeEntry(Code code) {
  for (const LightingCode& entry : kLightingCodes) {
    if (entry.code == code) return entry;
  }
  return kLightingCodes[0];
}

constexpr Code kDefaultCode = kLightingCodes[0].code;

// "a, b, c or d", each entry as `item` writes it.
template <typename Item>
std::string listed(const std::vector<LightingModel>& models, const char* last, Item item) {
  std::string out;
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (i > 0) out += i + 1 == models.size() ? last : ", ";
    out += item(models[i]);
  }
  return out;
}

// A rung's second name: the code axis's rung is also read as its default code ("corrected").
std::string alsoNamed(LightingModel model) {
  return model.rung == kCodeAxisRung && model.code == kDefaultCode
             ? std::string("also: ") + codeEntry(kDefaultCode).name
             : "";
}

}  // namespace

const char* toString(LightingModel model) {
  return model.rung == kCodeAxisRung ? codeEntry(model.code).name : rungEntry(model.rung).name;
}

std::optional<LightingModel> lightingModelFromName(std::string_view name) {
  for (const LightingRung& entry : kLightingRungs) {
    if (name == entry.name) return LightingModel{entry.rung, kDefaultCode};
  }
  for (const LightingCode& entry : kLightingCodes) {
    if (name == entry.name) return LightingModel{kCodeAxisRung, entry.code};
  }
  return std::nullopt;
}

const std::vector<LightingModel>& lightingLadder() {
  static const std::vector<LightingModel> ladder = [] {
    std::vector<LightingModel> out;
    for (const LightingRung& entry : kLightingRungs) out.push_back({entry.rung, kDefaultCode});
    for (const LightingCode& entry : kLightingCodes) {
      if (entry.code != kDefaultCode) out.push_back({kCodeAxisRung, entry.code});
    }
    return out;
  }();
  return ladder;
}

const char* lightingModelTitle(LightingModel model) {
  return model.code == kDefaultCode ? rungEntry(model.rung).name : codeEntry(model.code).name;
}

std::string lightingModelNames() {
  return listed(lightingLadder(), " or ", [](LightingModel model) {
    const std::string also = alsoNamed(model);
    return lightingModelTitle(model) + (also.empty() ? "" : " (" + also + ")");
  });
}

std::string lightingModelHelp() {
  return listed(lightingLadder(), " or ", [](LightingModel model) {
    const std::string also = alsoNamed(model);
    const char* help =
        model.code == kDefaultCode ? rungEntry(model.rung).help : codeEntry(model.code).help;
    return lightingModelTitle(model) + (" (" + (also.empty() ? "" : also + "; ") + help + ")");
  });
}

const char* lightingLadderText() {
  static const std::string text =
      listed(lightingLadder(), ", ", [](LightingModel model) { return lightingModelTitle(model); });
  return text.c_str();
}

const char* lightingFormula(LightingModel model) {
  const char* code = codeEntry(model.code).formula;
  return code != nullptr ? code : rungEntry(model.rung).formula;
}

const char* comparisonLabel(LightingModel side, LightingModel other) {
  return side.code == other.code ? lightingModelTitle(side) : toString(side);
}

std::string lightingModelProblem(LightingModel model) {
  if (isDefined(model)) return "";
  return std::string(codeEntry(model.code).name) + " is the report's code, a " +
         rungEntry(kCodeAxisRung).name + " model: there is no " + rungEntry(model.rung).name +
         " with it";
}

}  // namespace phong
