"""A headless Chromium driven over the DevTools protocol: load a page, wait, read it, screenshot.

Used by the view's test and by ``zenoqi view --screenshot`` (the README's picture). WebGL runs
on SwiftShader, Chromium's CPU rasteriser, so no GPU or display is needed. The page's own
JavaScript is reachable: Rerun's web viewer exposes its handle as ``window._handle``, whose
``save_recording()`` returns what the viewer itself holds, as RRD bytes.
"""
from __future__ import annotations

import base64
import itertools
import json
import os
import shutil
import socket
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Any

CANDIDATES = ("chromium", "chromium-browser", "google-chrome", "chrome")


def find_chromium() -> str | None:
    return next((p for p in map(shutil.which, CANDIDATES) if p), None)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def renice(n: int) -> None:
    """Add ``n`` to this process's niceness; where it may not (not root), leave it."""
    if n:
        try:
            os.nice(n)
        except OSError:
            pass


def renice_tree(pid: int, n: int) -> None:
    """Set the niceness of ``pid`` and every process below it to ``n`` (where allowed)."""
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = open(f"/proc/{entry}/stat").read()
            except OSError:
                continue
            children.setdefault(int(stat[stat.rindex(")") + 2:].split()[1]), []).append(int(entry))
    todo = [pid]
    while todo:
        p = todo.pop()
        try:
            os.setpriority(os.PRIO_PROCESS, p, n)
        except OSError:
            pass
        todo.extend(children.get(p, []))


class BrowserError(RuntimeError):
    pass


class HeadlessChromium:
    """One headless Chromium with one page; a context manager."""

    def __init__(self, width: int = 1280, height: int = 800, binary: str | None = None,
                 start_timeout_s: float = 30.0, nice: int = 0) -> None:
        """``nice``: the browser's scheduling niceness (negative needs root; refused quietly),
        as a desktop favours the window in front: a software-rendered viewer on a busy machine
        otherwise takes minutes to load."""
        import websocket  # websocket-client: the DevTools protocol runs over a websocket
        binary = binary or find_chromium()
        if binary is None:
            raise BrowserError(f"no Chromium found (tried {', '.join(CANDIDATES)}; apt-get install chromium)")
        self.width, self.height = width, height
        self._profile = tempfile.mkdtemp(prefix="zenoqi-chromium-")
        port = _free_port()
        self._proc = subprocess.Popen(
            [binary, "--headless=new", "--no-sandbox", "--no-first-run", "--disable-dev-shm-usage",
             # a headless page is never in front: without these Chromium lowers its renderer's
             # priority and throttles its timers, and a busy machine starves the viewer
             "--disable-renderer-backgrounding", "--disable-background-timer-throttling",
             "--disable-backgrounding-occluded-windows",
             "--use-angle=swiftshader", "--enable-unsafe-swiftshader", f"--window-size={width},{height}",
             f"--remote-debugging-port={port}", f"--user-data-dir={self._profile}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, preexec_fn=lambda: renice(nice))
        deadline = time.monotonic() + start_timeout_s
        targets: list[dict] = []
        while time.monotonic() < deadline:
            try:
                targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json", timeout=2))
                if any(t.get("type") == "page" for t in targets):
                    break
            except OSError:
                pass
            if self._proc.poll() is not None:
                raise BrowserError(f"{binary} exited at start with status {self._proc.returncode}")
            time.sleep(0.1)
        self._nice = nice
        if nice:  # Chromium sets its renderers' priority itself: theirs too
            renice_tree(self._proc.pid, nice)
        page = next((t for t in targets if t.get("type") == "page"), None)
        if page is None:
            self.close()
            raise BrowserError(f"{binary} did not open its DevTools port within {start_timeout_s} s")
        self._ws = websocket.create_connection(page["webSocketDebuggerUrl"], suppress_origin=True, timeout=60)
        self._ids = itertools.count(1)
        #: the page's console errors and uncaught exceptions, as they came
        self.errors: list[str] = []
        self.call("Page.enable")
        self.call("Runtime.enable")
        self.call("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False)

    def call(self, method: str, **params: Any) -> dict:
        """One DevTools command; events that arrive meanwhile are kept if they are errors."""
        i = next(self._ids)
        self._ws.send(json.dumps({"id": i, "method": method, "params": params}))
        while True:
            msg = json.loads(self._ws.recv())
            if msg.get("id") == i:
                if "error" in msg:
                    raise BrowserError(f"{method}: {msg['error'].get('message')}")
                return msg.get("result", {})
            if msg.get("method") == "Runtime.exceptionThrown":
                self.errors.append(str(msg["params"].get("exceptionDetails", {}).get("text")))
            elif msg.get("method") == "Runtime.consoleAPICalled" and msg["params"].get("type") == "error":
                self.errors.append(" ".join(str(a.get("value", "")) for a in msg["params"].get("args", [])))

    def open(self, url: str) -> None:
        self.call("Page.navigate", url=url)
        if self._nice:  # the page's renderer may be a new process
            time.sleep(0.5)
            renice_tree(self._proc.pid, self._nice)

    def evaluate(self, expression: str) -> Any:
        """The value of a JavaScript expression (a promise is awaited)."""
        r = self.call("Runtime.evaluate", expression=expression, awaitPromise=True, returnByValue=True)
        if "exceptionDetails" in r:
            raise BrowserError(f"{expression[:60]}...: {r['exceptionDetails'].get('text')}")
        return r.get("result", {}).get("value")

    def screenshot(self, path: str | Path | None = None) -> bytes:
        png = base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])
        if path is not None:
            Path(path).parent.mkdir(parents=True, exist_ok=True)
            Path(path).write_bytes(png)
        return png

    def close(self) -> None:
        ws = getattr(self, "_ws", None)
        if ws is not None:
            try:
                ws.close()
            except Exception:
                pass
        if self._proc.poll() is None:
            self._proc.kill()
            self._proc.wait(timeout=10)
        shutil.rmtree(self._profile, ignore_errors=True)

    def __enter__(self) -> HeadlessChromium:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


#: the recording the Rerun web viewer holds, as base64 (None before it has one)
VIEWER_RECORDING_JS = """(() => {
  const h = window._handle;
  if (!h || typeof h.save_recording !== "function") return null;
  let bytes;
  try { bytes = h.save_recording(); } catch (e) { return null; }
  let s = "";
  for (let i = 0; i < bytes.length; i += 32768) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 32768));
  return btoa(s);
})()"""


def viewer_recording(browser: HeadlessChromium) -> bytes | None:
    """What Rerun's web viewer in ``browser`` has received, as RRD bytes."""
    data = browser.evaluate(VIEWER_RECORDING_JS)
    return base64.b64decode(data) if data else None


def wait_for_entities(browser: HeadlessChromium, want: list[str], timeout_s: float = 150.0,
                      poll_s: float = 2.0) -> dict[str, set[str]]:
    """Poll what the viewer in ``browser`` holds until every entity path of ``want`` is there;
    returns entity path -> archetypes."""
    from .server import entities
    deadline = time.monotonic() + timeout_s
    found: dict[str, set[str]] = {}
    while time.monotonic() < deadline:
        data = viewer_recording(browser)
        if data:
            found = entities(data)
            if all(w in found for w in want):
                return found
        time.sleep(poll_s)
    raise BrowserError(f"the viewer never held {sorted(set(want) - set(found))} in {timeout_s:.0f} s "
                       f"(it had {len(found)} entities: {sorted(found)[:16]}; page errors: {browser.errors[:3]})")
