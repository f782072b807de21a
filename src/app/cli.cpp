#include "app/cli.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/version_text.h"
#include "util/error.h"
#include "util/paths.h"
#include "util/text.h"

namespace phong {
namespace {

const char kMainHelp[] =
    "phong-demo: the Phong lighting model of the GLSL course, on a textured glTF mesh\n"
    "\n"
    "usage: phong-demo [COMMAND] [ARGS...]\n"
    "\n"
    "commands:\n"
    "  view [SCENE.json | MODEL.gltf | MODEL.glb]   open a window (the default with no command)\n"
    "  render INPUT... -o OUT.png | --out-dir DIR   render headless (EGL or OSMesa) to PNG\n"
    "  compare EXPECTED.png ACTUAL.png             tell which pixels changed and by how much\n"
    "  inspect INPUT --pixel X Y                   explain one pixel: every term of the sum\n"
    "  grade STUDENT.frag                          grade a student's shade(), name the mistake\n"
    "  check LESSON.json                           measure what a lesson's captions claim\n"
    "  handout DIR                                 write the exercise's kit for students\n"
    "\n"
    "  phong-demo COMMAND --help   options of one command\n"
    "  phong-demo --version        the version, and the libraries it was built against\n"
    "\n"
    "exit codes: 0 done, 1 bad input, failed render or images differ, 2 bad usage\n";

struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>&);
};
const Command kCommands[] = {{"view", runViewCommand},       {"render", runRenderCommand},
                             {"compare", runCompareCommand}, {"inspect", runInspectCommand},
                             {"grade", runGradeCommand},     {"check", runCheckCommand},
                             {"handout", runHandoutCommand}};

// Levenshtein distance, for "did you mean".
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// A word that is neither a command nor a file: a typo of a command, most likely.
[[noreturn]] void unknownCommand(const std::string& word) {
  std::string message = "unknown command '" + word + "'";
  for (const Command& command : kCommands) {
    if (editDistance(word, command.name) <= 2) {
      message += " (did you mean '" + std::string(command.name) + "'?)";
      break;
    }
  }
  throw UsageError("", message);
}

int dispatch(std::vector<std::string> args) {
  const std::string first = args.empty() ? "view" : args.front();
  if (!args.empty()) args.erase(args.begin());
  if (first == "--help" || first == "-h" || first == "help") {
    std::cout << kMainHelp;
    return kExitOk;
  }
  if (first == "--version") {
    std::cout << versionText();
    return kExitOk;
  }
  for (const Command& command : kCommands) {
    if (first == command.name) return command.run(args);
  }
  if (!first.empty() && first[0] == '-') throw UsageError("", "unknown option '" + first + "'");
  // `phong-demo scene.json` opens it, like `phong-demo view scene.json`; a word that names no
  // file and has no extension is taken for a mistyped command.
  if (!fileExists(first) && fileExtensionLower(first).empty()) unknownCommand(first);
  args.insert(args.begin(), first);
  return runViewCommand(args);
}

}  // namespace

int runCli(int argc, char** argv) {
  try {
    return dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& error) {
    std::cerr << "phong-demo: " << terminalSafeLines(error.what()) << " (see 'phong-demo "
              << (error.command().empty() ? "" : error.command() + " ") << "--help')\n";
    return kExitUsage;
  } catch (const Error& error) {
    // A file name's bytes are the user's: a name with terminal escapes is shown, not obeyed.
    std::cerr << "phong-demo: error: " << terminalSafeLines(error.what()) << "\n";
    return kExitFailure;
  } catch (const std::bad_alloc&) {
    std::cerr << "phong-demo: error: out of memory\n";
    return kExitFailure;
  } catch (const std::filesystem::filesystem_error& error) {
    std::cerr << "phong-demo: error: " << terminalSafe(error.path1().string()) << ": "
              << error.code().message() << "\n";
    return kExitFailure;
  } catch (const std::exception& error) {
    // Not expected: every layer throws phong::Error. Still one line, never a crash.
    std::cerr << "phong-demo: error: " << terminalSafeLines(error.what()) << "\n";
    return kExitFailure;
  }
}

}  // namespace phong
