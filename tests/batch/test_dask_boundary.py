"""`--dask`: the trust boundary (TLS with certificates, plain TCP only on this machine), Dask's TLS
`Security` settings, and one clear message for a scheduler that cannot be reached or speaks garbage."""

from __future__ import annotations

import shutil
import socket
import sqlite3
import subprocess
import threading
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io import paths
from cvgrader.batch.cluster import DaskError, DaskSettings, check_trust, checked, is_loopback, open_client

distributed = pytest.importorskip("distributed", reason="dask is not installed: pip install 'cvgrader[dask]'")

KEY = paths.bundled("solutions") / "assignment-1.yaml"


@pytest.mark.parametrize("address, loopback", [
    ("tcp://127.0.0.1:8786", True), ("tcp://127.0.0.2:8786", True), ("tcp://[::1]:8786", True),
    ("localhost:8786", True), ("tcp://localhost:1", True), ("inproc://x/1/2", True),
    ("tcp://10.0.0.5:8786", False), ("tcp://scheduler:8786", False), ("tcp://localhost.evil.example:1", False),
    ("tcp://0.0.0.0:8786", False), ("tcp://[2001:db8::1]:8786", False),
])
def test_what_counts_as_this_machine(address, loopback):
    assert is_loopback(address) is loopback


def _pem(tmp_path: Path, name: str) -> Path:
    path = tmp_path / name
    path.write_text("-----BEGIN CERTIFICATE-----\n-----END CERTIFICATE-----\n")
    return path


@pytest.mark.parametrize("settings, refused", [
    (lambda t: DaskSettings("tcp://10.0.0.5:8786"), "plain tcp to another machine"),
    (lambda t: DaskSettings("tcp://10.0.0.5:8786", insecure=True), None),
    (lambda t: DaskSettings("tcp://127.0.0.1:8786"), None),
    (lambda t: DaskSettings("scheduler:8786"), "plain tcp"),
    (lambda t: DaskSettings("tls://scheduler:8786"), None),  # Dask's own TLS configuration
    (lambda t: DaskSettings("tls://scheduler:8786", _pem(t, "ca.pem"), _pem(t, "me.pem")), None),
    (lambda t: DaskSettings("tls://scheduler:8786", t / "missing.pem"), "is not there"),
    (lambda t: DaskSettings("tcp://127.0.0.1:8786", _pem(t, "ca.pem")), "need a tls:// address"),
    (lambda t: DaskSettings("ftp://scheduler:21"), "unknown protocol"),
    (lambda t: DaskSettings("ws://10.0.0.5:8786"), "plain ws"),
])
def test_the_trust_policy(tmp_path, settings, refused):
    chosen = settings(tmp_path)
    if refused is None:
        check_trust(chosen)
    else:
        with pytest.raises(DaskError, match=refused):
            check_trust(chosen)


def test_a_refused_address_grades_nothing(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "kim.yaml").write_text(KEY.read_text())
    with pytest.raises(DaskError, match="forge grades"):
        api.grade(submissions=[folder], out=tmp_path / "out", dask="tcp://192.0.2.1:8786")
    assert not (tmp_path / "out" / "kim").exists()


class FakeScheduler:
    """A loopback port this test opens, answering every connection with `reply` (then closing)."""

    def __init__(self, reply: bytes, *, close_first: bool = False) -> None:
        self.server = socket.socket()
        self.server.bind(("127.0.0.1", 0))
        self.server.listen(8)
        self.reply, self.close_first = reply, close_first
        self.address = f"tcp://127.0.0.1:{self.server.getsockname()[1]}"
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self) -> None:
        while True:
            try:
                connection, _ = self.server.accept()
            except OSError:
                return
            with connection:
                if not self.close_first:
                    try:
                        connection.settimeout(2)
                        connection.recv(65536)
                        connection.sendall(self.reply)
                    except OSError:
                        pass

    def close(self) -> None:
        self.server.close()


GARBAGE = [
    pytest.param(b"\xff" * 64 + b"garbage", False, id="ff-bytes"),
    pytest.param(b"\x00" * 8, False, id="zero-frames"),
    pytest.param((2).to_bytes(8, "little") + b"\x01" * 40, False, id="short-frames"),
    pytest.param((1).to_bytes(8, "little") + (5).to_bytes(8, "little") + b"\xc1\xc1\xc1\xc1\xc1", False,
                 id="bad-msgpack"),
    pytest.param(b"HTTP/1.1 200 OK\r\n\r\nhello", False, id="http"),
    pytest.param(b"", True, id="closed-at-once"),
]


@pytest.mark.parametrize("reply, close_first", GARBAGE)
def test_a_scheduler_answering_garbage_is_one_clear_message(tmp_path, reply, close_first):
    fake = FakeScheduler(reply, close_first=close_first)
    try:
        with pytest.raises(DaskError) as refused:
            open_client(DaskSettings(fake.address), timeout="3s")
    finally:
        fake.close()
    message = str(refused.value)
    assert message.startswith(f"cannot use the Dask scheduler at {fake.address} (")
    assert "check that the address is the scheduler's" in message and "Traceback" not in message


@pytest.mark.slow
@pytest.mark.parametrize("reply, close_first", GARBAGE[:2])
def test_grade_with_a_garbage_scheduler_exits_2_with_the_message(tmp_path, reply, close_first):
    from click.testing import CliRunner

    from cvgrader.cli import main

    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "kim.yaml").write_text(KEY.read_text())
    fake = FakeScheduler(reply, close_first=close_first)
    try:
        done = CliRunner().invoke(main, ["grade", str(folder), "--out", str(tmp_path / "out"), "--dask", fake.address,
                                         "--quiet"])
    finally:
        fake.close()
    assert done.exit_code == 2, done.output
    assert "cannot use the Dask scheduler" in done.output and "struct.error" not in done.output.split("(")[0]
    assert done.exception is None or isinstance(done.exception, SystemExit)
    rows = sqlite3.connect(tmp_path / "out" / "gradebook.sqlite").execute("SELECT COUNT(*) FROM attempts").fetchone()
    assert rows == (0,)


def test_a_port_nobody_listens_on_is_one_clear_message():
    probe = socket.socket()
    probe.bind(("127.0.0.1", 0))
    address = f"tcp://127.0.0.1:{probe.getsockname()[1]}"
    probe.close()
    with pytest.raises(DaskError, match="cannot use the Dask scheduler"):
        open_client(DaskSettings(address), timeout="2s")


def test_results_that_are_not_those_of_the_submissions_sent_are_refused(tmp_path):
    from cvgrader.batch import discover

    folder = tmp_path / "in"
    folder.mkdir()
    for name in ("kim", "lee"):
        (folder / f"{name}.yaml").write_text(KEY.read_text())
    sent = discover([folder])
    settings = DaskSettings("tcp://127.0.0.1:1")
    for forged in ([], ["not an outcome", "x"], None):
        with pytest.raises(DaskError, match="not those of the submissions sent"):
            checked(sent, forged, settings)


def _certificates(folder: Path) -> dict[str, Path]:
    """A CA and one certificate it signs (for localhost), made with the openssl command."""
    if shutil.which("openssl") is None:
        pytest.skip("making certificates needs the openssl command")
    ca_key, ca, key, request, cert = (folder / name for name in ("ca.key", "ca.pem", "node.key", "node.csr",
                                                                "node.pem"))
    run = lambda *args: subprocess.run(["openssl", *args], check=True, capture_output=True)  # noqa: E731
    run("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", str(ca_key), "-out", str(ca), "-days", "2",
        "-subj", "/CN=cvgrader test CA")
    run("req", "-newkey", "rsa:2048", "-nodes", "-keyout", str(key), "-out", str(request), "-subj", "/CN=localhost")
    extensions = folder / "san.cnf"
    extensions.write_text("subjectAltName=DNS:localhost,IP:127.0.0.1\n")
    run("x509", "-req", "-in", str(request), "-CA", str(ca), "-CAkey", str(ca_key), "-CAcreateserial", "-out",
        str(cert), "-days", "2", "-extfile", str(extensions))
    return {"ca": ca, "cert": cert, "key": key}


@pytest.mark.slow
def test_a_tls_cluster_grades_with_certificates_and_refuses_a_client_without(tmp_path):
    import dask
    from distributed.security import Security

    files = _certificates(tmp_path)
    security = Security(tls_ca_file=str(files["ca"]), tls_scheduler_cert=str(files["cert"]),
                        tls_scheduler_key=str(files["key"]), tls_worker_cert=str(files["cert"]),
                        tls_worker_key=str(files["key"]), tls_client_cert=str(files["cert"]),
                        tls_client_key=str(files["key"]), require_encryption=True)
    folder = tmp_path / "in"
    folder.mkdir()
    for name in ("kim", "lee"):
        (folder / f"{name}.yaml").write_text(KEY.read_text().replace("answer-key", name))
    with dask.config.set({"temporary-directory": str(tmp_path / "scratch")}), distributed.LocalCluster(
            n_workers=1, threads_per_worker=1, processes=False, protocol="tls://", host="127.0.0.1",
            security=security, dashboard_address=None) as cluster:
        address = cluster.scheduler_address
        assert address.startswith("tls://")
        summary = api.grade(submissions=[folder], out=tmp_path / "out",
                            dask=DaskSettings(address, files["ca"], files["cert"], files["key"]))
        assert summary.graded == 2
        # Plain TCP to a TLS scheduler, and TLS without this client's certificate, are refused in one message.
        with pytest.raises(DaskError, match="cannot use the Dask scheduler"):
            open_client(DaskSettings(address.replace("tls://", "tcp://")), timeout="3s")
        with pytest.raises(DaskError, match="cannot use the Dask scheduler"):
            open_client(DaskSettings(address, files["ca"], tmp_path / "ca.pem"), timeout="3s")
