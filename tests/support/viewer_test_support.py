"""Helpers for the viewer's end-to-end tests: an Xvfb display, the viewer process with its stderr
collected line by line, xdotool key events, PNG sizes, waiting for files.

Python 3 standard library only. A missing Xvfb or xdotool is a failure, never a skip:
scripts/install-deps.sh installs both.
"""

import json
import os
import select
import shutil
import struct
import subprocess
import sys
import threading
import time
import zlib


class TestFailure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise TestFailure(message)


def require_tools():
    for tool in ("Xvfb", "xdotool"):
        if shutil.which(tool) is None:
            raise TestFailure(
                f"{tool} is not installed; the viewer tests need it (scripts/install-deps.sh "
                "installs xvfb and xdotool)")


class Xvfb:
    """An X server on the first free display number (Xvfb -displayfd picks it: no races with
    other tests that start their own)."""

    def __init__(self, width=1600, height=1000):
        read_end, write_end = os.pipe()
        self.process = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write_end), "-r", "-screen", "0", f"{width}x{height}x24",
             "-nolisten", "tcp"],
            pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_end)
        number = b""
        deadline = time.monotonic() + 20
        while not number.endswith(b"\n"):
            ready, _, _ = select.select([read_end], [], [], max(0.0, deadline - time.monotonic()))
            chunk = os.read(read_end, 16) if ready else b""
            if not chunk:
                self.stop()
                raise TestFailure("Xvfb did not start (no display number within 20 s)")
            number += chunk
        os.close(read_end)
        self.display = ":" + number.decode().strip()

    def env(self, extra=None):
        env = dict(os.environ)
        env["DISPLAY"] = self.display
        env.update(extra or {})
        return env

    def stop(self):
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()


class Viewer:
    """`phong-demo view ...` on the Xvfb display; stderr lines are kept with their arrival
    time."""

    def __init__(self, exe, args, xvfb, extra_env=None, cwd=None):
        self.xvfb = xvfb
        self.lines = []  # (monotonic time, line)
        self.lock = threading.Lock()
        self.process = subprocess.Popen(
            [exe, "view", *args], env=xvfb.env(extra_env), stdout=subprocess.PIPE,
            stderr=subprocess.PIPE, text=True, cwd=cwd)
        self.reader = threading.Thread(target=self._read_stderr, daemon=True)
        self.reader.start()
        self.window = None

    def _read_stderr(self):
        for line in self.process.stderr:
            with self.lock:
                self.lines.append((time.monotonic(), line.rstrip("\n")))

    def stderr_text(self):
        with self.lock:
            return "\n".join(line for _, line in self.lines)

    def wait_for_line(self, predicate, timeout, since=0.0):
        """The first stderr line after `since` (monotonic) for which predicate is true, with its
        time; raises after `timeout` seconds."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self.lock:
                for stamp, line in self.lines:
                    if stamp >= since and predicate(line):
                        return stamp, line
            check(self.process.poll() is None,
                  f"the viewer exited ({self.process.returncode}) early:\n{self.stderr_text()}")
            time.sleep(0.02)
        raise TestFailure(f"no matching stderr line within {timeout} s; stderr:\n"
                          f"{self.stderr_text()}")

    def wait_for_window(self, timeout=60):
        try:
            found = subprocess.run(
                ["xdotool", "search", "--sync", "--onlyvisible", "--name", "^phong-demo"],
                env=self.xvfb.env(), capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            raise TestFailure(f"no viewer window within {timeout} s; stderr:\n"
                              f"{self.stderr_text()}")
        ids = found.stdout.split()
        check(found.returncode == 0 and ids, f"xdotool search failed: {found.stderr}")
        self.window = ids[0]
        # No window manager on Xvfb: give the window the input focus ourselves, so that XTEST
        # key events (real X events, as a keyboard makes) reach it.
        subprocess.run(["xdotool", "windowfocus", "--sync", self.window], env=self.xvfb.env(),
                       check=True, timeout=20)

    def resize(self, width, height):
        subprocess.run(["xdotool", "windowsize", "--sync", self.window, str(width), str(height)],
                       env=self.xvfb.env(), check=True, timeout=20)

    def keys(self, *keys):
        check(self.process.poll() is None, f"the viewer is gone:\n{self.stderr_text()}")
        subprocess.run(["xdotool", "key", "--delay", "40", *keys], env=self.xvfb.env(),
                       check=True, timeout=60)

    def move(self, x, y):
        """The pointer to (x, y) of the window, in window pixels (XTEST motion)."""
        subprocess.run(["xdotool", "mousemove", "--window", self.window, str(x), str(y)],
                       env=self.xvfb.env(), check=True, timeout=30)

    def click(self, x, y, modifier=None):
        """A left click at (x, y) of the window, with a modifier key held (\"ctrl\") if given."""
        held = ["keydown", modifier] if modifier else []
        released = ["keyup", modifier] if modifier else []
        subprocess.run(["xdotool", "mousemove", "--window", self.window, str(x), str(y), *held,
                        "click", "1", *released], env=self.xvfb.env(), check=True, timeout=30)

    def wait_exit(self, timeout=30):
        try:
            self.process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            raise TestFailure(f"the viewer did not exit within {timeout} s after Esc")
        self.reader.join(timeout=5)
        return self.process.returncode

    def kill(self):
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait()


def wait_for_file(path, timeout, viewer=None):
    """Waits until `path` exists (the viewer writes atomically: it is complete when it shows)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if os.path.exists(path):
            return
        if viewer is not None:
            check(viewer.process.poll() is None,
                  f"the viewer exited while waiting for {path}:\n{viewer.stderr_text()}")
        time.sleep(0.05)
    raise TestFailure(f"{path} did not appear within {timeout} s" +
                      (f"; stderr:\n{viewer.stderr_text()}" if viewer else ""))


def take_file(path, timeout, viewer):
    """Waits for `path`, moves it to `path`.N (so the next write can be waited for too) and
    returns the new name."""
    wait_for_file(path, timeout, viewer)
    root, ext = os.path.splitext(path)
    n = 1
    while os.path.exists(f"{root}.{n}{ext}"):
        n += 1
    kept = f"{root}.{n}{ext}"
    os.rename(path, kept)
    return kept


def png_size(path):
    with open(path, "rb") as f:
        header = f.read(24)
    check(header[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG")
    return struct.unpack(">II", header[16:24])


def load_json(path):
    with open(path) as f:
        return json.load(f)


def render_and_compare(exe, scene_path, screenshot, workdir, label, extra_env=None):
    """`phong-demo render` of the scene at the screenshot's size, then `phong-demo compare`
    (3/255, at most 0.1 % of pixels over): the F12 shot must be the headless render."""
    width, height = png_size(screenshot)
    reference = os.path.join(workdir, f"{label}.render.png")
    env = dict(os.environ)
    env.update(extra_env or {})
    rendered = subprocess.run(
        [exe, "render", scene_path, "-o", reference, "--width", str(width), "--height",
         str(height)], capture_output=True, text=True, env=env, timeout=120)
    check(rendered.returncode == 0, f"phong-demo render {scene_path} failed: {rendered.stderr}")
    diff = os.path.join(workdir, f"{label}.diff.png")
    compared = subprocess.run(
        [exe, "compare", reference, screenshot, "--tolerance", "3", "--max-bad-percent", "0.1",
         "--diff", diff], capture_output=True, text=True, timeout=120)
    check(compared.returncode == 0,
          f"{label}: the F12 screenshot {screenshot} is not `phong-demo render` of {scene_path} "
          f"({width}x{height}):\n{compared.stdout}{compared.stderr}(diff: {diff})")
    return compared.stdout


def run_test(body):
    """Runs body() and turns a TestFailure into exit code 1 with the message."""
    try:
        body()
    except TestFailure as failure:
        print(f"FAIL: {failure}", file=sys.stderr)
        sys.exit(1)
    print("PASS")


def read_xwd(path):
    """(width, height, rows of RGB bytes) of an xwd ZPixmap dump of a 24-bit TrueColor window."""
    with open(path, "rb") as f:
        data = f.read()
    fields = struct.unpack(">25I", data[:100])
    header_size, pixmap_format, depth = fields[0], fields[2], fields[3]
    width, height, byte_order = fields[4], fields[5], fields[7]
    bits_per_pixel, bytes_per_line = fields[11], fields[12]
    red_mask, green_mask, blue_mask, ncolors = fields[14], fields[15], fields[16], fields[19]
    check(pixmap_format == 2 and depth == 24 and bits_per_pixel == 32,
          f"xwd: expected a 24-bit ZPixmap at 32 bits per pixel, got format {pixmap_format} "
          f"depth {depth} bpp {bits_per_pixel}")
    check((red_mask, green_mask, blue_mask) == (0xFF0000, 0xFF00, 0xFF),
          f"xwd: unexpected colour masks {red_mask:x} {green_mask:x} {blue_mask:x}")
    pixels = data[header_size + 12 * ncolors:]
    order = "<" if byte_order == 0 else ">"
    rows = []
    for y in range(height):
        line = pixels[y * bytes_per_line:y * bytes_per_line + 4 * width]
        values = struct.unpack(f"{order}{width}I", line)
        rows.append(b"".join(struct.pack("BBB", v >> 16 & 255, v >> 8 & 255, v & 255)
                             for v in values))
    return width, height, rows


def write_png(path, width, height, rows):
    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    raw = b"".join(b"\x00" + row for row in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 6)))
        f.write(chunk(b"IEND", b""))


def screen_png(viewer, path):
    """The window as the X server shows it, as a PNG."""
    dump = path + ".xwd"
    subprocess.run(["xwd", "-silent", "-id", viewer.window, "-out", dump],
                   env=viewer.xvfb.env(), check=True, timeout=30)
    width, height, rows = read_xwd(dump)
    write_png(path, width, height, rows)
    return width, height, rows
