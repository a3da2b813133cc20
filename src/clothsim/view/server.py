"""The viewer's web server: the page's own files and the runs' files and arrays, read-only, nothing else.

Routes (GET and HEAD only; anything else, or any path outside them, is 404):
    /                              the page (static/index.html), and static/<name> for its other files
    /api/index.json                the runs and sweeps given on the command line
    /api/runs/<id>/meta.json       a run's counts, times, shapes and poses, and run.json's per-frame numbers
    /api/runs/<id>/<array>.bin     positions (float32, frames + 1 x N x 3), rest (float32), triangles (uint32),
                                  shape<K> (a deforming collider's vertices, float32, frames + 1 x V x 3)
    /runs/<id>/<file>              a plain file of the run's folder (preview.png, run.json, ...)
"""

import json
import mimetypes
import threading
import urllib.parse
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

from clothsim.core.errors import SceneError
from clothsim.view.library import Library, inside

STATIC = Path(__file__).parent / "static"
SOFTWARE_WEBGL = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
"""Chromium's flags for WebGL on the CPU (SwiftShader), for headless machines without a GPU."""


class ViewServer(ThreadingHTTPServer):
    """Serves ``library`` on ``host:port`` (port 0: a free one); ``url`` is where the page is."""

    daemon_threads = True

    def __init__(self, library: Library, host: str = "127.0.0.1", port: int = 0) -> None:
        self.library = library
        super().__init__((host, port), _Handler)

    @property
    def url(self) -> str:
        host, port = self.server_address[:2]
        return f"http://{host if ':' not in host else f'[{host}]'}:{port}/"

    def start(self) -> threading.Thread:
        """Serve in a background thread (for scripts and tests); ``shutdown()`` stops it."""
        thread = threading.Thread(target=self.serve_forever, name="clothsim-view", daemon=True)
        thread.start()
        return thread


class _Handler(BaseHTTPRequestHandler):
    server: ViewServer
    server_version = "clothsim-view"

    def do_GET(self) -> None:
        self._answer(body=True)

    def do_HEAD(self) -> None:
        self._answer(body=False)

    def log_message(self, format: str, *args) -> None:  # noqa: A002 - the standard library's name
        pass  # one line per request would bury the address the user needs

    def _answer(self, *, body: bool) -> None:
        raw = urllib.parse.urlsplit(self.path).path
        parts = [urllib.parse.unquote(part) for part in raw.split("/")[1:]]
        try:
            found = self._route(parts)
        except SceneError as error:  # a sweep's run that turned out damaged when first opened
            found = _json({"error": str(error)}), "application/json", HTTPStatus.UNPROCESSABLE_ENTITY
        if found is None:
            self.send_error(HTTPStatus.NOT_FOUND)
            return
        content, kind, status = found
        data = content.read_bytes() if isinstance(content, Path) else content
        self.send_response(status)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(data)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.end_headers()
        if body:
            self.wfile.write(data)

    def _route(self, parts: list[str]):
        library = self.server.library
        match parts:
            case [""]:
                return _static("index.html")
            case [name] if name != "index.html":
                return _static(name)
            case ["api", "index.json"]:
                return _json(library.index()), "application/json", HTTPStatus.OK
            case ["api", "runs", run_id, "meta.json"]:
                run = library.run(run_id)
                return None if run is None else (_json(run.meta()), "application/json", HTTPStatus.OK)
            case ["api", "runs", run_id, name] if name.endswith(".bin"):
                run = library.run(run_id)
                data = None if run is None else run.array(name.removesuffix(".bin"))
                return None if data is None else (data, "application/octet-stream", HTTPStatus.OK)
            case ["runs", run_id, name]:
                run = library.run(run_id)
                path = None if run is None else run.file(name)
                return None if path is None else (path, _kind(path), HTTPStatus.OK)
        return None


def _static(name: str):
    path = inside(STATIC, name)
    return None if path is None else (path, _kind(path), HTTPStatus.OK)


def _kind(path: Path) -> str:
    if path.suffix == ".js":
        return "text/javascript"
    return mimetypes.guess_type(path.name)[0] or "application/octet-stream"


def _json(value) -> bytes:
    return json.dumps(value).encode()


def serve(folders: list[Path], *, host: str = "127.0.0.1", port: int = 0, open_browser: bool = True,
          log=print) -> None:  # fmt: skip
    """Read ``folders``, serve them until interrupted, and open the page in a browser.

    Raises:
        SceneError: A folder is not a run or a sweep, a run in it is damaged, or the address cannot be bound.
    """
    library = Library(folders)
    try:
        server = ViewServer(library, host, port)
    except OSError as error:
        raise SceneError(f"cannot listen on {host}:{port}: {error.strerror or error}") from None
    log(f"serving {server.url}")
    if open_browser:
        import webbrowser

        webbrowser.open(server.url)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
