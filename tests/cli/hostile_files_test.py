#!/usr/bin/env python3
"""Hostile files and paths, through the real binary: never hang, never destroy a file, say which
file and what is wrong in one line.

Every row runs `phong-demo` under a time limit (a hang fails the row, not CI) in a fresh temporary
folder holding a copy of the default cube model and a scene for it. FIFOs are made with mkfifo;
device nodes with mknod inside that folder, never the real /dev (root only: those rows are
skipped, and say so, for other users).

usage: hostile_files_test.py PHONG_DEMO_EXE SOURCE_DIR
"""
import json
import os
import sys
import pathlib
import shutil
import stat
import subprocess
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from script_checks import check, fail, run_script, skip  # noqa: E402

TIME_LIMIT_S = 20


def run(exe, *args, cwd):
    try:
        done = subprocess.run([exe, *args], cwd=cwd, capture_output=True, text=True,
                              timeout=TIME_LIMIT_S)
    except subprocess.TimeoutExpired:
        return None
    return done


def row(name, done, code, fragment=None):
    """The run ended within the limit, with `code` and one stderr line holding `fragment`."""
    if done is None:
        fail(f"{name}: still running after {TIME_LIMIT_S} s (a hang)")
        return
    err_lines = [line for line in done.stderr.splitlines() if line]
    problems = []
    if done.returncode != code:
        problems.append(f"exit {done.returncode}, wanted {code}")
    if fragment is not None:
        if len(err_lines) != 1:
            problems.append(f"{len(err_lines)} lines on stderr, wanted 1")
        elif fragment not in err_lines[0] or not err_lines[0].startswith("phong-demo: "):
            problems.append(f"stderr lacks '{fragment}'")
    if problems:
        fail(f"{name}: {'; '.join(problems)}\n    stderr: {done.stderr.strip()}")
    else:
        print(f"ok  {name}")


def mknod(path, major, minor):
    if os.geteuid() != 0:
        skip(f"{path.name} (mknod needs root)")
        return False
    os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(major, minor))
    return True


def is_char_device(path):
    return stat.S_ISCHR(os.lstat(path).st_mode)


def main(exe, source):
    source = pathlib.Path(source)
    with tempfile.TemporaryDirectory(prefix="phong_hostile_") as tmp:
        d = pathlib.Path(tmp)
        model = d / "model"
        shutil.copytree(source / "assets" / "models", model)
        scene = json.loads((source / "assets" / "scenes" / "default.json").read_text())
        scene["mesh"] = "model/cube.gltf"
        scene["render"] = {"width": 32, "height": 24}
        scene_path = d / "s.json"
        scene_path.write_text(json.dumps(scene))
        s = str(scene_path)

        def scene_with(name, **fields):
            path = d / name
            path.write_text(json.dumps({**scene, **fields}))
            return str(path)

        def render(*args):
            return run(exe, "render", *args, cwd=d)

        # --- outputs -----------------------------------------------------------------------
        if mknod(d / "null", 1, 3):
            row("-o a character device (/dev/null's numbers)", render(s, "-o", str(d / "null")), 0)
            check("-o null", is_char_device(d / "null"), "the device node was replaced by a file")
        if mknod(d / "full", 1, 7):
            row("-o a full device (/dev/full's numbers)", render(s, "-o", str(d / "full")), 1,
                "No space left on device")
            check("-o full", is_char_device(d / "full"), "the device node was replaced by a file")
        before = scene_path.read_bytes()
        row("-o the scene itself", render(s, "-o", s), 1, "output is the input")
        check("-o scene", scene_path.read_bytes() == before, "the scene was changed")
        gltf = model / "cube.gltf"
        gltf_bytes = gltf.read_bytes()
        row("-o the model itself", render(str(gltf), "-o", str(gltf)), 1, "output is the input")
        row("-o the scene's model", render(s, "-o", str(gltf)), 1, "output is the input")
        check("-o model", gltf.read_bytes() == gltf_bytes, "the model was changed")
        target = d / "real.png"
        target.write_bytes(b"old")
        (d / "link.png").symlink_to("real.png")
        row("-o a symlink to a file", render(s, "-o", str(d / "link.png")), 0)
        check("-o link", (d / "link.png").is_symlink(), "the link was replaced by a file")
        check("-o link", target.read_bytes()[:4] == b"\x89PNG", "the link's target is no PNG")
        long_name = "n" * 250 + ".png"  # 254 bytes: fits NAME_MAX, so must its temporary
        row("-o a 254-byte name", render(s, "-o", str(d / long_name)), 0)
        check("-o long", (d / long_name).exists(), "no PNG at the long name")

        # --- compare -------------------------------------------------------------------------
        a, b = d / "a.png", d / "b.png"
        row("render a.png", render(s, "-o", str(a)), 0)
        shutil.copy(a, b)
        a_bytes = a.read_bytes()
        row("compare --diff EXPECTED", run(exe, "compare", str(a), str(b), "--diff", str(a), cwd=d),
            2, "output is the input")
        check("--diff EXPECTED", a.read_bytes() == a_bytes, "the reference was overwritten")
        os.mkfifo(d / "fifo.png")
        row("compare FIFO", run(exe, "compare", str(d / "fifo.png"), str(b), cwd=d), 2,
            "is not a regular file (a FIFO)")
        if mknod(d / "zero", 1, 5):
            row("compare a /dev/zero node", run(exe, "compare", str(d / "zero"), str(b), cwd=d), 2,
                "is not a regular file (a character device)")
        (d / "folder").mkdir()
        row("compare DIR", run(exe, "compare", str(d / "folder"), str(b), cwd=d), 2,
            "folder: is a folder")

        # --- inputs --------------------------------------------------------------------------
        os.mkfifo(d / "fifo.gltf")
        row("render a FIFO .gltf", render(str(d / "fifo.gltf"), "-o", str(d / "x.png")), 1,
            "is not a regular file (a FIFO)")
        (d / "dir.gltf").mkdir()
        row("render a folder .gltf", render(str(d / "dir.gltf"), "-o", str(d / "x.png")), 1,
            "dir.gltf: is a folder")
        (d / "loop.gltf").symlink_to("loop.gltf")
        row("a scene whose mesh is a folder",
            render(scene_with("m1.json", mesh="dir.gltf"), "-o", str(d / "x.png")), 1,
            "mesh: is a folder")
        row("a scene whose mesh is a FIFO",
            render(scene_with("m2.json", mesh="fifo.gltf"), "-o", str(d / "x.png")), 1,
            "mesh: is not a regular file (a FIFO)")
        row("a scene whose mesh is a symlink loop",
            render(scene_with("m3.json", mesh="loop.gltf"), "-o", str(d / "x.png")), 1,
            "mesh: too many levels of symbolic links")
        (d / "loop.json").symlink_to("loop.json")
        row("a scene path that is a symlink loop", render(str(d / "loop.json"), "-o", "x.png"), 1,
            "loop.json: too many levels of symbolic links")
        big_number = d / "overflow.json"
        big_number.write_text(json.dumps(scene).replace('"fov_y_deg": 45', '"fov_y_deg": 1e309'))
        row("1e309 in a scene", render(str(big_number), "-o", str(d / "x.png")), 1,
            "camera.fov_y_deg: number out of range")
        duplicate = d / "duplicate.json"
        duplicate.write_text(json.dumps(scene)[:-1] + ', "ambient": [0, 0, 0]}')
        row("a key given twice", render(str(duplicate), "-o", str(d / "x.png")), 1,
            "ambient: key given twice")
        huge = d / "huge.json"
        with open(huge, "wb") as f:
            f.truncate(200 << 20)  # sparse: 200 MB on paper, nothing on disk
        row("a 200 MB scene", render(str(huge), "-o", str(d / "x.png")), 1,
            "is larger than 8 MiB, the limit for scene files")

        # --- what a model points at ----------------------------------------------------------
        def model_variant(folder, edit):
            copy = d / folder
            shutil.copytree(model, copy)
            edit(copy)
            return str(copy / "cube.gltf")

        def fifo_buffer(copy):
            (copy / "cube.bin").unlink()
            os.mkfifo(copy / "cube.bin")
        row("a buffer that is a FIFO",
            render(model_variant("m_fifo", fifo_buffer), "-o", str(d / "x.png")), 1,
            "cube.bin: is not a regular file (a FIFO)")

        outside = d / "outside.png"
        shutil.copy(model / "cube_color.png", outside)
        def linked_texture(copy):
            (copy / "cube_color.png").unlink()
            (copy / "cube_color.png").symlink_to(outside)
        row("a texture symlinked out of the model's folder",
            render(model_variant("m_link", linked_texture), "-o", str(d / "x.png")), 1,
            "leads outside the model's folder")

        def tiny_jpeg(copy):
            (copy / "cube_color.png").write_bytes(b"\xff\xd8\xff\xdb\x00\x43\x00\x01\x02")
        row("a 9-byte JPEG texture",
            render(model_variant("m_jpeg", tiny_jpeg), "-o", str(d / "x.png")), 1,
            "not a readable JPEG")

        def gif_texture(copy):
            (copy / "cube_color.png").write_bytes(b"GIF89a\x01\x00\x01\x00\x00\x00\x00;")
        row("a GIF texture", render(model_variant("m_gif", gif_texture), "-o", str(d / "x.png")),
            1, "is a GIF image; glTF textures must be PNG or JPEG")

        leftovers = [p.name for p in d.iterdir() if ".tmp-" in p.name]
        check("temporaries", not leftovers, f"temporary files left: {leftovers}")


if __name__ == "__main__":
    run_script(main, __doc__)
