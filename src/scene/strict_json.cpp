#include "scene/strict_json.h"

#include <set>
#include <vector>

#include "util/error.h"
#include "util/limits.h"
#include "util/text.h"

namespace phong {
namespace {

using nlohmann::json;

// Where the parser is: the keys and array indices leading to the value being read.
class PathTracker {
 public:
  // nlohmann's parser callback: called for every event, in document order.
  bool onEvent(int depth, json::parse_event_t event, const json& parsed) {
    // `depth` is that of the container opening (0 for the top level): refused before it is
    // built, as nlohmann's serializer recurses once per level.
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth) {
      throw TooDeep{printable(path(), false)};
    }
    switch (event) {
      case json::parse_event_t::object_start:
        frames_.push_back({false, "", 0, {}});
        break;
      case json::parse_event_t::array_start:
        frames_.push_back({true, "", 0, {}});
        break;
      case json::parse_event_t::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second) throw DuplicateKey{path()};
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        finishedValue();
        break;
      case json::parse_event_t::value:
        finishedValue();
        break;
    }
    return true;
  }

  // "camera.fov_y_deg", "lights[2].position[1]"; "" at the top level.
  std::string path() const {
    std::string out;
    for (const Frame& frame : frames_) {
      if (frame.array) {
        out += "[" + std::to_string(frame.index) + "]";
      } else if (!frame.key.empty()) {
        out += (out.empty() ? "" : ".") + printable(frame.key, false);
      }
    }
    return out;
  }

  struct DuplicateKey {
    std::string path;
  };
  struct TooDeep {
    std::string path;
  };
  struct TooLong {
    std::string path;
  };

 private:
  struct Frame {
    bool array;
    std::string key;  // objects: the key whose value is being read
    int index;        // arrays: values finished so far, so the index of the one being read
    std::set<std::string> keys;
  };

  void finishedValue() {
    if (!frames_.empty() && frames_.back().array) {
      // Refused as it grows: nlohmann's callback parser takes time quadratic in the length of
      // an array of objects (a 100 001-step lesson took 9 s to be refused).
      if (++frames_.back().index > kMaxJsonArrayItems) throw TooLong{printable(path(), false)};
    }
  }

  std::vector<Frame> frames_;
};

// nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 5: ..." without
// the bracket.
std::string withoutTag(const std::string& what) {
  const auto bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

}  // namespace

json parseStrictJson(const std::string& text, const std::string& file) {
  PathTracker tracker;
  try {
    return json::parse(text, [&tracker](int depth, json::parse_event_t event, json& parsed) {
      return tracker.onEvent(depth, event, parsed);
    });
  } catch (const PathTracker::DuplicateKey& duplicate) {
    throw Error(file, duplicate.path + ": key given twice");
  } catch (const PathTracker::TooLong& long_array) {
    throw Error(file, (long_array.path.empty() ? "" : long_array.path + ": ") +
                          "an array of more than " + std::to_string(kMaxJsonArrayItems) + " items");
  } catch (const PathTracker::TooDeep& deep) {
    throw JsonTooDeep(file, (deep.path.empty() ? "" : deep.path + ": ") +
                                "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                                " levels");
  } catch (const json::out_of_range& e) {
    // 406: a number beyond double (1e309): nlohmann refuses it while the path is known.
    const std::string path = tracker.path();
    throw Error(file, (path.empty() ? "" : path + ": ") + "number out of range");
  } catch (const json::exception& e) {
    throw Error(file, "invalid JSON: " + withoutTag(e.what()));
  }
}

}  // namespace phong
