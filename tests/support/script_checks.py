"""What the script tests of the real binary share: named checks that print `ok  NAME` or are
kept as failures, skips said out loud, and the entry point `PROGRAM PHONG_DEMO_EXE SOURCE_DIR`
that prints the failures and sets the exit code ctest reads.

Python 3 standard library only.
"""
import subprocess
import sys

failures = []
skipped = []


def check(name, condition, detail=""):
    """Records a failure (with `detail`) unless `condition` holds; prints ok otherwise."""
    if condition:
        print(f"ok  {name}")
    else:
        failures.append(f"{name}{': ' + detail if detail else ''}")


def fail(line):
    failures.append(line)


def skip(line):
    skipped.append(line)


def osmesa_built(exe):
    """Whether this build has the OSMesa backend (CMake's PHONG_OSMESA): `--version` says."""
    version = subprocess.run([exe, "--version"], capture_output=True, text=True,
                             timeout=30).stdout
    return not any(line.split()[:3] == ["OSMesa", "not", "built"]
                   for line in version.splitlines())


def processes_mentioning(text):
    """The pids of the processes whose command line holds `text` (a path of the test's own)."""
    import os
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if text.encode() in f.read():
                    found.append(pid)
        except OSError:
            pass
    return found


def run_script(main, usage):
    """Runs main(PHONG_DEMO_EXE, SOURCE_DIR) from the command line; exit 1 on any failure."""
    if len(sys.argv) != 3:
        print(usage)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2])
    for line in skipped:
        print(f"skipped  {line}")
    for line in failures:
        print(f"FAIL {line}")
    sys.exit(1 if failures else 0)
