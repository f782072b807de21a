#include "app/command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "app/version_text.h"

namespace phong {
namespace {

// "0.1" rather than "0.100000".
std::string shortNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

constexpr std::size_t kHelpWidth = 96;  // as the hand-written top-level help

// `text` broken at spaces into lines of at most `width` characters (CLI11 indents each).
std::string wrapped(const std::string& text, std::size_t width) {
  std::string out, line;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

// Help in the project's shape: usage first, what the command does, then the options, their
// descriptions wrapped to the terminal's usual width.
class CommandFormatter : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App*, std::string) const override { return ""; }
  std::string make_option_desc(const CLI::Option* option) const override {
    return wrapped(CLI::Formatter::make_option_desc(option), kHelpWidth - get_column_width());
  }
};

}  // namespace

void setUpCommand(CLI::App& app, const std::string& usage, const std::string& description) {
  app.description(usage + "\n\n" + description);
  app.formatter(std::make_shared<CommandFormatter>());
  app.get_formatter()->column_width(28);
  app.set_help_flag("-h,--help", "this text");
  app.set_version_flag("--version", versionText(),
                       "the version, and the libraries it was built against");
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
  } catch (const CLI::CallForVersion&) {
    std::cout << versionText();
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
      "");  // the option's help text says the range in words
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
      "");
}

}  // namespace phong
