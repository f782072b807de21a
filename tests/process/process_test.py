#!/usr/bin/env python3
"""The one child runner (src/process/child_process.h), and the program's children through it.

- Outcomes: an exec'd program's exit code and captured output, a forked work child's exit code,
  output and last progress line, a crash (the signal), a child past its memory limit
  (out-of-memory), a program that does not exist (127), a child past its time limit (killed,
  with what it started).
- No child outlives its parent: a looping child (forked work, and an exec'd shell with a
  `sleep` of its own in its group) is gone, group and all, after SIGINT, SIGTERM, SIGHUP and
  SIGKILL of the parent; the first three also make the parent say it was interrupted.
- Phases bounded in CPU time: a child that sleeps 2 s is not stopped by its phase's 0.5 s of
  CPU time; in its next phase, a loop is, at 0.5 s of CPU time, and the outcome says which phase.
- A child's folder (ChildSpec::remove_if_orphaned) is removed by its watchdog when the parent is
  killed with -9: the folder, its subfolder and a link in it go; what the link points to stays.
- The real program: `grade loop.frag` stopped by Ctrl+C, and a class run (`grade DIR`) stopped
  by Ctrl+C, SIGTERM or kill -9, leave no process of theirs behind and no temporary folder.

usage: process_test.py PHONG_DEMO_EXE SOURCE_DIR   (the probe: $PHONG_CHILD_PROBE)
"""
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, run_script  # noqa: E402


def processes():
    """{pid: (ppid, pgrp, state, cmdline)} of every process alive now (zombies left out)."""
    found = {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/stat") as f:
                stat = f.read()
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmdline = f.read().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        if fields[0] != "Z":
            found[int(pid)] = (int(fields[1]), int(fields[2]), fields[0], cmdline)
    return found


def left_after(predicate, seconds=10.0):
    """The processes that `predicate(pid, info)` picks, once they have had `seconds` to go."""
    deadline = time.monotonic() + seconds
    while True:
        left = {pid: info for pid, info in processes().items() if predicate(pid, info)}
        if not left or time.monotonic() > deadline:
            return left
        time.sleep(0.1)


def read_line(process, wanted, seconds):
    """The first line of the process's stdout that is `wanted`, or "" after `seconds`."""
    deadline = time.monotonic() + seconds
    pending = b""
    while time.monotonic() < deadline:
        ready, _, _ = select.select([process.stdout], [], [], 0.2)
        if not ready:
            continue
        chunk = os.read(process.stdout.fileno(), 4096)
        if not chunk:
            return ""
        pending += chunk
        for line in pending.decode(errors="replace").splitlines():
            if line == wanted:
                return line + "\n"
    return ""


def children_of(pid):
    return {child: info for child, info in processes().items() if info[0] == pid}


def check_outcomes(probe):
    done = subprocess.run([probe, "outcomes"], capture_output=True, text=True, timeout=60)
    lines = {line.split()[0]: line for line in done.stdout.splitlines() if line}
    check("an exec'd program: its exit code and both outputs, captured",
          lines.get("exec", "").startswith("exec exited exit=7 ") and "out=[to-out\n]" in
          done.stdout and "err=[to-err\n]" in done.stdout, done.stdout)
    check("a forked work child: its exit code, its output and its last progress line",
          "work exited exit=5" in lines.get("work", "") and "out=[work-out]" in lines["work"] and
          "progress=[second]" in lines["work"], done.stdout)
    check("a crash is the signal that ended it", "crash signalled exit=0 signal=11" in
          lines.get("crash", ""), done.stdout)
    if "ASAN_OPTIONS" not in os.environ:  # no address-space limit holds ASan's shadow memory
        check("a child past its memory limit is out of memory",
              lines.get("memory", "").startswith("memory out-of-memory"), done.stdout)
    check("a program that does not exist exits 127", "missing exited exit=127" in
          lines.get("missing", ""), done.stdout)
    done = subprocess.run([probe, "timeout"], capture_output=True, text=True, timeout=60)
    check("a child past its time limit is killed", "timeout timed-out" in done.stdout,
          done.stdout + done.stderr)
    started = [int(line.split()[1]) for line in done.stdout.splitlines()
               if line.startswith("sleeping ")]
    check("... what it started had started", len(started) == 1, done.stdout)
    left = left_after(lambda pid, info: pid in started, 5)
    check("... and is gone with it", not left, str(left))


def check_signals(probe):
    for mode in ("work-loop", "exec-loop"):
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGKILL):
            parent = subprocess.Popen([probe, mode], stdout=subprocess.PIPE, text=True)
            started = read_line(parent, "started", 30)
            deadline = time.monotonic() + 10
            groups = set()
            while time.monotonic() < deadline:  # the child, its watchdog, what the shell starts
                groups = {info[1] for info in children_of(parent.pid).values()}
                if groups and (mode == "work-loop" or any(
                        info[3].startswith("sleep 987654") for info in processes().values()
                        if info[1] in groups)):
                    break
                time.sleep(0.05)
            name = f"{mode}, {signal.Signals(sig).name} of the parent"
            if started != "started\n" or len(groups) != 1:
                check(f"{name}: the child started in a group of its own", False,
                      f"{started!r}, groups {groups}")
                parent.kill()
                parent.wait()
                continue
            time.sleep(0.3)  # looping now
            parent.send_signal(sig)
            try:
                parent.wait(timeout=20)
            except subprocess.TimeoutExpired:
                parent.kill()
                parent.wait()
                check(f"{name}: the parent ends", False, "still running 20 s after the signal")
            # What it printed, without waiting for the pipe's end: a survivor would hold it.
            os.set_blocking(parent.stdout.fileno(), False)
            try:
                out = parent.stdout.read() or ""
            except (OSError, TypeError):
                out = ""
            parent.stdout.close()
            if sig != signal.SIGKILL:
                check(f"{name}: the parent ends the child and says it was interrupted",
                      parent.returncode == 1 and "error interrupted (" in out, out)
            group = groups.pop()
            left = left_after(lambda pid, info: info[1] == group)
            check(f"{name}: no process of the child's group is left", not left, str(left))
            if left:  # a failure leaves nothing running either
                os.killpg(group, signal.SIGKILL)


def check_phases(probe):
    done = subprocess.run([probe, "phases"], capture_output=True, text=True, timeout=60)
    fields = dict(f.split("=", 1) for f in done.stdout.split()[2:] if "=" in f)
    check("a phase's CPU bound leaves a sleeping child be, and stops the next phase's loop",
          done.stdout.startswith("phases timed-out ") and fields.get("phase") == "1" and
          fields.get("over_cpu") == "1" and 0.5 <= float(fields.get("cpu", 0)) < 1.5 and
          float(fields.get("seconds", 0)) >= 2.0, done.stdout + done.stderr)


def check_orphan_folder(probe):
    with tempfile.TemporaryDirectory(prefix="phong_orphan_test_") as tmp:
        folder = os.path.join(tmp, "work")
        os.makedirs(os.path.join(folder, "sub"))
        for name in ("a", os.path.join("sub", "b")):
            open(os.path.join(folder, name), "w").write("x")
        kept = os.path.join(tmp, "kept")
        open(kept, "w").write("not the child's")
        os.symlink(kept, os.path.join(folder, "link"))
        parent = subprocess.Popen([probe, "orphan", folder], stdout=subprocess.PIPE, text=True)
        started = read_line(parent, "started", 30)
        time.sleep(0.3)
        parent.kill()
        parent.wait()
        parent.stdout.close()
        deadline = time.monotonic() + 10
        while os.path.exists(folder) and time.monotonic() < deadline:
            time.sleep(0.1)
        check("kill -9 of the parent: the watchdog removes the child's folder, not what a link "
              "in it points to", started == "started\n" and not os.path.exists(folder) and
              os.path.exists(kept), f"{started!r}, {os.listdir(tmp)}")
        left = left_after(lambda pid, info: folder in info[3])
        check("... and no process of it is left", not left, str(left))


def temp_left(private, seconds=10.0):
    """What is left in a private TMPDIR once its processes have had `seconds` to go."""
    deadline = time.monotonic() + seconds
    while os.listdir(private) and time.monotonic() < deadline:
        time.sleep(0.1)
    return os.listdir(private)


def write_looping(source_dir, path):
    with open(os.path.join(source_dir, "shaders", "phong.frag"), encoding="utf-8") as f:
        text = f.read()
    with open(path, "w", encoding="utf-8") as f:
        f.write(text.replace("vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {",
                             "vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) {\n"
                             "  for (int j = 0; j < lightCount;) { Kd = Kd * 0.5 + 0.1; }", 1))


def check_program(exe, source_dir):
    with tempfile.TemporaryDirectory(prefix="phong_process_test_") as tmp:
        looping = os.path.join(tmp, "loop.frag")
        write_looping(source_dir, looping)
        mentions = lambda pid, info: tmp in info[3]  # noqa: E731
        private = os.path.join(tmp, "tmpdir")  # the gradings' TMPDIR: what they leave shows
        os.mkdir(private)
        env = dict(os.environ, TMPDIR=private)
        grade = subprocess.Popen([exe, "grade", looping, "--timeout", "60"], env=env,
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(4)  # building, then drawing the loop
        grade.send_signal(signal.SIGINT)
        try:
            _, err = grade.communicate(timeout=20)
            check("Ctrl+C on grade loop.frag stops it at once, in one line",
                  grade.returncode == 1 and "interrupted (Ctrl+C): nothing was graded" in err,
                  err)
        except subprocess.TimeoutExpired:  # a survivor may hold its pipes: no wait for them
            grade.kill()
            check("Ctrl+C on grade loop.frag stops it", False, "still running 20 s after Ctrl+C")
        left = left_after(mentions)
        check("... and leaves nothing running", not left, str(left))
        left = temp_left(private)
        check("... and no temporary folder", not left, str(left))

        # The mutants' frames drawn ahead: a class draws them before its first student.
        subprocess.run([exe, "grade", "--draw-mutants"], capture_output=True, timeout=600)
        students = os.path.join(tmp, "class")
        os.mkdir(students)
        for name in ("ana", "ben", "cai"):
            shutil.copy(looping, os.path.join(students, name + ".frag"))
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
            report = os.path.join(tmp, f"report_{sig}")
            run = subprocess.Popen([exe, "grade", students, "--jobs", "2", "--timeout", "60",
                                    "--report", report], stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True, env=env)
            # The students' own `grade FILE --json` (not the class run, nor its watchdogs),
            # once two have started (after the class's look at the mutants' frames).
            grading = set()
            for _ in range(40):
                time.sleep(0.5)
                grading = {pid for pid, info in processes().items()
                           if students in info[3] and "--json" in info[3]}
                if len(grading) >= 2:
                    break
            time.sleep(2)  # into the loop
            run.send_signal(sig)
            try:
                _, err = run.communicate(timeout=20)
            except subprocess.TimeoutExpired:  # a survivor may hold its pipes: no wait for them
                run.kill()
                err = "still running 20 s after the signal"
            name = {signal.SIGINT: "Ctrl+C"}.get(sig, signal.Signals(sig).name)
            check(f"{name} of a class run: its students' gradings had started",
                  len(grading) >= 2, str(grading))
            if sig != signal.SIGKILL:
                check(f"{name} of a class run: it says so", run.returncode == 1 and
                      f"interrupted ({name}): the class was not graded" in err, err)
            left = left_after(mentions)
            check(f"{name} of a class run: no grading of it is left", not left, str(left))
            left = temp_left(private)
            check(f"{name} of a class run: no temporary folder is left", not left, str(left))


def main(exe, source_dir):
    probe = os.environ.get("PHONG_CHILD_PROBE", "")
    if not os.access(probe, os.X_OK):
        check("$PHONG_CHILD_PROBE names the probe", False, probe)
        return
    check_outcomes(probe)
    check_signals(probe)
    check_phases(probe)
    check_orphan_folder(probe)
    check_program(exe, source_dir)


if __name__ == "__main__":
    run_script(main, __doc__)
