"""JUnit XML of one frame-suite run (frames.py run --junit FILE), for CI: one testcase per case,
classname "frames", each failure's message the figures it failed by (the largest difference,
the pixels over the tolerance off and on the edges) and its text the whole comparison and the
accept command. A render that failed outright (a shader that does not build) is one testcase,
"frames.render", failing with the compiler's message."""

import os
import xml.etree.ElementTree as ET

from frames_common import write_text_atomic


def failure_message(result):
    f = result.figures or {}
    if result.status != "failed" or not f:
        return result.message or result.status
    parts = [f"max difference {f.get('max_channel_diff')}/255 (tolerance {result.tolerance})"]
    if "interior_bad_percent" in f:
        parts.append(f"{f['interior_bad_percent']:.4f}% of pixels over it off the edges "
                     f"(at most {result.max_bad_percent:g}%)")
        parts.append(f"{f['edge_bad_percent']:.4f}% on the edges "
                     f"(at most {f.get('max_edge_percent', 100):g}%)")
    else:
        parts.append(f"{f.get('bad_percent', 0):.4f}% of pixels over it "
                     f"(at most {result.max_bad_percent:g}%)")
    return ", ".join(parts)


def write_junit(path, results, render_error="", accept=None):
    """`accept(names)`: the command that accepts those cases' frames, put in each failure."""
    suite = ET.Element("testsuite", name="frames")
    failures = 0
    if render_error:
        case = ET.SubElement(suite, "testcase", classname="frames", name="render")
        ET.SubElement(case, "failure", message=render_error).text = render_error
        failures += 1
    for result in results:
        case = ET.SubElement(suite, "testcase", classname="frames", name=result.name)
        if result.ok:
            continue
        failures += 1
        failure = ET.SubElement(case, "failure", message=failure_message(result))
        accept_line = f"accept this frame: {accept([result.name])}" if accept else ""
        failure.text = "\n".join(filter(None, [result.message, result.text.strip(), accept_line]))
    suite.set("tests", str(len(results) + (1 if render_error else 0)))
    suite.set("failures", str(failures))
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    write_text_atomic(path, ET.tostring(suite, encoding="unicode", xml_declaration=True) + "\n")
