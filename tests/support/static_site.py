"""A folder served over HTTP on a free port of 127.0.0.1, as a static host serves the web
edition (docs/web.md): `.wasm` as application/wasm, no request logged. Shared by the page test
(tests/web/), web/screenshot.py and bench/web_frames.sh.

Python 3 standard library only.
"""
import functools
import http.server
import threading


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                      ".wasm": "application/wasm", ".js": "text/javascript"}

    def log_message(self, *args):
        pass


def serve(folder):
    """(server, base address ending in "/"); server.shutdown() stops it."""
    handler = functools.partial(_QuietHandler, directory=folder)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"http://127.0.0.1:{server.server_address[1]}/"
