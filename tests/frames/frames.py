#!/usr/bin/env python3
"""phong-demo's reference-frame suite (docs/regression-testing.md).

  frames.py run     render every case in one process, compare each with its reference, report
  frames.py update  the same, then rewrite the references that are missing or beyond tolerance
  frames.py render  ctest's fixture: render every case into the work folder
  frames.py check NAME   ctest's per-case test: compare one rendered case (UPDATE_REFERENCES=1:
                         rewrite its reference when it changed)
  frames.py docs    render the report's figures into docs/images/figures/

Exit codes: 0 all passed (or updated), 1 some case failed, 2 bad usage or a broken suite."""

import argparse
import concurrent.futures
import dataclasses
import glob
import json
import os
import shutil
import sys
import time

# No __pycache__ in the source tree (the helpers below are imported from it).
sys.dont_write_bytecode = True
from frames_common import (REPO, DEFAULT_MANIFEST, DEFAULT_REFERENCES, Paths, Result, SuiteError,
                           check_case, load_suite, locked, read_json, render, renderer_note,
                           shader_error, stored_renderer, use_reference_set,
                           write_text_atomic)  # noqa: E402
from frames_junit import write_junit  # noqa: E402
from frames_report import write_combined_report, write_report  # noqa: E402

UPDATE_ENV = "UPDATE_REFERENCES"


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="frames.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", choices=["run", "update", "render", "check", "docs"])
    parser.add_argument("names", nargs="*", help="check: the case; run/update: cases (all if none)")
    parser.add_argument("--case", action="append", default=[], dest="cases",
                        help="only this case (repeatable)")
    parser.add_argument("--build-dir", default=os.path.join(REPO, "build"),
                        help="the build tree: <dir>/phong-demo, work folder <dir>/tests/frames")
    parser.add_argument("--phong-demo", help="the program (default <build-dir>/phong-demo)")
    parser.add_argument("--work-dir", help="where frames, diffs and the report go "
                                           "(default <build-dir>/tests/frames)")
    parser.add_argument("--references", default=DEFAULT_REFERENCES)
    parser.add_argument("--manifest", default=DEFAULT_MANIFEST)
    parser.add_argument("--data-dir", default="",
                        help="render with PHONG_DEMO_DATA_DIR=DIR (other shaders/)")
    parser.add_argument("--backend", default="",
                        help="render with phong-demo render --backend B (auto, egl, osmesa)")
    parser.add_argument("--out-dir", default=os.path.join(REPO, "docs", "images", "figures"),
                        help="docs: where the figures go")
    parser.add_argument("--renderer-set", action="store_true",
                        help="update: write the frames that differ into this renderer's own "
                             "reference set, references/sets/<GL_RENDERER GL_VERSION>/, which "
                             "runs on that renderer then compare with (docs/regression-testing.md)")
    parser.add_argument("--junit", default="",
                        help="run/update: also write JUnit XML, one testcase per case, each "
                             "failure's figures in its message (for CI)")
    args = parser.parse_args(argv)
    build_dir = os.path.abspath(args.build_dir)
    default_exe = os.path.join(build_dir, "phong-demo")
    default_work = os.path.join(build_dir, "tests", "frames")
    exe = os.path.abspath(args.phong_demo or default_exe)
    work = os.path.abspath(args.work_dir or default_work)
    # The accept command can say --build-dir only when the layout is the build tree's.
    layout = build_dir if (exe, work) == (default_exe, default_work) else ""
    args.paths = Paths(exe, work, os.path.abspath(args.references),
                       os.path.abspath(args.data_dir) if args.data_dir else "", layout,
                       args.backend)
    return args


def updating_from_env():
    return os.environ.get(UPDATE_ENV, "").lower() in ("1", "yes", "true", "on")


def fresh_work_dir(paths):
    """A run starts clean: no frame, diff or report of an earlier run passes for its own."""
    for folder in (paths.actual_dir, paths.results_dir, paths.failures_dir):
        shutil.rmtree(folder, ignore_errors=True)
    for stale in (paths.report, paths.gl_file):
        if os.path.exists(stale):
            os.remove(stale)


def check_data_folder(paths, info):
    """A checkout's suite tests the checkout's shaders: drawn with another data folder's (an
    installed program, another build's), it stops, unless --data-dir says which is meant."""
    used = info.get("data_folder", "")
    if paths.data_dir or not used or os.path.realpath(used) == os.path.realpath(REPO):
        return
    raise SuiteError(f"{paths.phong_demo} draws with the shaders of {used}, not this checkout's "
                     f"({REPO}): pass --data-dir {REPO} to test the checkout's shaders, or "
                     f"--data-dir {used} to test those")


def do_render(paths, suite, cases):
    fresh_work_dir(paths)
    start = time.monotonic()
    ok, info, stderr = render(paths, suite, cases, paths.actual_dir)
    seconds = time.monotonic() - start
    info["render_seconds"] = round(seconds, 3)
    info["render_error"] = "" if ok else (shader_error(stderr) or stderr.strip())
    # Each input that could not be drawn is named on a line of its own (phong-demo render
    # writes every other one).
    info["render_errors"] = [] if ok else [l for l in stderr.splitlines() if "error: " in l]
    os.makedirs(paths.work_dir, exist_ok=True)
    write_text_atomic(paths.gl_file, json.dumps(info, indent=2) + "\n")
    check_data_folder(paths, info)
    if not ok:
        # phong-demo's own lines name the file; the timing lines are noise here.
        lines = [l for l in stderr.splitlines() if "error" in l or "warning" in l] or [stderr]
        print("frames: render failed:\n" + "\n".join(lines), file=sys.stderr)
        return False, info
    print(f"frames: rendered {len(cases)} cases in {seconds:.2f} s into {paths.actual_dir}")
    print(f"frames: GL_RENDERER {info['gl_renderer']}, GL_VERSION {info['gl_version']}")
    print(f"frames: drew with {info.get('fragment_shader', 'unknown')} (data folder "
          f"{info.get('data_folder', 'unknown')}), {info.get('backend', 'unknown')}")
    print("frames: " + use_reference_set(paths, info, writing=paths.writing_set))
    note = renderer_note(info, stored_renderer(paths))
    if note:
        print("frames: " + note)
    return True, info


def describe(result, paths):
    """The lines one case prints: a pass in one line, a failure with everything needed to act.
    Named as ctest names it: frames.<case>, frames_osmesa.<case> through OSMesa."""
    f = result.figures
    prefix = "frames_osmesa" if paths.backend == "osmesa" else "frames"
    if result.status == "passed":
        if "interior_bad_percent" in f:
            return (f"{prefix}.{result.name}: passed (max difference {f.get('max_channel_diff')}/255;"
                    f" over {result.tolerance}: {f['interior_bad_percent']:.4f}% of pixels off the "
                    f"edges, {f['edge_bad_percent']:.4f}% on them)")
        return (f"{prefix}.{result.name}: passed (max difference {f.get('max_channel_diff')}/255, "
                f"{f.get('bad_percent', 0):.4f}% of pixels over {result.tolerance})")
    if result.status in ("updated", "added"):
        return f"{prefix}.{result.name}: {result.message}"
    edges = (f", off the edges; on them at most {f.get('max_edge_percent', 100):g}%"
             if "interior_bad_percent" in f else "")
    lines = [f"{prefix}.{result.name}: {result.status.upper()} (tolerance {result.tolerance}/255, "
             f"at most {result.max_bad_percent:g}% of pixels over it{edges})"]
    if result.message:
        lines.append("  " + result.message)
    lines += ["  " + line for line in result.text.strip().splitlines()]
    for role in ("expected", "actual", "diff"):
        if role in result.images:
            lines.append(f"  {role + ':':9} {result.images[role]}")
    if result.status in ("failed", "missing"):
        lines.append(f"  accept this frame:  {paths.accept_command([result.name])}")
        lines.append(f"  accept all changed: {paths.accept_command()}")
    return "\n".join(lines)


def save_result(paths, result):
    os.makedirs(paths.results_dir, exist_ok=True)
    write_text_atomic(os.path.join(paths.results_dir, result.name + ".json"),
                      json.dumps(dataclasses.asdict(result), indent=1) + "\n")


def saved_results(paths, suite):
    order = {case.name: i for i, case in enumerate(suite.cases)}
    results = []
    for file in glob.glob(os.path.join(paths.results_dir, "*.json")):
        data = read_json(file)
        if data:
            results.append(Result(**data))
    return sorted(results, key=lambda r: order.get(r.name, len(order)))


def refresh_report(paths, suite, gl_info):
    write_report(paths.report, saved_results(paths, suite), paths, gl_info,
                 renderer_note(gl_info, stored_renderer(paths)))
    # ctest runs the suite twice, EGL in <build>/tests/frames and OSMesa in its osmesa/: one page
    # holds every failing case of both, each with its accept command.
    top = (os.path.dirname(paths.work_dir) if os.path.basename(paths.work_dir) == "osmesa"
           else paths.work_dir)
    runs = []
    for title, folder, backend in (("EGL (the default backend)", top, paths.backend
                                    if top == paths.work_dir else ""),
                                   ("OSMesa", os.path.join(top, "osmesa"), "osmesa")):
        if not os.path.isdir(os.path.join(folder, "results")):
            continue
        run_paths = dataclasses.replace(paths, work_dir=folder, backend=backend,
                                        build_dir=paths.build_dir if folder == top else "")
        info = read_json(run_paths.gl_file, {}) or {}
        runs.append((title, saved_results(run_paths, suite), run_paths, info))
    if len(runs) > 1:
        write_combined_report(os.path.join(top, "every-backend.html"), runs)


def cmd_check(args, suite):
    """One ctest test: compare one case rendered by the fixture, add it to the report."""
    if len(args.names) != 1:
        raise SuiteError("check needs exactly one case name")
    case = suite.select(args.names)[0]
    paths = args.paths
    gl_info = read_json(paths.gl_file, {}) or {}
    use_reference_set(paths, gl_info)
    result = check_case(paths, case, update=updating_from_env(), gl_info=gl_info)
    with locked(paths.work_dir):
        save_result(paths, result)
        refresh_report(paths, suite, gl_info)
    print(describe(result, paths))
    note = renderer_note(gl_info, stored_renderer(paths), case.name)
    if note:
        print("  " + note)
    if not result.ok:
        print(f"  report: {paths.report}")
    return 0 if result.ok else 1


def cmd_run(args, suite, update):
    """Render the chosen cases in one process, compare them all, write the report."""
    paths = args.paths
    cases = suite.select(args.cases + args.names)
    start = time.monotonic()
    ok, gl_info = do_render(paths, suite, cases)
    drawn = any(os.path.isfile(paths.actual(case.name)) for case in cases)
    if not ok and not drawn and shader_error(gl_info.get("render_error", "")):
        # A shader that does not build is one failure, the compiler's, not one per case.
        message = gl_info["render_error"]
        refresh_report(paths, suite, gl_info)
        if args.junit:
            write_junit(args.junit, [], message)
        print(f"frames: the shaders do not build, no case was drawn:\n  {message}")
        print(f"frames: report: {paths.report}")
        return 1
    workers = max(1, min(4, os.cpu_count() or 1))
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        results = list(pool.map(lambda c: check_case(paths, c, update, gl_info), cases))
    for result in results:
        save_result(paths, result)
        print(describe(result, paths))
    refresh_report(paths, suite, gl_info)
    if args.junit:
        write_junit(args.junit, results, "" if ok else gl_info.get("render_error", ""),
                    paths.accept_command)
    bad = [r for r in results if not r.ok]
    seconds = time.monotonic() - start
    if update:
        written = [r.name for r in results if r.status in ("updated", "added")]
        unchanged = len([r for r in results if r.status == "passed"])
        print(f"frames: rewrote {len(written)} reference(s)"
              f"{': ' + ', '.join(written) if written else ''}; {unchanged} unchanged "
              f"(within tolerance, left as they were)")
        known = {case.name for case in suite.cases}
        for stale in sorted(glob.glob(os.path.join(paths.references, "*.png"))):
            name = os.path.splitext(os.path.basename(stale))[0]
            if name not in known:
                print(f"frames: note: {stale} belongs to no case (delete it if the case is gone)")
    print(f"frames: {len(results) - len(bad)} of {len(results)} cases passed in {seconds:.2f} s"
          + ("" if ok else " (the render failed)"))
    if bad:
        print(f"frames: report: {paths.report}")
        if not update:
            print(f"frames: accept all changed frames: {paths.accept_command()}")
    return 0 if not bad and ok else 1


def cmd_docs(args, suite):
    """The report's figures for docs/regression-testing.md, rendered by `render` from the
    suite's own scenes."""
    figures = [case for case in suite.cases if case.figure]
    ok, _, stderr = render(args.paths, suite, figures, args.out_dir)
    if not ok:
        print("frames: render failed:\n" + stderr, file=sys.stderr)
        return 1
    print(f"frames: wrote {len(figures)} figures into {args.out_dir}")
    return 0


def main(argv):
    try:
        args = parse_args(argv)
        suite = load_suite(args.manifest)
        if not os.path.isfile(args.paths.phong_demo):
            raise SuiteError(f"{args.paths.phong_demo}: no such program (build it, or pass "
                             f"--build-dir / --phong-demo)")
        if args.command == "render":
            ok, _ = do_render(args.paths, suite, suite.select(args.cases + args.names))
            return 0 if ok else 1
        if args.command == "check":
            return cmd_check(args, suite)
        if args.command == "docs":
            return cmd_docs(args, suite)
        if args.renderer_set and args.command != "update":
            raise SuiteError("--renderer-set goes with update: it writes a renderer's set")
        args.paths.writing_set = args.renderer_set
        return cmd_run(args, suite, update=args.command == "update")
    except SuiteError as e:
        print(f"frames: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
