"""Test certificates: a CA and a router certificate signed by it (openssl CLI)."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path


def available() -> str | None:
    return None if shutil.which("openssl") else "needs the openssl command"


def make(folder: Path, names: list[str], ips: list[str]) -> dict[str, Path]:
    """ca.pem, router.pem and router.key in ``folder``; the router's certificate is valid for
    ``names`` and ``ips`` (subjectAltName), as Zenoh checks the name it connected to."""
    folder.mkdir(parents=True, exist_ok=True)
    ca_key, ca, key, csr, cert = (folder / n for n in ("ca.key", "ca.pem", "router.key", "router.csr", "router.pem"))
    run = lambda *a: subprocess.run(["openssl", *a], check=True, capture_output=True)  # noqa: E731
    run("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", str(ca_key), "-out", str(ca),
        "-days", "2", "-subj", "/CN=zenoqi test CA")
    run("req", "-newkey", "rsa:2048", "-nodes", "-keyout", str(key), "-out", str(csr), "-subj", "/CN=router")
    san = ",".join([f"DNS:{n}" for n in names] + [f"IP:{i}" for i in ips])
    ext = folder / "san.cnf"
    ext.write_text(f"subjectAltName={san}\nbasicConstraints=CA:FALSE\n")
    run("x509", "-req", "-in", str(csr), "-CA", str(ca), "-CAkey", str(ca_key), "-CAcreateserial",
        "-out", str(cert), "-days", "2", "-extfile", str(ext))
    return {"ca": ca, "cert": cert, "key": key}
