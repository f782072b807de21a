"""The one HTML report of a frame-suite run: a summary table of every case first, then each failing
case with expected / actual / diff side by side, the two frames under a slider and a flicker
button, and the compare figures beside them, then the cases that passed. Standard library only."""

import datetime
import html
import os

from frames_common import REPO, SuiteError, renderer_label, write_text_atomic

# The one style and compare script of phong-demo's reports, shared with `phong-demo grade --report`
# (src/grade/report_html.cpp), inlined so that the report is one self-contained page.
ASSETS = os.path.join(REPO, "assets", "report")


def _asset(name, closing_tag):
    path = os.path.join(ASSETS, name)
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise SuiteError(f"{path}: cannot read: {e.strerror}")
    if closing_tag in text.lower():
        raise SuiteError(f"{path}: holds {closing_tag}, which would end the report's inlined copy")
    return text


def _summary_table(results):
    """First in the report: one row per case, failing ones linked to their section."""
    rows = []
    for r in results:
        f = r.figures or {}
        name = html.escape(r.name)
        cell = name if r.ok else f"<a href='#{name}'>{name}</a>"
        over = (f"{f.get('bad_pixels')} ({f.get('bad_percent', 0):.4f}%)"
                if "bad_pixels" in f else "—")
        most = f"{f.get('max_channel_diff')}/255" if "max_channel_diff" in f else "—"
        css = "" if r.ok else " class='failed'"
        rows.append(f"<tr data-case='{name}'{css}><td>{cell}</td>"
                    f"<td class='{'passed' if r.ok else 'failed'}'>{html.escape(r.status)}</td>"
                    f"<td class='number'>{html.escape(most)}</td>"
                    f"<td class='number'>{html.escape(over)}</td>"
                    f"<td class='number'>{r.tolerance}/255, {r.max_bad_percent:g}%</td></tr>")
    return ("<table class='summary'><thead><tr><th>case</th><th>status</th><th>max diff</th>"
            "<th>pixels over tolerance</th><th>tolerance</th></tr></thead><tbody>"
            + "".join(rows) + "</tbody></table>")


def _compare(result, report_dir):
    """The slider and flicker view (assets/report/compare.js): actual over expected."""
    expected, actual = result.images.get("expected"), result.images.get("actual")
    if not (expected and actual and os.path.isfile(expected) and os.path.isfile(actual)):
        return ""
    src = {role: html.escape(os.path.relpath(path, report_dir))
           for role, path in (("expected", expected), ("actual", actual))}
    return ("<div class='compare' data-compare><div class='compare-view'>"
            f"<img src='{src['expected']}' alt='expected' class='compare-expected'>"
            f"<img src='{src['actual']}' alt='actual' class='compare-actual'>"
            "<div class='compare-handle' hidden></div></div>"
            "<div class='compare-controls' hidden><span>actual</span>"
            "<input type='range' class='compare-slider' min='0' max='100' value='50' "
            "aria-label='where the actual frame gives way to the expected one'>"
            "<span>expected</span><button type='button' class='compare-flicker' "
            "aria-pressed='false'>flicker</button>"
            "<span class='compare-showing' aria-live='polite'></span></div></div>")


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
            if "interior_bad_percent" in f:
                rows += [
                    ("off the edges", f"{f['interior_bad_pixels']} over the tolerance "
                                      f"({f['interior_bad_percent']:.4f}%), largest "
                                      f"{f['interior_max_diff']}/255"),
                    ("on the edges", f"{f['edge_bad_pixels']} of {f['edge_pixels']} outside "
                                     f"their neighbourhood ({f['edge_bad_percent']:.4f}% of all, "
                                     f"at most {f.get('max_edge_percent', 100):g}%)"),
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
            f"<div class='row'>{_compare(result, report_dir)}{images}"
            f"<div>{_figures_table(result)}</div></div>"
            f"<p>accept this frame:</p><pre class='accept'>{html.escape(accept)}</pre></div>")


def write_report(path, results, paths, gl_info, note):
    """Writes the report atomically (ctest's per-case tests rewrite it one after another)."""
    report_dir = os.path.dirname(path)
    bad = [r for r in results if not r.ok]
    good = [r for r in results if r.ok]
    when = datetime.datetime.now().isoformat(timespec="seconds")
    parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>phong-demo frames</title>"
             f"<style>\n{_asset('report.css', '</style')}</style></head><body>",
             "<h1>phong-demo reference frames</h1>",
             f"<p>{len(results)} cases checked, <b>{len(bad)} failing</b>, {len(good)} passing "
             f"({html.escape(when)}). Rendered by {html.escape(renderer_label(gl_info))}.</p>"]
    if gl_info.get("fragment_shader"):
        parts.append(f"<p>Drawn with {html.escape(gl_info['fragment_shader'])} (data folder "
                     f"{html.escape(gl_info.get('data_folder', 'unknown'))}), "
                     f"{html.escape(gl_info.get('backend', 'unknown'))}.</p>")
    if gl_info.get("render_error"):
        # A shader that does not build: the one failure, the compiler's message at its line.
        parts.append("<h2>The render failed</h2>"
                     f"<pre class='failed'>{html.escape(gl_info['render_error'])}</pre>")
    if note:
        parts.append(f"<p class='note'>{html.escape(note)}</p>")
    parts.append("<h2>Summary</h2>" + _summary_table(results))
    if bad:
        parts.append("<p>Accept every changed frame with one command:</p>"
                     f"<pre class='accept'>{html.escape(paths.accept_command())}</pre>")
        parts.append("<h2>Failing</h2>")
        parts += [_case_block(r, paths.accept_command([r.name]), report_dir) for r in bad]
    parts.append("<h2>Passing</h2><ul>")
    for r in good:
        f = r.figures
        detail = (f" — max difference {f.get('max_channel_diff')}/255, "
                  f"{f.get('bad_percent', 0):.4f}% over {r.tolerance}" if f else "")
        parts.append(f"<li><span class='passed'>{html.escape(r.name)}</span>: "
                     f"{html.escape(r.status)}{html.escape(detail)}</li>")
    parts.append(f"</ul><script>\n{_asset('compare.js', '</script')}</script></body></html>\n")
    write_text_atomic(path, "".join(parts))


def write_combined_report(path, runs):
    """One page for several runs of the suite (ctest's EGL and OSMesa backends): per run its
    renderer and what it drew with, every failing case with its frames and accept command, and
    the command that accepts all of that run's changes. `runs`: (title, results, paths, gl_info)."""
    report_dir = os.path.dirname(path)
    when = datetime.datetime.now().isoformat(timespec="seconds")
    parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>phong-demo frames: every "
             f"backend</title><style>\n{_asset('report.css', '</style')}</style></head><body>",
             f"<h1>phong-demo reference frames, every backend</h1><p>{html.escape(when)}</p>"]
    for title, results, paths, gl_info in runs:
        bad = [r for r in results if not r.ok]
        parts.append(f"<h2>{html.escape(title)}: {len(bad)} failing of {len(results)}</h2>"
                     f"<p>Rendered by {html.escape(renderer_label(gl_info))}"
                     f"{', drawn with ' + html.escape(gl_info['fragment_shader']) if gl_info.get('fragment_shader') else ''}"
                     f"; its own report: <a href='{html.escape(os.path.relpath(paths.report, report_dir))}'>"
                     f"{html.escape(os.path.relpath(paths.report, report_dir))}</a>.</p>")
        if gl_info.get("render_error"):
            parts.append(f"<pre class='failed'>{html.escape(gl_info['render_error'])}</pre>")
        if bad:
            parts.append("<p>Accept all of them:</p>"
                         f"<pre class='accept'>{html.escape(paths.accept_command())}</pre>")
            parts += [_case_block(r, paths.accept_command([r.name]), report_dir) for r in bad]
    parts.append(f"<script>\n{_asset('compare.js', '</script')}</script></body></html>\n")
    write_text_atomic(path, "".join(parts))
