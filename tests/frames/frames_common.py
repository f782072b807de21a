"""The pieces of the frame suite that frames.py's commands share: the case list, running
phong-demo, the per-case comparison and the reference files. Standard library only."""

import fcntl
import json
import os
import re
import shlex
import shutil
import subprocess
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass, field

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
DEFAULT_MANIFEST = os.path.join(HERE, "cases.json")
DEFAULT_REFERENCES = os.path.join(REPO, "tests", "references")
RENDERER_FILE = "renderer.json"  # in the references folder: what made the references
NAME_PATTERN = re.compile(r"^[A-Za-z0-9_]+$")


class SuiteError(Exception):
    """Bad input to the suite itself (manifest, paths): one line, naming the file."""


@dataclass
class Case:
    name: str
    input: str  # absolute path of the scene or model
    shows: str
    tolerance: int
    max_bad_percent: float
    why: str = ""
    figure: str = ""
    # The fuzzy comparison (phong-demo compare --edges): pixels on an edge of either frame are
    # judged apart, over the tolerance at most max_edge_percent of all pixels; 0: no edges.
    edges: int = 0
    max_edge_percent: float = 100.0


@dataclass
class Suite:
    manifest: str
    cases: list
    width: int
    height: int

    def select(self, names):
        if not names:
            return list(self.cases)
        known = {case.name: case for case in self.cases}
        unknown = [name for name in names if name not in known]
        if unknown:
            raise SuiteError(f"{self.manifest}: no case named {', '.join(unknown)}")
        return [known[name] for name in names]


def load_suite(manifest=DEFAULT_MANIFEST):
    """Reads and checks cases.json: every key known, every name unique, every input present."""
    try:
        with open(manifest, encoding="utf-8") as f:
            root = json.load(f)
    except OSError as e:
        raise SuiteError(f"{manifest}: cannot open: {e.strerror}")
    except json.JSONDecodeError as e:
        raise SuiteError(f"{manifest}: invalid JSON: {e}")

    def fail(where, what):
        raise SuiteError(f"{manifest}: {where}: {what}")

    def check_keys(obj, where, allowed):
        if not isinstance(obj, dict):
            fail(where, "must be an object")
        for key in obj:
            if key not in allowed:
                fail(f"{where}.{key}" if where else key, "unknown key")

    check_keys(root, "", {"about", "defaults", "size", "cases"})
    defaults = root.get("defaults", {})
    check_keys(defaults, "defaults", {"tolerance", "max_bad_percent", "edges", "max_edge_percent"})
    size = root.get("size", [320, 240])
    if (not isinstance(size, list) or len(size) != 2 or
            not all(isinstance(v, int) and 0 < v <= 16384 for v in size)):
        fail("size", "must be [width, height], integers in 1..16384")
    base = os.path.dirname(os.path.abspath(manifest))
    cases, seen = [], set()
    for i, entry in enumerate(root.get("cases", [])):
        where = f"cases[{i}]"
        check_keys(entry, where,
                   {"input", "shows", "tolerance", "max_bad_percent", "edges", "max_edge_percent",
                    "why", "figure"})
        if not isinstance(entry.get("input"), str):
            fail(f"{where}.input", "is required (a scene .json or a model .gltf/.glb)")
        path = os.path.normpath(os.path.join(base, entry["input"]))
        name = os.path.splitext(os.path.basename(path))[0]
        if not NAME_PATTERN.match(name):
            fail(f"{where}.input", f"the case name '{name}' must be letters, digits and _")
        if name in seen:
            fail(f"{where}.input", f"a second case named '{name}' (names are file stems)")
        if not os.path.isfile(path):
            fail(f"{where}.input", f"file not found: {path}")
        tolerance = entry.get("tolerance", defaults.get("tolerance", 3))
        if type(tolerance) is not int or not 0 <= tolerance <= 255:  # bool is not a tolerance
            fail(f"{where}.tolerance", "must be an integer in 0..255")
        percent = entry.get("max_bad_percent", defaults.get("max_bad_percent", 0.1))
        if type(percent) not in (int, float) or not 0 <= percent <= 100:
            fail(f"{where}.max_bad_percent", "must be a number in 0..100")
        edges = entry.get("edges", defaults.get("edges", 0))
        if type(edges) is not int or not 0 <= edges <= 255:
            fail(f"{where}.edges", "must be an integer in 0..255 (a Sobel gradient; 0: none)")
        edge_percent = entry.get("max_edge_percent", defaults.get("max_edge_percent", 100))
        if type(edge_percent) not in (int, float) or not 0 <= edge_percent <= 100:
            fail(f"{where}.max_edge_percent", "must be a number in 0..100")
        overrides = any(key in entry for key in
                        ("tolerance", "max_bad_percent", "edges", "max_edge_percent"))
        if overrides and not entry.get("why"):
            fail(f"{where}.why", "a case that states its own tolerance says why")
        seen.add(name)
        cases.append(Case(name, path, entry.get("shows", ""), tolerance, float(percent),
                          entry.get("why", ""), entry.get("figure", ""), edges,
                          float(edge_percent)))
    if not cases:
        fail("cases", "lists no case")
    return Suite(manifest, cases, size[0], size[1])


# --- files ------------------------------------------------------------------------------------

def copy_atomic(source, target):
    """Copies through a temporary file beside `target` and rename(): never a half-written file."""
    os.makedirs(os.path.dirname(target), exist_ok=True)
    fd, temporary = tempfile.mkstemp(prefix=".tmp-", dir=os.path.dirname(target))
    try:
        with os.fdopen(fd, "wb") as out, open(source, "rb") as src:
            shutil.copyfileobj(src, out)
        os.chmod(temporary, 0o644)
        os.replace(temporary, target)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


def write_text_atomic(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fd, temporary = tempfile.mkstemp(prefix=".tmp-", dir=os.path.dirname(path))
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            out.write(text)
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


@contextmanager
def locked(work_dir):
    """Serialises the per-case ctest tests (ctest -j) where they share files: the report and
    renderer.json."""
    os.makedirs(work_dir, exist_ok=True)
    with open(os.path.join(work_dir, ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        yield


def read_json(path, default=None):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError):
        return default


# --- the layout of one run ------------------------------------------------------------------

@dataclass
class Paths:
    """Where one run reads and writes. work_dir: in the build tree (ctest: <build>/tests/frames)."""
    phong_demo: str
    work_dir: str
    references: str = DEFAULT_REFERENCES
    data_dir: str = ""  # PHONG_DEMO_DATA_DIR for the render, empty: the program's own
    build_dir: str = ""  # set when phong_demo and work_dir follow the build tree's layout
    backend: str = ""  # phong-demo render --backend; empty: the program's default (auto)
    # The reference set of this run's renderer (references/sets/<key>/), when it has one or
    # `update --renderer-set` writes it: a case's frame there stands in for the default one.
    set_dir: str = ""
    writing_set: bool = False

    @property
    def actual_dir(self):
        return os.path.join(self.work_dir, "actual")

    @property
    def results_dir(self):
        return os.path.join(self.work_dir, "results")

    @property
    def failures_dir(self):
        return os.path.join(self.work_dir, "failures")

    @property
    def report(self):
        return os.path.join(self.work_dir, "report.html")

    @property
    def gl_file(self):
        return os.path.join(self.work_dir, "gl.json")

    def reference(self, name):
        if self.set_dir:
            own = os.path.join(self.set_dir, name + ".png")
            if os.path.isfile(own):
                return own
        return os.path.join(self.references, name + ".png")

    def actual(self, name):
        return os.path.join(self.actual_dir, name + ".png")

    def accept_command(self, names=()):
        """The one command that accepts new frames: all changed ones, or the named cases."""
        script = os.path.join(HERE, "frames.py")
        parts = ["python3", script, "update"]
        if self.build_dir:
            parts += ["--build-dir", self.build_dir]
        else:
            parts += ["--phong-demo", self.phong_demo, "--work-dir", self.work_dir]
        if os.path.abspath(self.references) != DEFAULT_REFERENCES:
            parts += ["--references", self.references]
        if self.data_dir:
            parts += ["--data-dir", self.data_dir]
        if self.backend:
            parts += ["--backend", self.backend]
        if self.set_dir:
            parts += ["--renderer-set"]  # the renderer's own set is what the run compared with
        for name in names:
            parts += ["--case", name]
        return shlex.join(parts)


# --- phong-demo -------------------------------------------------------------------------------

def render(paths, suite, cases, out_dir):
    """Renders `cases` into out_dir/<name>.png in ONE phong-demo process (one GL context, one
    shader compile). Returns (ok, gl_info, stderr text)."""
    os.makedirs(out_dir, exist_ok=True)
    env = dict(os.environ)
    if paths.data_dir:
        env["PHONG_DEMO_DATA_DIR"] = paths.data_dir
    command = [paths.phong_demo, "render", *[case.input for case in cases], "--out-dir", out_dir,
               "--width", str(suite.width), "--height", str(suite.height), "--verbose"]
    if paths.backend:
        command += ["--backend", paths.backend]
    try:
        done = subprocess.run(command, env=env, capture_output=True, text=True)
    except OSError as e:
        raise SuiteError(f"{paths.phong_demo}: cannot run: {e.strerror}")
    info = {"gl_renderer": "unknown", "gl_version": "unknown", "backend": "unknown"}
    for line in done.stderr.splitlines():
        if line.startswith("backend: ") and "passed over" not in line:
            info["backend"] = line[len("backend: "):].strip()
        elif line.startswith("GL_RENDERER: "):
            info["gl_renderer"] = line[len("GL_RENDERER: "):].strip()
        elif line.startswith("GL_VERSION: "):
            info["gl_version"] = line[len("GL_VERSION: "):].strip()
        elif line.startswith("data folder: "):
            info["data_folder"] = line[len("data folder: "):].strip()
        elif line.startswith("fragment shader: "):
            info["fragment_shader"] = line[len("fragment shader: "):].strip()
    return done.returncode == 0, info, done.stderr


def shader_error(stderr):
    """The compiler's message when the render failed on a shader that does not build (one line
    naming the file and line, as phong-demo prints it), else ""."""
    for line in stderr.splitlines():
        if ".frag:" in line or ".vert:" in line or ".glsl:" in line:
            return line.strip()
    return ""


def compare(paths, case, expected, actual, diff_png=None, as_json=True):
    """Runs `phong-demo compare`; returns (exit code, stdout)."""
    command = [paths.phong_demo, "compare", expected, actual, "--tolerance", str(case.tolerance),
               "--max-bad-percent", repr(case.max_bad_percent)]
    if case.edges:
        command += ["--edges", str(case.edges), "--max-edge-percent", repr(case.max_edge_percent)]
    if as_json:
        command.append("--json")
    if diff_png:
        command += ["--diff", diff_png]
    done = subprocess.run(command, capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


def renderer_label(info):
    return f"{info.get('gl_renderer', 'unknown')} / {info.get('gl_version', 'unknown')}"


def renderer_note(current, stored, name=None):
    """The note printed when this run's GL differs from the one that made the references."""
    if not stored or not current or current.get("gl_renderer", "unknown") == "unknown":
        return ""  # nothing to compare: no record, or no render this run
    made = stored.get("cases", {}).get(name) if name else None
    made = made or renderer_label(stored)
    now = renderer_label(current)
    if made == now:
        return ""
    return (f"note: the references were made by {made}; this run is {now}: expect small "
            f"differences (the tolerances are there for them)")


# --- one case ---------------------------------------------------------------------------------

@dataclass
class Result:
    name: str
    status: str  # passed | failed | missing | not-rendered | error | updated | added
    tolerance: int
    max_bad_percent: float
    shows: str = ""
    figures: dict = field(default_factory=dict)
    text: str = ""  # the compare figures as printed
    images: dict = field(default_factory=dict)  # role -> path, for the report
    message: str = ""

    @property
    def ok(self):
        return self.status in ("passed", "updated", "added")


def check_case(paths, case, update=False, gl_info=None):
    """Compares one rendered case with its reference. On a failure it writes expected, actual and
    diff PNGs under failures/<name>/; with update=True it rewrites the reference instead (only when
    it is missing or beyond the tolerance) and records the GL that made it."""
    result = Result(case.name, "passed", case.tolerance, case.max_bad_percent, case.shows)
    actual, reference = paths.actual(case.name), paths.reference(case.name)
    if not os.path.isfile(actual):
        result.status = "not-rendered"
        said = [line for line in (gl_info or {}).get("render_errors", []) if case.input in line]
        result.message = (said[0] if said else
                          f"{actual}: not rendered (the render step failed or did not run: "
                          f"see its output, frames.render under ctest)")
        return result
    if not os.path.isfile(reference):
        if update:
            write_reference(paths, case.name, actual, gl_info)
            result.status, result.message = "added", f"added {reference}"
            return result
        result.status = "missing"
        result.message = f"{reference}: missing reference (never created implicitly)"
        result.images = save_failure_images(paths, case.name, actual, None)
        return result
    code, output = compare(paths, case, reference, actual)
    if code == 2:
        result.status, result.message = "error", output.strip()
        return result
    try:
        result.figures = json.loads(output)
    except json.JSONDecodeError:
        result.status, result.message = "error", f"compare printed no JSON: {output.strip()}"
        return result
    if code == 0:
        return result
    if update:
        write_reference(paths, case.name, actual, gl_info)
        result.status, result.message = "updated", f"updated {reference}"
        return result
    result.status = "failed"
    result.images = save_failure_images(paths, case.name, actual, reference)
    _, result.text = compare(paths, case, reference, actual,
                             diff_png=result.images["diff"], as_json=False)
    return result


def save_failure_images(paths, name, actual, reference):
    """Copies the frames beside each other in the build tree so the report outlives the run."""
    folder = os.path.join(paths.failures_dir, name)
    images = {"actual": os.path.join(folder, "actual.png")}
    copy_atomic(actual, images["actual"])
    if reference:
        images["expected"] = os.path.join(folder, "expected.png")
        images["diff"] = os.path.join(folder, "diff.png")
        copy_atomic(reference, images["expected"])
    return images


def write_reference(paths, name, actual, gl_info):
    folder = paths.set_dir if paths.writing_set else paths.references
    copy_atomic(actual, os.path.join(folder, name + ".png"))
    record_renderer(paths, gl_info or read_json(paths.gl_file, {}), [name], folder)


def renderer_key(info):
    """The folder name of a renderer's reference set: its GL_RENDERER and GL_VERSION, lowercase,
    each run of other characters one '-' ("llvmpipe-llvm-15-0-6-256-bits-4-5-core-profile-...")."""
    text = f"{info.get('gl_renderer', 'unknown')} {info.get('gl_version', 'unknown')}".lower()
    return re.sub(r"[^a-z0-9]+", "-", text).strip("-")[:120]


def use_reference_set(paths, info, writing=False):
    """Points `paths` at the reference set of the renderer `info` names, when there is one (or
    when `writing` it); returns the line that says which references the run compares with."""
    folder = os.path.join(paths.references, "sets", renderer_key(info))
    label = renderer_label(info)
    if writing:
        paths.set_dir, paths.writing_set = folder, True
        return (f"writing the reference set of {label} into {folder}: the cases whose frame is "
                f"beyond the tolerance of the default set's")
    if not os.path.isdir(folder):
        return f"references: the default set ({paths.references}); none is kept for {label}"
    paths.set_dir = folder
    own = len([f for f in os.listdir(folder) if f.endswith(".png")])
    return (f"references: the set of {label} ({folder}), {own} case(s) of its own; the others "
            f"from the default set")


def record_renderer(paths, gl_info, names, folder=None):
    """renderer.json: the GL of the latest update, and per case the GL that made its frame."""
    path = os.path.join(folder or paths.references, RENDERER_FILE)
    with locked(paths.work_dir):
        stored = read_json(path, {}) or {}
        stored.setdefault("cases", {})
        for name in names:
            stored["cases"][name] = renderer_label(gl_info)
        stored["cases"] = dict(sorted(stored["cases"].items()))
        record = {
            "about": "The GL_RENDERER and GL_VERSION that rendered the reference frames: "
                     "gl_renderer/gl_version/backend of the latest update, and per case the one "
                     "that made its frame. Written by tests/frames/frames.py update.",
            "gl_renderer": gl_info.get("gl_renderer", "unknown"),
            "gl_version": gl_info.get("gl_version", "unknown"),
            "backend": gl_info.get("backend", "unknown"),
            "cases": stored["cases"],
        }
        write_text_atomic(path, json.dumps(record, indent=2, ensure_ascii=False) + "\n")


def stored_renderer(paths):
    return read_json(os.path.join(paths.references, RENDERER_FILE), None)
