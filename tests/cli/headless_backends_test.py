#!/usr/bin/env python3
"""The headless backends through the real binary.

- phong-demo does not need libOSMesa to start: it is not among the libraries the binary (or
  anything it links) needs at load time, by readelf and by ldd.
- With libOSMesa out of reach ($PHONG_OSMESA_LIBRARY naming a file that is not there, as on a
  Mesa 25.1 machine), `render` still renders through EGL, `--backend osmesa` fails with one line
  that says what is missing, and `--backend auto --verbose` says which backend it used.
- `--backend egl` and `--backend osmesa` render the same scene within the suite's tolerance.
- In a build without OSMesa (PHONG_OSMESA=OFF), `--version` says so, everything renders through
  EGL, and `--backend osmesa` says in one line that this build has none; the comparison of the
  two backends is skipped, with that reason.
- `--list-devices` lists at least Mesa's software device; `--device` past the last one, or with
  --backend osmesa, is refused in one line.

usage: headless_backends_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import os
import sys
import shutil
import subprocess
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, osmesa_built, run_script, skip  # noqa: E402



def run(exe, *args, env=None):
    full_env = dict(os.environ)
    full_env.update(env or {})
    return subprocess.run([exe, *args], capture_output=True, text=True, timeout=60, env=full_env)


def main(exe, source):
    scene = os.path.join(source, "assets", "scenes", "default.json")
    needed = subprocess.run(["readelf", "-d", exe], capture_output=True, text=True).stdout
    check("readelf: libOSMesa is not NEEDED", "NEEDED" in needed and "OSMesa" not in needed,
          needed)
    if shutil.which("ldd"):
        # What the binary itself pulls in: not what a preload adds (scripts/sanitize.sh does).
        plain = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
        closure = subprocess.run(["ldd", exe], capture_output=True, text=True, env=plain).stdout
        check("ldd: nothing loads libOSMesa", "libOSMesa" not in closure, closure)

    built = osmesa_built(exe)
    with tempfile.TemporaryDirectory(prefix="phong_backends_") as tmp:
        no_osmesa = {"PHONG_OSMESA_LIBRARY": os.path.join(tmp, "absent", "libOSMesa.so.8")}
        out = os.path.join(tmp, "auto.png")
        done = run(exe, "render", scene, "-o", out, "--width", "64", "--height", "48",
                   "--verbose", env=no_osmesa)
        check("without OSMesa, auto renders", done.returncode == 0 and os.path.exists(out),
              done.stderr)
        check("--verbose names the backend", "backend: EGL (surfaceless)" in done.stderr,
              done.stderr)
        done = run(exe, "render", scene, "-o", os.path.join(tmp, "o.png"), "--backend", "osmesa",
                   env=no_osmesa)
        lines = done.stderr.splitlines()
        why = ("this build has no OSMesa backend" if not built else "libOSMesa is not installed")
        check("without OSMesa, --backend osmesa fails in one line",
              done.returncode == 1 and len(lines) == 1 and
              lines[0].startswith("phong-demo: error: OSMesa: " + why),
              done.stderr)
        check("... and writes nothing", not os.path.exists(os.path.join(tmp, "o.png")))

        if built:
            frames = {}
            for backend in ("egl", "osmesa"):
                frames[backend] = os.path.join(tmp, backend + ".png")
                done = run(exe, "render", scene, "-o", frames[backend], "--backend", backend)
                check(f"--backend {backend} renders", done.returncode == 0, done.stderr)
            done = run(exe, "compare", frames["osmesa"], frames["egl"])
            check("EGL and OSMesa agree within 3/255", done.returncode == 0,
                  done.stdout + done.stderr)
        else:
            skip("EGL against OSMesa: this build has no OSMesa backend (PHONG_OSMESA=OFF)")
            done = run(exe, "render", scene, "-o", os.path.join(tmp, "egl.png"))
            check("without OSMesa built, render renders through EGL", done.returncode == 0,
                  done.stderr)

        done = run(exe, "render", "--list-devices")
        check("--list-devices lists a device", done.returncode == 0 and "0: " in done.stdout,
              done.stdout + done.stderr)
        count = len([l for l in done.stdout.splitlines() if l[:1].isdigit()])
        done = run(exe, "render", scene, "-o", os.path.join(tmp, "d.png"), "--device",
                   str(count))
        check("--device past the last is one line, exit 1",
              done.returncode == 1 and len(done.stderr.splitlines()) == 1 and
              f"no device {count}" in done.stderr, done.stderr)
        done = run(exe, "render", scene, "-o", os.path.join(tmp, "d.png"), "--device", "0",
                   "--backend", "osmesa")
        check("--device with --backend osmesa is bad usage", done.returncode == 2, done.stderr)
        done = run(exe, "render", scene, "-o", os.path.join(tmp, "d.png"), "--backend", "vulkan")
        check("an unknown backend is bad usage",
              done.returncode == 2 and "--backend must be auto, egl or osmesa" in done.stderr,
              done.stderr)


if __name__ == "__main__":
    run_script(main, __doc__)
