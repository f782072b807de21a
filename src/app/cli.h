// The program's entry: picks the command and maps what it throws to the exit code.
#pragma once

namespace phong {

// `phong-demo [COMMAND] [ARGS...]`; with no command, the viewer on the default scene, and
// `phong-demo FILE` opens FILE in the viewer. Returns the exit code (util/error.h).
int runCli(int argc, char** argv);

}  // namespace phong
