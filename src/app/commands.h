// The commands: each parses its arguments (CLI11) and hands the work to the layer below.
// Each returns the exit code, throws UsageError on bad usage and phong::Error on bad input.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "headless/inspect.h"
#include "headless/render_job.h"
#include "viewer/viewer_options.h"

namespace phong {

int runRenderCommand(const std::vector<std::string>& args);
int runCompareCommand(const std::vector<std::string>& args);
int runViewCommand(const std::vector<std::string>& args);
int runInspectCommand(const std::vector<std::string>& args);
int runGradeCommand(const std::vector<std::string>& args);
int runCheckCommand(const std::vector<std::string>& args);
int runHandoutCommand(const std::vector<std::string>& args);

// The parsers alone (tests): nullopt when --help was asked for and printed.
// `*list_devices` (when given) is set by --list-devices, which needs no input or output.
std::optional<RenderJob> parseRenderCommand(const std::vector<std::string>& args,
                                            bool* list_devices = nullptr);
std::optional<ViewOptions> parseViewCommand(const std::vector<std::string>& args);
std::optional<InspectJob> parseInspectCommand(const std::vector<std::string>& args, bool* json);

}  // namespace phong
