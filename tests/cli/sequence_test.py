#!/usr/bin/env python3
"""`render --animate`: sequences to numbered PNGs, an MP4 and a GIF, through the real binary.

- The frames are what single renders of the scene at each step give: a sweep's first and last
  frames equal `--set` renders of its two ends (exactly: same process path, same GL), a frame
  between them the `--set` render of the values between (two sweeps at once), an orbit's
  first frame equals the scene unmoved.
- ffprobe reads the frame count, size and codec back from the MP4 (H.264, yuv420p) and the GIF.
- Away from a terminal, the progress is one summary line on stderr; on a terminal (a pty here),
  a bar redrawn in place, then the summary.
- A bad spec is bad usage (2); a frame that fails the scene's checks, or an odd size for H.264,
  is one line (1) and nothing is written; Ctrl+C, SIGTERM and SIGHUP stop the render and leave
  nothing either, not even the output folder the run made.

usage: sequence_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import json
import os
import sys
import pty
import select
import signal
import subprocess
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, run_script  # noqa: E402
import time



def run(exe, *args, timeout=120):
    return subprocess.run([exe, *args], capture_output=True, text=True, timeout=timeout)


def probe(path):
    done = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                           "-show_entries", "stream=codec_name,width,height,pix_fmt,nb_read_frames",
                           "-of", "json", path], capture_output=True, text=True)
    streams = json.loads(done.stdout or "{}").get("streams", [{}])
    return streams[0] if streams else {}


def same(exe, a, b):
    return run(exe, "compare", a, b, "--tolerance", "0", "--max-bad-percent", "0").returncode == 0


def main(exe, source):
    scene = os.path.join(source, "assets", "scenes", "report.json")
    size = ["--width", "64", "--height", "48"]
    with tempfile.TemporaryDirectory(prefix="phong_sequence_") as tmp:
        out = os.path.join(tmp, "frames")
        mp4, gif = os.path.join(tmp, "a.mp4"), os.path.join(tmp, "a.gif")
        sweep = "lights[0].attenuation[1]=0:1"
        done = run(exe, "render", scene, *size, "--animate", sweep, "--animate",
                   "orbit:lights[1]:axis=0,0,1:turns=1", "--frames", "12", "--out-dir", out,
                   "--video", mp4, "--gif", gif)
        check("a 12-frame sequence renders", done.returncode == 0, done.stderr)
        names = sorted(os.listdir(out)) if os.path.isdir(out) else []
        check("numbered PNGs 0001..0012",
              names == [f"{i:04d}.png" for i in range(1, 13)], str(names))
        lines = [line for line in done.stderr.splitlines() if line]
        check("one summary line off a terminal",
              len(lines) == 1 and "12 frames in" in lines[0], done.stderr)
        for path, codec in ((mp4, "h264"), (gif, "gif")):
            info = probe(path)
            check(f"ffprobe: {os.path.basename(path)} is {codec}, 64x48, 12 frames",
                  info.get("codec_name") == codec and info.get("width") == 64 and
                  info.get("height") == 48 and str(info.get("nb_read_frames")) == "12", str(info))
        check("ffprobe: the MP4 is 4:2:0, as players want", probe(mp4).get("pix_fmt") == "yuv420p")

        master, slave = pty.openpty()
        process = subprocess.Popen([exe, "render", scene, *size, "--animate", sweep, "--frames",
                                    "8", "--out-dir", os.path.join(tmp, "tty")],
                                   stdout=subprocess.DEVNULL, stderr=slave)
        os.close(slave)
        shown = b""
        while True:
            ready, _, _ = select.select([master], [], [], 30)
            if not ready:
                break
            try:
                chunk = os.read(master, 4096)
            except OSError:  # the pty closes when the child ends
                break
            if not chunk:
                break
            shown += chunk
        process.wait(timeout=30)
        os.close(master)
        text = shown.decode(errors="replace")
        check("on a terminal: a bar redrawn in place, then the summary",
              process.returncode == 0 and "\r[" in text and "8/8 frames" in text and
              "8 frames in" in text, repr(text[-300:]))

        first, last = os.path.join(tmp, "first.png"), os.path.join(tmp, "last.png")
        run(exe, "render", scene, *size, "-o", first, "--set", "lights[0].attenuation[1]=0")
        run(exe, "render", scene, *size, "-o", last, "--set", "lights[0].attenuation[1]=1",
            "--only-light", "0")
        check("frame 1 is the sweep's first value (and the orbit's start)",
              same(exe, first, os.path.join(out, "0001.png")))
        done = run(exe, "render", scene, *size, "--animate", sweep, "--frames", "5", "--out-dir",
                   os.path.join(tmp, "only0"), "--only-light", "0")
        check("the last frame is the sweep's last value",
              done.returncode == 0 and same(exe, last, os.path.join(tmp, "only0", "0005.png")),
              done.stderr)
        # A frame between: the Scene mixed between the two ends (no JSON per frame) is the
        # scene with the value between them, set (frame 3 of 5: a quarter of c1 = 0 .. 2).
        middle = os.path.join(tmp, "middle.png")
        run(exe, "render", scene, *size, "-o", middle, "--set", "lights[0].attenuation[1]=1",
            "--set", "lights[0].diffuse=[0.5,0.5,0.5]", "--only-light", "0")
        done = run(exe, "render", scene, *size, "--animate", "lights[0].attenuation[1]=0:2",
                   "--animate", "lights[0].diffuse=[0,0,0]:[1,1,1]", "--frames", "5",
                   "--out-dir", os.path.join(tmp, "mixed"), "--only-light", "0")
        check("a frame between the ends is the scene with the values between them, set",
              done.returncode == 0 and same(exe, middle, os.path.join(tmp, "mixed", "0003.png")),
              done.stderr)

        for args, why in ((["--animate", "lights[0].attenuation[1]=0"], "a sweep without :TO"),
                          (["--animate", "orbit:sun"], "an orbit of nothing"),
                          (["--animate", sweep], "no --frames"),
                          (["--frames", "3", "--out-dir", out], "no --animate")):
            done = run(exe, "render", scene, *size, *args, "--video", os.path.join(tmp, "x.mp4"))
            check(f"bad usage: {why}", done.returncode == 2 and
                  len(done.stderr.splitlines()) == 1, done.stderr)
        nothing = os.path.join(tmp, "nothing")
        done = run(exe, "render", scene, *size, "--animate", "lights[3].cutoff_deg=10:200",
                   "--frames", "6", "--out-dir", nothing, "--video", os.path.join(tmp, "n.mp4"))
        check("a frame past the checks fails in one line",
              done.returncode == 1 and len(done.stderr.splitlines()) == 1 and
              "lights[3].cutoff_deg: must be in (0, 90]" in done.stderr, done.stderr)
        check("... and writes nothing, not even the folder it would have made",
              not os.path.exists(nothing) and not os.path.exists(os.path.join(tmp, "n.mp4")))
        done = run(exe, "render", scene, "--width", "63", "--height", "48", "--animate", sweep,
                   "--frames", "2", "--video", os.path.join(tmp, "odd.mp4"))
        check("an odd width for H.264 is one line",
              done.returncode == 1 and "even width and height" in done.stderr, done.stderr)

        # A video too large to be made in memory is refused before the first frame is drawn.
        done = run(exe, "render", scene, "--animate", "orbit:camera", "--frames", "100000",
                   "--gif", os.path.join(tmp, "huge.gif"))
        check("a GIF past its pixel budget is refused at once, in one line",
              done.returncode == 1 and len(done.stderr.splitlines()) == 1 and
              "a GIF is made in memory, at most 2 Gpx" in done.stderr and
              "nothing was rendered" in done.stderr and
              not os.path.exists(os.path.join(tmp, "huge.gif")), done.stderr)

        # Ctrl+C, `kill` and a closed terminal: each stops the sequence and cleans up alike.
        for sig, name in ((signal.SIGINT, "Ctrl+C"), (signal.SIGTERM, "SIGTERM"),
                          (signal.SIGHUP, "SIGHUP")):
            stopped = os.path.join(tmp, "stopped")
            process = subprocess.Popen([exe, "render", scene, *size, "--animate", "orbit:camera",
                                        "--frames", "100000", "--out-dir", stopped, "--video",
                                        os.path.join(tmp, "s.mp4")],
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            time.sleep(2.0)
            process.send_signal(sig)
            try:
                _, err = process.communicate(timeout=60)
                check(f"{name} stops the sequence with one line",
                      process.returncode == 1 and f"interrupted ({name})" in err, err)
            except subprocess.TimeoutExpired:
                process.kill()
                check(f"{name} stops the sequence", False, f"still running 60 s after {name}")
            left = os.listdir(stopped) if os.path.isdir(stopped) else []
            check(f"... and leaves nothing behind, not even the folder it made",
                  not os.path.exists(stopped) and not os.path.exists(os.path.join(tmp, "s.mp4")),
                  str(left[:5]))
        temporaries = [n for n in os.listdir(tmp) if ".tmp-" in n]
        check("no temporaries anywhere", not temporaries, str(temporaries))


if __name__ == "__main__":
    run_script(main, __doc__)
