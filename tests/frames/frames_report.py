"""The one HTML report of a frame-suite run: each failing case with expected / actual / diff side by
side and the compare figures beside them, then the cases that passed. Standard library only."""

import datetime
import html
import os

from frames_common import renderer_label, write_text_atomic

STYLE = """
body { font: 14px/1.4 sans-serif; margin: 1.5em; background: #fafafa; color: #222; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.6em; }
.case { background: #fff; border: 1px solid #ddd; border-left: 6px solid #c62828;
        margin: 1em 0; padding: 0.8em; }
.case.missing { border-left-color: #ef6c00; }
.row { display: flex; gap: 1em; flex-wrap: wrap; align-items: flex-start; }
figure { margin: 0; } figcaption { font-size: 0.85em; color: #555; text-align: center; }
img { image-rendering: pixelated; border: 1px solid #ccc; background: #000; }
table.figures td { padding: 0 0.6em 0 0; vertical-align: top; }
pre { background: #f0f0f0; padding: 0.4em; overflow-x: auto; }
.passed { color: #2e7d32; } .note { color: #ef6c00; }
"""


def _figures_table(result):
    f = result.figures
    rows = [("tolerance", f"{result.tolerance}/255 per channel, at most "
                          f"{result.max_bad_percent:g}% of pixels")]
    if f:
        if not f.get("same_size", True):
            rows.append(("size", "the frames differ in size"))
        else:
            region = f.get("changed_region")
            box = (f"x {region['x0']}..{region['x1']}, y {region['y0']}..{region['y1']}"
                   if region else "none")
            psnr = f.get("psnr_db")
            rows += [
                ("max channel difference", f"{f.get('max_channel_diff')}/255"),
                ("pixels over tolerance", f"{f.get('bad_pixels')} of {f.get('total_pixels')} "
                                          f"({f.get('bad_percent', 0):.4f}%)"),
                ("RMSE", f"{f.get('rmse', 0):.4f}/255"),
                ("PSNR", "inf" if psnr is None else f"{psnr:.2f} dB"),
                ("changed region", box),
            ]
    cells = "".join(f"<tr><td>{html.escape(k)}</td><td>{html.escape(str(v))}</td></tr>"
                    for k, v in rows)
    return f"<table class='figures'>{cells}</table>"


def _image(path, role, report_dir):
    if not path or not os.path.isfile(path):
        return f"<figure><figcaption>{html.escape(role)}: none</figcaption></figure>"
    src = html.escape(os.path.relpath(path, report_dir))
    return (f"<figure><a href='{src}'><img src='{src}' alt='{html.escape(role)}'></a>"
            f"<figcaption>{html.escape(role)}</figcaption></figure>")


def _case_block(result, accept, report_dir):
    css = "case missing" if result.status == "missing" else "case"
    images = "".join(_image(result.images.get(role), role, report_dir)
                     for role in ("expected", "actual", "diff"))
    message = f"<p>{html.escape(result.message)}</p>" if result.message else ""
    return (f"<div class='{css}' id='{html.escape(result.name)}'>"
            f"<h3>{html.escape(result.name)}: {html.escape(result.status.upper())}</h3>"
            f"<p>{html.escape(result.shows)}</p>{message}"
            f"<div class='row'>{images}<div>{_figures_table(result)}</div></div>"
            f"<p>accept this frame:</p><pre>{html.escape(accept)}</pre></div>")


def write_report(path, results, paths, gl_info, note):
    """Writes the report atomically (ctest's per-case tests rewrite it one after another)."""
    report_dir = os.path.dirname(path)
    bad = [r for r in results if not r.ok]
    good = [r for r in results if r.ok]
    when = datetime.datetime.now().isoformat(timespec="seconds")
    parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>phong-demo frames</title>"
             f"<style>{STYLE}</style></head><body>",
             "<h1>phong-demo reference frames</h1>",
             f"<p>{len(results)} cases checked, <b>{len(bad)} failing</b>, {len(good)} passing "
             f"({html.escape(when)}). Rendered by {html.escape(renderer_label(gl_info))}.</p>"]
    if note:
        parts.append(f"<p class='note'>{html.escape(note)}</p>")
    if bad:
        parts.append("<p>Accept every changed frame with one command:</p>"
                     f"<pre>{html.escape(paths.accept_command())}</pre>")
        parts.append("<h2>Failing</h2>")
        parts += [_case_block(r, paths.accept_command([r.name]), report_dir) for r in bad]
    parts.append("<h2>Passing</h2><ul>")
    for r in good:
        f = r.figures
        detail = (f" — max difference {f.get('max_channel_diff')}/255, "
                  f"{f.get('bad_percent', 0):.4f}% over {r.tolerance}" if f else "")
        parts.append(f"<li><span class='passed'>{html.escape(r.name)}</span>: "
                     f"{html.escape(r.status)}{html.escape(detail)}</li>")
    parts.append("</ul></body></html>\n")
    write_text_atomic(path, "".join(parts))
