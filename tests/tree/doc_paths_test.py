#!/usr/bin/env python3
"""Every repository path that a comment or a doc names exists in the repository.

Comments and docs cite files (`docs/lighting.md`, `src/util/files.h`, `tests/references/`): a
citation of a file a user's clone lacks is a broken promise. This reads src/, shaders/, tests/,
bench/, tools/, scripts/, fuzz/, docs/ and README.md, finds every token that starts with one of the
repository's top folders, and checks that it names a file or folder.

usage: doc_paths_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

TOP = ("src", "docs", "shaders", "assets", "tests", "bench", "tools", "scripts", "fuzz")
# A path: a top folder, then name characters and slashes; a trailing dot or comma is prose.
PATH = re.compile(r"(?<![\w./-])((?:%s)/[\w./-]*[\w/])" % "|".join(TOP))
# Names that are patterns or outputs, not files of the tree.
GENERATED = re.compile(r"[*<>{}]|NNNN|XXXXXX|/build|^tests/frames/report")


def exists(root, cited):
    """As written from the root; an #include from src/ or tests/; a stem ("shaders/phong" for
    shaders/phong.{vert,frag})."""
    for base in (root, root / "src", root / "tests"):
        if (base / cited).exists() or list((base / cited).parent.glob(pathlib.Path(cited).name + ".*")):
            return True
    return False


def main(root):
    root = pathlib.Path(root)
    files = [root / "README.md"]
    for top in TOP:
        files += [p for p in (root / top).rglob("*") if p.is_file() and p.suffix in
                  (".h", ".cpp", ".c", ".md", ".py", ".sh", ".txt", ".frag", ".vert", ".json")]
    missing = []
    for path in files:
        text = path.read_text(errors="replace")
        for match in PATH.finditer(text):
            cited = match.group(1).rstrip("/.")
            pattern = text[match.end():match.end() + 1] in ("*", "{", "<")
            if pattern or GENERATED.search(cited) or exists(root, cited):
                continue
            line = text.count("\n", 0, match.start()) + 1
            missing.append(f"{path.relative_to(root)}:{line}: names {cited}, which is not here")
    for line in missing:
        print("doc_paths_test: " + line)
    print(f"doc_paths_test: {len(files)} files read, {len(missing)} missing paths")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]) if len(sys.argv) == 2 else 2)
