#!/usr/bin/env python3
"""The layers of src/ point one way (src/CMakeLists.txt draws them).

Each folder of src/ is one layer and one build target, phong_<folder>. A file may include only its
own folder and the layers below it; a target may link only the targets of the layers below it.
The plain-data layers include no UI toolkit (ImGui), window system (GLFW, EGL) or GL. Child
processes are started in process/ only: no fork, exec, posix_spawn, system or popen elsewhere.
Both are read from the tree itself: every `#include "folder/..."` in src/, and every phong_*
name on a target_link_libraries line of src/**/CMakeLists.txt.

usage: layering_test.py SOURCE_DIR            check the tree; exit 1 naming each violation
       layering_test.py --self-test SOURCE_DIR  a copy of the tree with planted violations (an
                                               upward include and link, a toolkit in plain data,
                                               a fork outside process/) must fail, naming each
"""
import pathlib
import re
import shutil
import sys
import tempfile

# What each layer may use, besides itself. The order of the list is the order of the layers:
# grade above headless, headless above slide, slide above text and image; glsl (GLSL as tokens,
# the catalogue's edits) under render and slide, which draw and show the ladder's rungs with them;
# process (the one
# child runner) is used by grade and viewer only.
BELOW_RENDER = {"gl", "glsl", "scene", "gltf", "image", "shading", "util"}
ALLOWED = {
    "util": set(),
    "scene": {"util"},
    "image": {"util"},
    "gltf": {"image", "util"},
    "video": {"image", "util"},
    "shading": {"scene", "image", "util"},
    "glsl": {"scene", "util"},
    "text": {"image", "shading", "scene", "util"},
    "load": {"scene", "gltf", "image", "shading", "util"},
    "gl": {"image", "util"},
    "render": BELOW_RENDER,
    "platform": {"gl", "image", "util"},
    "process": {"util"},
    "slide": {"text", "load"} | BELOW_RENDER - {"gl"},
    "headless": {"slide", "render", "platform", "load", "text", "video"} | BELOW_RENDER,
    "grade": {"headless", "process", "slide", "render", "platform", "load", "text", "video"}
    | BELOW_RENDER,
    "viewer": {"slide", "process", "render", "platform", "load", "text"} | BELOW_RENDER,
    "app": {"grade", "headless", "viewer", "slide", "render", "platform", "load", "text",
            "video"} | BELOW_RENDER,
    # The web edition (web/CMakeLists.txt): the viewer's window-free parts over a WebGL canvas.
    "web": {"viewer", "slide", "render", "platform", "load", "text"} | BELOW_RENDER,
}
# Child processes are started in process/ alone: fork, exec and posix_spawn appear nowhere else.
CHILD_START = re.compile(r"\b(fork|vfork|_Fork|clone3?|posix_spawnp?|exec[lv]p?e?|execvpe|execveat|"
                         r"fexecve|system|popen|daemon)\s*\(|\b(SYS_clone3?|SYS_fork|SYS_vfork)\b")
# Comments, then string and character literals (raw strings included), are not code.
NOT_CODE = re.compile(r'//[^\n]*|/\*.*?\*/|R"([^(\s]*)\(.*?\)\1"|"(?:\\.|[^"\\\n])*"|'
                      r"'(?:\\.|[^'\\\n])+'", re.S)
# Build targets that are not a folder's: the generated loader and the ImGui backends sit with gl
# and viewer; phong_warnings is flags only.
EXTRA_TARGETS = {"phong_glad": "gl", "phong_imgui_backends": "viewer", "phong_warnings": "util"}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"', re.M)
# The plain-data layers: no UI toolkit, no window system, no GL (nor the layers that bring them).
PLAIN_DATA = {"util", "scene", "image", "text", "gltf", "video", "shading", "load", "slide",
              "glsl"}
TOOLKIT = re.compile(r'^\s*#\s*include\s*[<"]((?:imgui|GLFW/|glad/|EGL/|GL/)[^>"]*)[>"]', re.M)
LINK = re.compile(r"target_link_libraries\(\s*(phong_\w+)([^)]*)\)", re.S)


def layer_of_target(name):
    if name in EXTRA_TARGETS:
        return EXTRA_TARGETS[name]
    folder = name[len("phong_"):]
    return folder if folder in ALLOWED else None


def violations(src):
    found = []
    folders = {p.name for p in src.iterdir() if p.is_dir()}
    for folder in sorted(folders - set(ALLOWED)):
        found.append(f"src/{folder}/: a folder that is no layer (add it to ALLOWED and the graph)")
    for path in sorted(src.rglob("*")):
        if path.suffix not in (".h", ".cpp"):
            continue
        layer = path.relative_to(src).parts[0]
        if layer not in ALLOWED:
            continue
        text = path.read_text(errors="replace")
        if layer in PLAIN_DATA:
            for header in TOOLKIT.findall(text):
                found.append(f"{path.relative_to(src.parent)}: includes <{header}>, but {layer}/ "
                             "is plain data (no UI toolkit, window system or GL)")
        if layer != "process":
            code = NOT_CODE.sub("", text)
            for call, raw in CHILD_START.findall(code):
                found.append(f"{path.relative_to(src.parent)}: calls {call or raw}, but child "
                             "processes are started in process/ only")
        for used in INCLUDE.findall(text):
            if used in ALLOWED and used != layer and used not in ALLOWED[layer]:
                found.append(f"{path.relative_to(src.parent)}: includes {used}/, "
                             f"a layer {layer}/ may not use")
    for cmake in sorted(src.rglob("CMakeLists.txt")):
        for target, rest in LINK.findall(cmake.read_text()):
            layer = layer_of_target(target)
            if layer is None:
                continue
            for linked in re.findall(r"\bphong_\w+", rest):
                used = layer_of_target(linked)
                if used and used != layer and used not in ALLOWED[layer]:
                    found.append(f"{cmake.relative_to(src.parent)}: {target} links {linked}, "
                                 f"a layer {layer}/ may not use")
    return found


def self_test(source):
    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp) / "src"
        shutil.copytree(source / "src", copy)
        (copy / "scene" / "upward.cpp").write_text('#include "render/renderer.h"\n')
        (copy / "text" / "toolkit.cpp").write_text("#include <imgui.h>\n")
        (copy / "slide" / "upward.cpp").write_text('#include "headless/render_job.h"\n')
        (copy / "headless" / "runs.cpp").write_text('#include "process/child_process.h"\n')
        (copy / "viewer" / "spawns.cpp").write_text(
            "char q() { return '\"'; }  // a quote in a character, then a call\n"
            "int f() { return ::fork(); }\nconst char* s = \"execv(\";\n")
        cmake = copy / "CMakeLists.txt"
        cmake.write_text(cmake.read_text() + "\ntarget_link_libraries(phong_util PUBLIC phong_app)\n")
        found = violations(copy)
    expected = ["scene/upward.cpp: includes render/", "phong_util links phong_app",
                "text/toolkit.cpp: includes <imgui.h>", "slide/upward.cpp: includes headless/",
                "headless/runs.cpp: includes process/", "viewer/spawns.cpp: calls fork"]
    missing = [e for e in expected if not any(e in v for v in found)]
    if missing:
        print("layering_test: the check missed: " + "; ".join(missing))
        return 1
    print(f"layering_test: the check caught the planted violations ({len(found)} found)")
    return 0


def main(argv):
    if len(argv) == 2 and argv[0] == "--self-test":
        return self_test(pathlib.Path(argv[1]))
    if len(argv) != 1:
        print(__doc__)
        return 2
    found = violations(pathlib.Path(argv[0]) / "src")
    for line in found:
        print("layering_test: " + line)
    if not found:
        print("layering_test: every include and link points down")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
