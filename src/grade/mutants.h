// The single-edit mutants of the project's shade() and its helpers (docs/grading.md, "Mutation
// adequacy"): each a mistake a student could make in one place, made by an operator over GLSL
// tokens (glsl/glsl_tokens.h). They measure the graded suite (a mutant no case tells from the
// project's shader is a mistake the grader would give full marks) and, beyond the catalogue,
// name the edit a student's frames match.
#pragma once

#include <string>
#include <vector>

#include "glsl/mistake_catalogue.h"

namespace phong {

struct MutationOperator {
  const char* name;  // "swap", "drop_normalize", ...
  const char* what;  // "a colour or direction written for another of its kind"
};

// Every operator, in the order `grade --adequacy` lists them.
const std::vector<MutationOperator>& mutationOperators();

// The functions of shaders/phong.frag that are mutated: the solution's shade() and every helper
// (the file holds nothing else; the other models are edits of it, shaders/mistakes.json).
const std::vector<std::string>& mutatedFunctions();

struct Mutant {
  std::string op;            // a MutationOperator's name
  std::string function;      // where the edit is
  int line = 0, column = 0;  // of the edit in the source, 1-based
  MistakeEdit edit;          // the source's [begin, end) and what replaces it
  std::string before;        // the source's text at the edit, as written
  std::string id;            // "swap@141:40/2": operator, place, and which of those made there
  std::string line_before, line_after;  // the source line, then as the mutant has it (trimmed)

  // "normalize(-P) written (-P)": the edit in code, short enough for one line.
  std::string says() const;
};

// The mutants of `source` (the project's phong.frag), each different from the others and from
// the source. Some do not build (a swap across types): building tells (grade/adequacy.h).
std::vector<Mutant> generateMutants(const std::string& source);

// `source` with the mutant's edit made.
std::string applyMutant(const Mutant& mutant, const std::string& source);

}  // namespace phong
