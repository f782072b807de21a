#include "grade/mutants.h"

#include <algorithm>
#include <map>
#include <set>

#include "glsl/glsl_tokens.h"

namespace phong {
namespace {

using Tokens = std::vector<GlslToken>;

// Values a student could write one for another: the same kind, the same GLSL type.
const std::vector<std::vector<std::string>> kSwapGroups = {
    {"L", "V", "N", "P", "R", "D"},  // directions and the point
    {"Kd", "Ks", "Ke", "ambient", "light.diffuse", "light.specular"},
};

// The term switches and a light's own switch: a condition made of one is a switch a student
// can ignore.
const std::set<std::string> kSwitches = {"useAmbient", "useDiffuse", "useSpecular", "useEmissive",
                                         "light.enabled"};
const std::set<std::string> kTypes = {"float", "int",  "bool",  "vec2", "vec3",
                                      "vec4",  "mat4", "Light", "void"};
const std::set<std::string> kKeywords = {"if", "for", "while", "return", "else"};

struct Span {
  std::size_t begin, end;  // tokens [begin, end]
};

std::size_t openingToken(const Tokens& t, std::size_t close) {
  const std::string& c = t[close].text;
  const std::string o = c == ")" ? "(" : c == "]" ? "[" : "{";
  int depth = 0;
  for (std::size_t i = close + 1; i-- > 0;) {
    if (t[i].text == c) ++depth;
    if (t[i].text == o && --depth == 0) return i;
  }
  return 0;
}

// The last token of the primary expression that starts at i: a name with its call, index and
// fields, a number, a bracketed expression; a unary sign goes with what follows it.
std::size_t primaryEnd(const Tokens& t, std::size_t i) {
  if (i >= t.size()) return t.size() - 1;
  if (t[i].text == "-" || t[i].text == "!") return primaryEnd(t, i + 1);
  std::size_t j = i;
  if (t[i].text == "(") {
    j = closingToken(t, i);
  } else if (t[i].name && j + 1 < t.size() && t[j + 1].text == "(") {
    j = closingToken(t, j + 1);
  }
  while (j + 2 < t.size()) {
    if (t[j + 1].text == "[") {
      j = closingToken(t, j + 1);
    } else if (t[j + 1].text == "." && t[j + 2].name) {
      j += 2;
    } else {
      break;
    }
  }
  return std::min(j, t.size() - 1);
}

// The first token of the primary expression that ends at j.
std::size_t primaryBegin(const Tokens& t, std::size_t j) {
  std::size_t i = j;
  while (true) {
    if (t[i].text == ")" || t[i].text == "]") {
      const bool index = t[i].text == "]";
      i = openingToken(t, i);
      if (i > 0 && t[i - 1].name && !kKeywords.count(t[i - 1].text)) --i;  // a call
      if (index && i > 0) continue;
    }
    if (i >= 2 && t[i - 1].text == ".") {
      i -= 2;
      continue;
    }
    if (i >= 1 && t[i - 1].text == "]") {
      i = i - 1;
      continue;
    }
    return i;
  }
}

bool multiplicative(const std::string& s) { return s == "*" || s == "/"; }

std::size_t termBegin(const Tokens& t, std::size_t j) {
  std::size_t i = primaryBegin(t, j);
  while (i >= 2 && multiplicative(t[i - 1].text)) i = primaryBegin(t, i - 2);
  return i;
}

std::size_t termEnd(const Tokens& t, std::size_t i) {
  std::size_t j = primaryEnd(t, i);
  while (j + 2 < t.size() && multiplicative(t[j + 1].text)) j = primaryEnd(t, j + 2);
  return j;
}

// A '-' or '+' with an operand on its left (a name, a number, a closed bracket).
bool binaryAt(const Tokens& t, std::size_t k) {
  if (k == 0) return false;
  const GlslToken& p = t[k - 1];
  return (p.name && !kKeywords.count(p.text)) || p.number || p.text == ")" || p.text == "]";
}

// A function's body.
struct Function {
  std::string name;
  std::size_t first = 0, last = 0;  // the tokens of its body, between its braces
};

std::vector<Function> findFunctions(const Tokens& t) {
  std::vector<Function> out;
  int depth = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i].text == "{") ++depth;
    if (t[i].text == "}") --depth;
    if (depth != 0 || !t[i].name || t[i + 1].text != "(" || i == 0 || !kTypes.count(t[i - 1].text))
      continue;
    const auto& wanted = mutatedFunctions();
    if (std::find(wanted.begin(), wanted.end(), t[i].text) == wanted.end()) continue;
    const std::size_t close = closingToken(t, i + 1);
    if (close + 1 >= t.size() || t[close + 1].text != "{") continue;
    Function f;
    f.name = t[i].text;
    f.first = close + 2;
    f.last = closingToken(t, close + 1) - 1;
    out.push_back(f);
  }
  return out;
}

// The condition of the ternary whose '?' is at q: back to the '=', '(', ',' or 'return' before.
std::size_t conditionBegin(const Tokens& t, std::size_t q) {
  int depth = 0;
  for (std::size_t i = q; i-- > 0;) {
    const std::string& s = t[i].text;
    if (s == ")" || s == "]") ++depth;
    if (s == "(" || s == "[") {
      if (depth == 0) return i + 1;
      --depth;
    }
    if (depth == 0 && (s == "=" || s == "," || s == "return" || s == "?" || s == ":" || s == ";" ||
                       s == "{" || s == "+=" || s == "&&" || s == "||")) {
      return i + 1;
    }
  }
  return 0;
}

// The ternary's arms: [q+1, colon-1] and [colon+1, end].
bool ternaryArms(const Tokens& t, std::size_t q, std::size_t* colon, std::size_t* end) {
  int depth = 0;
  *colon = 0;
  for (std::size_t i = q + 1; i < t.size(); ++i) {
    const std::string& s = t[i].text;
    if (s == "(" || s == "[") ++depth;
    if (s == ")" || s == "]" || s == ";" || s == ",") {
      if (depth == 0 || s == ";") {
        *end = i - 1;
        return *colon != 0;
      }
      if (s != ",") --depth;
    }
    if (depth == 0 && s == ":" && *colon == 0) *colon = i;
  }
  return false;
}

class Generator {
 public:
  Generator(const std::string& source) : source_(source), t_(tokenizeGlsl(source)) {}

  std::vector<Mutant> run() {
    std::vector<Function> functions = findFunctions(t_);
    for (Function& f : functions) {
      f_ = &f;
      visible_.clear();
      for (std::size_t i = f.first - 1; i-- > 0 && t_[i].text != "{" && t_[i].text != "}";) {
        visible_.insert(item(i));  // the parameters
      }
      for (std::size_t i = f.first; i <= f.last; ++i) visible_.insert(item(i));
      for (std::size_t i = f.first; i <= f.last; ++i) at(i);
    }
    return std::move(out_);
  }

 private:
  // "light.Il" for the field's token and its base; a plain name; "" for anything else.
  std::string item(std::size_t i) const {
    if (!t_[i].name) return "";
    if (t_[i].after_dot) return i >= 2 ? t_[i - 2].text + "." + t_[i].text : "";
    if (i + 1 < t_.size() && (t_[i + 1].text == "." || t_[i + 1].text == "(")) return "";
    return t_[i].text;
  }

  // Tokens [s.begin, s.end] replaced by `text`.
  void add(const std::string& op, Span s, const std::string& text) {
    if (s.begin > s.end || s.end > f_->last || s.begin < f_->first) return;
    MistakeEdit edit{t_[s.begin].begin, t_[s.end].end, text};
    if (source_.compare(edit.begin, edit.end - edit.begin, text) == 0) return;
    std::string result = source_;
    result.replace(edit.begin, edit.end - edit.begin, text);
    if (!made_.insert(result).second) return;
    Mutant m;
    m.op = op;
    m.function = f_->name;
    m.edit = edit;
    m.before = source_.substr(edit.begin, edit.end - edit.begin);
    m.line = 1 + int(std::count(source_.begin(), source_.begin() + long(edit.begin), '\n'));
    const std::size_t line_start = source_.rfind('\n', edit.begin == 0 ? 0 : edit.begin - 1);
    const std::size_t from = line_start == std::string::npos ? 0 : line_start + 1;
    m.column = int(edit.begin - from) + 1;
    const std::string place = op + "@" + std::to_string(m.line) + ":" + std::to_string(m.column);
    m.id = place + "/" + std::to_string(++ordinal_[place]);
    std::size_t line_end = source_.find('\n', edit.end);
    if (line_end == std::string::npos) line_end = source_.size();
    m.line_before = trimmed(source_.substr(from, line_end - from));
    const std::size_t after_end = line_end + text.size() - (edit.end - edit.begin);
    m.line_after = trimmed(result.substr(from, after_end - from));
    out_.push_back(std::move(m));
  }
  void remove(const std::string& op, Span s) { add(op, s, ""); }

  static std::string trimmed(const std::string& s) {
    std::string out;
    bool space = false;
    for (char c : s) {
      if (c == '\n' || c == ' ' || c == '\t') {
        space = !out.empty();
      } else {
        if (space) out += ' ';
        out += c;
        space = false;
      }
    }
    return out;
  }

  std::string text(Span s) const {
    return source_.substr(t_[s.begin].begin, t_[s.end].end - t_[s.begin].begin);
  }

  void at(std::size_t i) {
    const GlslToken& tok = t_[i];
    const std::string& s = tok.text;
    swaps(i);
    if (s == "normalize" && t_[i + 1].text == "(") {
      const std::size_t close = closingToken(t_, i + 1);
      add("drop_normalize", {i, close}, "(" + text({i + 2, close - 1}) + ")");
    }
    if ((s == "max" || s == "clamp") && t_[i + 1].text == "(") {
      const std::size_t close = closingToken(t_, i + 1);
      std::size_t comma = i + 2;
      while (comma < close && t_[comma].text != ",") comma = primaryEnd(t_, comma) + 1;
      if (comma < close) add("drop_clamp", {i, close}, "(" + text({i + 2, comma - 1}) + ")");
    }
    signs(i);
    if (multiplicative(s)) {
      if (s == "*") remove("drop_factor", {primaryBegin(t_, i - 1), i});
      remove("drop_factor", {i, primaryEnd(t_, i + 1)});
      add("operator", {i, i}, s == "*" ? "/" : "*");
    }
    if ((s == "+" || s == "-") && binaryAt(t_, i)) {
      remove("drop_term", {termBegin(t_, i - 1), i});
      remove("drop_term", {i, termEnd(t_, i + 1)});
      add("operator", {i, i}, s == "+" ? "-" : "+");
    }
    if (s == "+=") {
      add("operator", {i, i}, "-=");
      add("operator", {i, i}, "=");
    }
    comparisons(i);
    if (tok.number || s == "true" || s == "false") constants(i);
    squares(i);
    scales(i);
    statements(i);
    conditions(i);
  }

  void swaps(std::size_t i) {
    const std::string it = item(i);
    if (it.empty() || (i > 0 && kTypes.count(t_[i - 1].text))) return;  // not a declaration
    if (i + 1 < t_.size() && t_[i + 1].text == "=") return;             // nor an assignment
    const std::size_t first = t_[i].after_dot ? i - 2 : i;
    for (const auto& group : kSwapGroups) {
      if (std::find(group.begin(), group.end(), it) == group.end()) continue;
      for (const std::string& other : group) {
        if (other != it && visible_.count(other)) add("swap", {first, i}, other);
      }
    }
  }

  void signs(std::size_t i) {
    const std::string& s = t_[i].text;
    if (s == "-" && !binaryAt(t_, i)) remove("sign", {i, i});
    // A direction passed to dot() or reflect() turned round.
    const std::string it = item(i);
    if (it.empty() || i < 2) return;
    const std::size_t first = t_[i].after_dot ? i - 2 : i;
    const std::string& before = t_[first - 1].text;
    const std::string& after = t_[i + 1].text;
    if ((before == "(" || before == ",") && (after == "," || after == ")") &&
        std::find(kSwapGroups[0].begin(), kSwapGroups[0].end(), it) != kSwapGroups[0].end()) {
      add("sign", {first, i}, "-" + it);
    }
  }

  void comparisons(std::size_t i) {
    static const std::map<std::string, std::vector<std::string>> kChanges = {
        {">", {">=", "<"}}, {">=", {">"}},  {"<", {"<=", ">"}}, {"<=", {"<"}},
        {"==", {"!="}},     {"!=", {"=="}}, {"&&", {"||"}},     {"||", {"&&"}}};
    const auto change = kChanges.find(t_[i].text);
    if (change != kChanges.end()) {
      for (const std::string& to : change->second) add("comparison", {i, i}, to);
    }
    if (t_[i].text == "!") remove("comparison", {i, i});
  }

  void constants(std::size_t i) {
    const std::string& s = t_[i].text;
    if (s == "true" || s == "false") return add("constant", {i, i}, s == "true" ? "false" : "true");
    if (s == "0.0") return add("constant", {i, i}, "1.0");
    if (s == "1.0") {
      add("constant", {i, i}, "0.0");
      return add("constant", {i, i}, "2.0");
    }
    if (s == "0") return add("constant", {i, i}, "1");
    add("constant", {i, i}, "(2.0 * " + s + ")");
  }

  // d·d for d, and d for d·d, of a float the function declares.
  void squares(std::size_t i) {
    const std::string it = item(i);
    if (it.empty() || t_[i].after_dot || !floats().count(it)) return;
    if (kTypes.count(t_[i - 1].text) || t_[i + 1].text == "=") return;
    if (t_[i + 1].text == "*" && t_[i + 2].text == it) {
      return add("square", {i, i + 2}, it);
    }
    if (t_[i - 1].text == "*" && t_[i - 2].text == it) return;  // the second d of d * d
    add("square", {i, i}, "(" + it + " * " + it + ")");
  }

  // A float value doubled: 2·α for α, 2·n for n.
  void scales(std::size_t i) {
    const std::string it = item(i);
    if (it.empty() || (!floats().count(it) && it != "shininess" && it != "light.exponent")) return;
    if (kTypes.count(t_[i - 1].text) || t_[i + 1].text == "=") return;
    add("scale", {t_[i].after_dot ? i - 2 : i, i}, "(2.0 * " + it + ")");
  }

  std::set<std::string> floats() const {
    std::set<std::string> out;
    for (std::size_t i = f_->first - 1; i-- > 0 && t_[i].text != "}" && t_[i].text != ";";) {
      if (t_[i].text == "float" && t_[i + 1].name) out.insert(t_[i + 1].text);
    }
    for (std::size_t i = f_->first; i < f_->last; ++i) {
      if (t_[i].text == "float" && t_[i + 1].name) out.insert(t_[i + 1].text);
    }
    return out;
  }

  // A statement removed: an assignment, a `continue`, an `if` and what it guards.
  void statements(std::size_t i) {
    const std::string& prev = t_[i - 1].text;
    if (prev != ";" && prev != "{" && prev != "}" && prev != ")") return;
    if (prev == ")" && openingToken(t_, i - 1) > 0 &&
        t_[openingToken(t_, i - 1) - 1].text == "for") {
      return;  // a for loop's body: its statement is the loop's own
    }
    if (t_[i].text == "if") {
      const std::size_t close = closingToken(t_, i + 1);
      std::size_t end = close + 1;
      if (t_[end].text == "{") {
        end = closingToken(t_, end);
      } else {
        while (end <= f_->last && t_[end].text != ";") ++end;
      }
      remove("drop_statement", {i, end});
      return;
    }
    if (t_[i].text == "continue" || (item(i) != "" && !kTypes.count(t_[i].text) &&
                                     (t_[i + 1].text == "=" || t_[i + 1].text == "+="))) {
      std::size_t end = i;
      while (end <= f_->last && t_[end].text != ";") ++end;
      remove("drop_statement", {i, end});
    }
  }

  // A guard removed: an `if`'s condition, one of its `&&` conjuncts, a ternary's choice.
  void conditions(std::size_t i) {
    const std::string& s = t_[i].text;
    if (s == "if") {
      const std::size_t close = closingToken(t_, i + 1);
      const std::string condition = text({i + 2, close - 1});
      add(kSwitches.count(condition) ? "ignore_switch" : "drop_condition", {i, close}, "");
      // Each conjunct of a top-level &&.
      std::vector<std::size_t> ands;
      int depth = 0;
      for (std::size_t k = i + 2; k < close; ++k) {
        if (t_[k].text == "(") ++depth;
        if (t_[k].text == ")") --depth;
        if (depth == 0 && t_[k].text == "&&") ands.push_back(k);
      }
      std::size_t from = i + 2;
      for (std::size_t n = 0; n <= ands.size() && !ands.empty(); ++n) {
        const std::size_t to = n < ands.size() ? ands[n] - 1 : close - 1;
        const std::string conjunct = text({from, to});
        const std::string op = kSwitches.count(conjunct) ? "ignore_switch" : "drop_condition";
        if (n < ands.size()) {
          remove(op, {from, ands[n]});
        } else {
          remove(op, {ands[n - 1], to});
        }
        from = to + 2;
      }
    }
    if (s == "?") {
      const std::size_t begin = conditionBegin(t_, i);
      std::size_t colon = 0, end = 0;
      if (!ternaryArms(t_, i, &colon, &end)) return;
      const std::string condition = text({begin, i - 1});
      const std::string op = kSwitches.count(condition) ? "ignore_switch" : "drop_condition";
      add(op, {begin, end}, "(" + text({i + 1, colon - 1}) + ")");
      add("drop_condition", {begin, end}, "(" + text({colon + 1, end}) + ")");
    }
  }

  const std::string& source_;
  Tokens t_;
  Function* f_ = nullptr;
  std::set<std::string> visible_;
  std::set<std::string> made_;
  std::map<std::string, int> ordinal_;
  std::vector<Mutant> out_;
};

}  // namespace

const std::vector<MutationOperator>& mutationOperators() {
  static const std::vector<MutationOperator> kOperators = {
      {"swap", "a colour or direction written for another of its kind (Is for Il, V for L)"},
      {"drop_normalize", "normalize() left out"},
      {"sign", "a sign turned: -L written L, L written -L"},
      {"drop_clamp", "max(x, 0) or clamp() left out"},
      {"drop_factor", "a factor of a product left out (f_att, s, N·L, Kd)"},
      {"drop_term", "a term of a sum left out"},
      {"operator", "an arithmetic operator changed (* for /, - for +, = for +=)"},
      {"comparison", "a comparison or logical operator changed (>= for >, || for &&)"},
      {"constant", "a constant changed (0 for 1, true for false)"},
      {"square", "d·d written for d, or d for d·d"},
      {"scale", "a value doubled (2·α for α)"},
      {"drop_statement", "a statement left out (a guard and what it guards, an assignment)"},
      {"drop_condition", "a condition left out (an if's guard, a ternary's choice)"},
      {"ignore_switch", "a term switch or a light's enabled ignored"},
  };
  return kOperators;
}

const std::vector<std::string>& mutatedFunctions() {
  static const std::vector<std::string> kFunctions = {
      "attenuation", "spotFalloff", "toLight",      "lightAttenuation",
      "lightSpot",   "diffuseTerm", "specularTerm", "shade"};
  return kFunctions;
}

std::string Mutant::says() const {
  const auto shorten = [](std::string s) {
    for (char& c : s) {
      if (c == '\n' || c == '\t') c = ' ';
    }
    std::string out;
    for (char c : s) {
      if (!(c == ' ' && !out.empty() && out.back() == ' ')) out += c;
    }
    return out.size() > 60 ? out.substr(0, 57) + "..." : out;
  };
  if (edit.text.empty()) return shorten(before) + " left out";
  return shorten(before) + " written " + shorten(edit.text);
}

std::vector<Mutant> generateMutants(const std::string& source) { return Generator(source).run(); }

std::string applyMutant(const Mutant& mutant, const std::string& source) {
  std::string out = source;
  out.replace(mutant.edit.begin, mutant.edit.end - mutant.edit.begin, mutant.edit.text);
  return out;
}

}  // namespace phong
