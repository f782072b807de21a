// The mutant generator (grade/mutants.h) over shaders/phong.frag and a small shade() of the
// test's own: every operator makes mutants, each one edit, none in another model's code, the
// edits a course's students make among them (no GL: what they draw is adequacy_test's).
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grade/mutants.h"
#include "util/files.h"
#include "util/paths.h"

namespace phong {
namespace {

std::string projectShader() {
  return readFileText(shaderDirectory() + "/phong.frag", kMiB, "shaders");
}

// The mutant whose edit turns `before` into `after` somewhere in `function`, if any.
const Mutant* find(const std::vector<Mutant>& mutants, const std::string& function,
                   const std::string& op, const std::string& before, const std::string& after) {
  for (const Mutant& m : mutants) {
    if (m.function == function && m.op == op && m.before == before && m.edit.text == after)
      return &m;
  }
  return nullptr;
}

TEST(Mutants, EveryOperatorMakesSomeOfPhongFrag) {
  const std::vector<Mutant> mutants = generateMutants(projectShader());
  ASSERT_GT(mutants.size(), 150u);
  for (const MutationOperator& op : mutationOperators()) {
    EXPECT_TRUE(std::any_of(mutants.begin(), mutants.end(), [&](const Mutant& m) {
      return m.op == op.name;
    })) << op.name;
  }
}

TEST(Mutants, EachIsOneEditUnlikeTheSourceAndTheOthers) {
  const std::string source = projectShader();
  const std::vector<Mutant> mutants = generateMutants(source);
  std::set<std::string> ids, texts;
  for (const Mutant& m : mutants) {
    EXPECT_TRUE(ids.insert(m.id).second) << m.id;
    const std::string made = applyMutant(m, source);
    EXPECT_NE(made, source) << m.id;
    EXPECT_TRUE(texts.insert(made).second) << m.id << " repeats another mutant";
    // Only [begin, end) changed.
    EXPECT_EQ(made.substr(0, m.edit.begin), source.substr(0, m.edit.begin)) << m.id;
    EXPECT_EQ(made.substr(made.size() - (source.size() - m.edit.end)), source.substr(m.edit.end))
        << m.id;
    EXPECT_EQ(source.substr(m.edit.begin, m.edit.end - m.edit.begin), m.before) << m.id;
    EXPECT_NE(std::find(mutatedFunctions().begin(), mutatedFunctions().end(), m.function),
              mutatedFunctions().end())
        << m.id;
    EXPECT_GT(m.line, 0) << m.id;
    EXPECT_FALSE(m.says().empty()) << m.id;
  }
}

// The solution holds shade() and its helpers only: each is mutated (a helper left out of the list
// would be a part of the sum no mutant measures the suite on).
TEST(Mutants, EveryFunctionOfTheSolutionIsMutated) {
  const std::vector<Mutant> mutants = generateMutants(projectShader());
  for (const std::string& function : mutatedFunctions()) {
    EXPECT_TRUE(std::any_of(mutants.begin(), mutants.end(), [&](const Mutant& m) {
      return m.function == function;
    })) << function;
  }
}

TEST(Mutants, StudentsEditsAreAmongThem) {
  const std::vector<Mutant> m = generateMutants(projectShader());
  EXPECT_TRUE(find(m, "shade", "drop_normalize", "normalize(-P)", "(-P)"));          // V not unit
  EXPECT_TRUE(find(m, "diffuseTerm", "swap", "light.diffuse", "Kd"));                // Kd for Il
  EXPECT_TRUE(find(m, "specularTerm", "swap", "Ks", "light.specular"));              // Is for Ks
  EXPECT_TRUE(find(m, "shade", "ignore_switch", "if (useSpecular)", ""));            // switch
  EXPECT_TRUE(find(m, "shade", "ignore_switch", "if (useAmbient)", ""));             // switch
  EXPECT_TRUE(find(m, "shade", "ignore_switch", "if (light.enabled)", ""));          // a light off
  EXPECT_TRUE(find(m, "attenuation", "square", "d * d", "d"));                       // c2·d
  EXPECT_TRUE(find(m, "shade", "drop_factor", "lightAttenuation(light, P) *", ""));  // no f_att
  EXPECT_TRUE(find(m, "specularTerm", "scale", "shininess", "(2.0 * shininess)"));   // 2·α
  EXPECT_TRUE(find(m, "diffuseTerm", "drop_clamp", "max(dot(N, L), 0.0)", "(dot(N, L))"));
  EXPECT_TRUE(find(m, "toLight", "drop_factor", "view *", ""));  // the light in world space
  EXPECT_TRUE(find(m, "specularTerm", "drop_statement", "if (dot(N, L) <= 0.0) return vec3(0.0);",
                   ""));  // no guard
  EXPECT_TRUE(find(m, "lightAttenuation", "drop_statement",
                   "if (light.type == DIRECTIONAL_LIGHT) return 1.0;", ""));  // f_att at infinity
}

TEST(Mutants, ASmallShadeOfOnesOwn) {
  const std::string source =
      "uniform vec3 Ks;\n"
      "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {\n"
      "  vec3 V = normalize(-P);\n"
      "  float d = length(P);\n"
      "  return Kd * max(dot(N, V), 0.0) / (1.0 + d * d) + Ke;\n"
      "}\n";
  const std::vector<Mutant> m = generateMutants(source);
  EXPECT_TRUE(find(m, "shade", "drop_normalize", "normalize(-P)", "(-P)"));
  EXPECT_TRUE(find(m, "shade", "sign", "-", ""));
  EXPECT_TRUE(find(m, "shade", "swap", "N", "V"));
  EXPECT_TRUE(find(m, "shade", "drop_clamp", "max(dot(N, V), 0.0)", "(dot(N, V))"));
  EXPECT_TRUE(find(m, "shade", "drop_term", "+ Ke", ""));
  EXPECT_TRUE(find(m, "shade", "drop_factor", "/ (1.0 + d * d)", ""));
  EXPECT_TRUE(find(m, "shade", "square", "d * d", "d"));
  EXPECT_TRUE(find(m, "shade", "constant", "1.0", "0.0"));
  EXPECT_TRUE(find(m, "shade", "operator", "+", "-"));
  // No declaration is renamed: `vec3 V` stays V.
  for (const Mutant& mutant : m) EXPECT_NE(mutant.line_after.rfind("vec3 N =", 0), 0u);
  const Mutant* v = find(m, "shade", "drop_normalize", "normalize(-P)", "(-P)");
  ASSERT_TRUE(v);
  EXPECT_EQ(v->line, 3);
  EXPECT_EQ(v->line_before, "vec3 V = normalize(-P);");
  EXPECT_EQ(v->line_after, "vec3 V = (-P);");
  EXPECT_EQ(v->says(), "normalize(-P) written (-P)");
}

}  // namespace
}  // namespace phong
