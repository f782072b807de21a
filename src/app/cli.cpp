#include "app/cli.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "util/error.h"

namespace phong {

std::string ArgumentList::value(const std::string& option) {
  if (done()) fail(option + " needs a value");
  return take();
}

int ArgumentList::intValue(const std::string& option, int min, int max) {
  const std::string text = value(option);
  char* end = nullptr;
  errno = 0;
  const long number = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || number < min || number > max) {
    fail(option + " must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
         "], not '" + text + "'");
  }
  return int(number);
}

double ArgumentList::numberValue(const std::string& option, double min, double max) {
  const std::string text = value(option);
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(number >= min && number <= max)) {
    fail(option + " must be a number in [" + std::to_string(min) + ", " + std::to_string(max) +
         "], not '" + text + "'");
  }
  return number;
}

static const char kMainHelp[] =
    "phong-demo: the Phong lighting model of the GLSL course, on a textured glTF mesh\n"
    "\n"
    "usage: phong-demo [COMMAND] [ARGS...]\n"
    "\n"
    "commands:\n"
    "  view [SCENE.json | MODEL.gltf | MODEL.glb]   open a window (the default with no command)\n"
    "  render INPUT... -o OUT.png | --out-dir DIR   render headless (OSMesa) to PNG\n"
    "  compare EXPECTED.png ACTUAL.png             tell which pixels changed and by how much\n"
    "\n"
    "  phong-demo COMMAND --help   options of one command\n"
    "  phong-demo --version\n"
    "\n"
    "exit codes: 0 done, 1 bad input, failed render or images differ, 2 bad usage\n";

int runCli(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string command = args.empty() ? "view" : args.front();
  if (!args.empty()) args.erase(args.begin());
  try {
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kMainHelp;
      return kExitOk;
    }
    if (command == "--version") {
      std::cout << "phong-demo " << PHONG_VERSION << "\n";
      return kExitOk;
    }
    ArgumentList list(command, std::move(args));
    if (command == "render") return runRender(list);
    if (command == "compare") return runCompare(list);
    if (command == "view") return runView(list);
    // `phong-demo scene.json` opens it, like `phong-demo view scene.json`.
    if (!command.empty() && command[0] != '-') {
      std::vector<std::string> view_args{command};
      while (!list.done()) view_args.push_back(list.take());
      ArgumentList view_list("view", std::move(view_args));
      return runView(view_list);
    }
    throw UsageError("", "unknown option '" + command + "'");
  } catch (const UsageError& error) {
    std::cerr << "phong-demo: " << error.what() << " (see 'phong-demo "
              << (error.command().empty() ? "" : error.command() + " ") << "--help')\n";
    return kExitUsage;
  } catch (const Error& error) {
    std::cerr << "phong-demo: error: " << error.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& error) {
    std::cerr << "phong-demo: error: " << error.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace phong
