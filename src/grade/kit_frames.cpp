#include "grade/kit_frames.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "glsl/mistake_catalogue.h"
#include "grade/cases.h"
#include "grade/mistake_matrix.h"
#include "image/image_diff.h"
#include "scene/strict_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string casePng(const std::string& name) {
  return std::string(kKitFramesFolder) + "/cases/" + name + ".png";
}
std::string mistakePng(const std::string& mistake, const std::string& name) {
  return std::string(kKitFramesFolder) + "/mistakes/" + mistake + "/" + name + ".png";
}

// A name as a file name: the suite's and the catalogue's are letters, digits, _ and -.
bool plainName(const std::string& name) {
  return !name.empty() && name.size() <= 64 &&
         name.find_first_not_of(
             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") ==
             std::string::npos;
}

}  // namespace

std::vector<std::string> writeKitFrames(const std::string& kit_folder, const GradeJob& job) {
  const MistakeFrames drawn = drawMistakeFrames(job);
  std::map<std::string, std::string> says;
  for (const Mistake& m : readMistakeCatalogue(shaderDirectory() + "/mistakes.json")) {
    says[m.name] = m.says;
  }
  says[kReportExactName] = kReportExactSays;
  std::vector<std::string> written;
  const auto write = [&](const ImageRGBA8& frame, const std::string& relative) {
    fs::create_directories(fs::path(kit_folder + "/" + relative).parent_path());
    writePngAtomic(frame, kit_folder + "/" + relative);
    written.push_back(relative);
  };
  json index = {{"about",
                 "phong-demo grade's self-check in this kit (docs/grading.md, \"The kit\"): the "
                 "solution's frame of each case in cases/, each known mistake's where it differs "
                 "in mistakes/NAME/. Drawn by phong-demo handout; not to be edited."},
                {"width", job.width},
                {"height", job.height},
                {"tolerance", job.tolerance},
                {"max_bad_percent", job.max_bad_percent},
                {"cases", drawn.cases},
                {"mistakes", json::array()}};
  for (std::size_t c = 0; c < drawn.cases.size(); ++c) {
    if (!plainName(drawn.cases[c])) throw Error(drawn.cases[c], "is no plain case name for a kit");
    write(drawn.frames[0][c], casePng(drawn.cases[c]));
  }
  for (std::size_t a = 0; a < drawn.names.size(); ++a) {
    json changes = json::array();
    for (std::size_t c = 0; c < drawn.cases.size(); ++c) {
      const ImageRGBA8& made = drawn.frames[a + 1][c];
      if (compareImages(drawn.frames[0][c], made, job.tolerance).passes(job.max_bad_percent))
        continue;  // this case does not see the mistake: its frame is the solution's
      write(made, mistakePng(drawn.names[a], drawn.cases[c]));
      changes.push_back(drawn.cases[c]);
    }
    index["mistakes"].push_back(
        {{"name", drawn.names[a]}, {"says", says[drawn.names[a]]}, {"cases", changes}});
  }
  const std::string text = index.dump(1) + "\n";
  writeFileAtomic(kit_folder + "/" + kKitIndexFile,
                  std::vector<std::uint8_t>(text.begin(), text.end()));
  written.push_back(kKitIndexFile);
  return written;
}

KitFrames readKitFrames(const std::string& kit_folder) {
  const std::string index_path = kit_folder + "/" + kKitIndexFile;
  const json index = parseStrictJson(readFileText(index_path, 4 * kMiB, "kit files"), index_path);
  const auto bad = [&](const std::string& what) { throw Error(index_path, what); };
  KitFrames kit;
  kit.folder = kit_folder;
  try {
    kit.width = index.at("width").get<int>();
    kit.height = index.at("height").get<int>();
    kit.tolerance = index.at("tolerance").get<int>();
    kit.max_bad_percent = index.at("max_bad_percent").get<double>();
    kit.cases = index.at("cases").get<std::vector<std::string>>();
  } catch (const json::exception&) {
    bad("needs width, height, tolerance, max_bad_percent and cases: a kit from phong-demo handout");
  }
  if (kit.width < 1 || kit.height < 1 || kit.width > 4096 || kit.height > 4096) bad("a bad size");
  std::map<std::string, std::size_t> index_of;
  for (const std::string& name : kit.cases) {
    if (!plainName(name)) bad("cases: " + name + " is no case name");
    index_of[name] = kit.reference.size();
    const std::string png = kit_folder + "/" + casePng(name);
    kit.reference.push_back(readPng(png));
    if (kit.reference.back().width != kit.width || kit.reference.back().height != kit.height) {
      throw Error(png, "is not " + std::to_string(kit.width) + "x" + std::to_string(kit.height) +
                           " as kit.json says");
    }
  }
  if (!index.contains("mistakes") || !index["mistakes"].is_array()) bad("mistakes: an array");
  for (const json& entry : index["mistakes"]) {
    KitFrames::Mistake m;
    try {
      m.name = entry.at("name").get<std::string>();
      m.says = entry.at("says").get<std::string>();
      for (const std::string& name : entry.at("cases").get<std::vector<std::string>>()) {
        const auto at = index_of.find(name);
        if (at == index_of.end()) bad("mistakes: " + m.name + " names a case it has not: " + name);
        const std::string png = kit_folder + "/" + mistakePng(m.name, name);
        if (!plainName(m.name)) bad("mistakes: " + m.name + " is no mistake name");
        m.at[at->second] = readPng(png);
        if (m.at[at->second].width != kit.width || m.at[at->second].height != kit.height)
          throw Error(png, "is not the size kit.json says");
      }
    } catch (const json::exception&) {
      bad("mistakes: each needs a name, says and cases");
    }
    kit.mistakes.push_back(std::move(m));
  }
  return kit;
}

std::string kitHolding(const std::string& student) {
  std::error_code ec;
  fs::path folder = fs::absolute(student, ec).parent_path();
  for (; !folder.empty(); folder = folder.parent_path()) {
    if (fs::is_regular_file(folder / kKitIndexFile, ec)) return folder.string();
    if (folder == folder.root_path()) break;
  }
  return "";
}

}  // namespace phong
