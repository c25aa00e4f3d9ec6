"""``zenoqi view``: Rerun's web viewer, served from the installed ``rerun-sdk`` (no internet).

Two servers in this process: Rerun's gRPC log server (the data, kept up to a memory limit,
oldest dropped first) and the web viewer's static files (the viewer compiled to WebAssembly);
the page at :attr:`View.url` loads the viewer, which connects to the log server. A ``.rrd``
copy of everything logged can be written beside (``--save``), which Rerun's own viewer opens.
"""
from __future__ import annotations

import re
import subprocess
import sys
import urllib.parse
from dataclasses import dataclass
from pathlib import Path

import rerun as rr

from .scene import blueprint

APP = "zenoqi_view"


@dataclass
class View:
    recording: rr.RecordingStream
    web_port: int
    grpc_port: int

    @property
    def data_url(self) -> str:
        return f"rerun+http://127.0.0.1:{self.grpc_port}/proxy"

    @property
    def url(self) -> str:
        """The page to open in a browser."""
        return f"http://127.0.0.1:{self.web_port}/?url={urllib.parse.quote(self.data_url, safe='')}"


def serve(web_port: int = 9090, grpc_port: int = 9876, save: str | Path | None = None,
          memory_limit: str = "512MiB", open_browser: bool = False) -> View:
    """Start both servers and return the recording to log into."""
    for name, port in (("web_port", web_port), ("grpc_port", grpc_port)):
        if not 0 < port < 65536:
            raise ValueError(f"{name} must be a TCP port (1-65535), got {port}")
    rec = rr.RecordingStream(APP)
    sinks: list = [rr.GrpcServerSink(bind_ip="127.0.0.1", port=grpc_port, server_memory_limit=memory_limit)]
    if save is not None:
        Path(save).parent.mkdir(parents=True, exist_ok=True)
        sinks.append(rr.FileSink(str(save)))
    rr.set_sinks(*sinks, default_blueprint=blueprint(), recording=rec)
    view = View(rec, web_port, grpc_port)
    rr.serve_web_viewer(web_port=web_port, open_browser=open_browser, connect_to=view.data_url)
    return view


def entities(rrd: bytes) -> dict[str, set[str]]:
    """Entity path -> the archetypes logged on it, in RRD bytes (read by Rerun's own CLI)."""
    out = subprocess.run([sys.executable, "-m", "rerun_cli", "rrd", "print", "--continue-on-error", "true"],
                         input=rrd, capture_output=True, timeout=60)
    if out.returncode != 0:
        raise RuntimeError(f"rerun rrd print failed ({out.returncode}): {out.stderr.decode(errors='replace')[-400:]}")
    found: dict[str, set[str]] = {}
    for m in _CHUNK.finditer(out.stdout.decode(errors="replace")):
        found.setdefault(m["path"], set()).update(c.split(":")[0] for c in m["columns"].split())
    return found


_CHUNK = re.compile(r"^Chunk\(\S+\) with \d+ rows .*? - (?P<path>/\S*) - data columns: \[(?P<columns>[^\]]*)\]", re.M)
