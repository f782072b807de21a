#include "app/command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace phong {
namespace {

// "0.1" rather than "0.100000".
std::string shortNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// Help in the project's shape: usage first, what the command does, then the options.
class CommandFormatter : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App*, std::string) const override { return ""; }
};

}  // namespace

void setUpCommand(CLI::App& app, const std::string& usage, const std::string& description) {
  app.description(usage + "\n\n" + description);
  app.formatter(std::make_shared<CommandFormatter>());
  app.get_formatter()->column_width(28);
  app.set_help_flag("-h,--help", "this text");
  app.allow_extras(true);  // reported by parseCommandLine in the project's words
  app.positionals_at_end(false);
}

bool parseCommandLine(CLI::App& app, const std::string& command, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return false;
  } catch (const CLI::ArgumentMismatch& error) {
    // "--width: 1 required INT missing": say it plainly.
    const std::string what = error.what();
    const auto colon = what.find(':');
    throw UsageError(
        command, (colon == std::string::npos ? what : what.substr(0, colon)) + " needs a value");
  } catch (const CLI::ParseError& error) {
    throw UsageError(command, error.what());
  }
  const std::vector<std::string> extras = app.remaining();
  if (!extras.empty()) {
    const std::string& first = extras.front();
    throw UsageError(command, (first.size() > 1 && first[0] == '-' ? "unknown option '"
                                                                   : "unexpected argument '") +
                                  first + "'");
  }
  return true;
}

CLI::Validator integerIn(long min, long max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long number = std::strtol(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno != 0 || number < min || number > max) {
          return "must be an integer in " + range + ", not '" + text + "'";
        }
        return "";
      },
      "INT in " + range);
}

CLI::Validator numberIn(double min, double max) {
  const std::string range = "[" + shortNumber(min) + ", " + shortNumber(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double number = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(number >= min && number <= max)) {
          return "must be a number in " + range + ", not '" + text + "'";
        }
        return "";
      },
      "NUMBER in " + range);
}

}  // namespace phong
