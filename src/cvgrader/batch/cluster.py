"""Grading on a Dask cluster: its trust boundary (TLS, loopback), and one clear message for any failure to reach or speak with it.

Dask sends tasks and their results as pickles, so whoever runs the scheduler or a worker, or can
speak on the network between them and the coordinator, can run code in the coordinator and forge
grades. A cluster is therefore reached over TLS with certificates (`tls://`, Dask's `Security`), or
over plain TCP only on this machine (loopback), unless the instructor says the network is theirs.
docs/security.md says the same for instructors.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import ipaddress
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from cvgrader.core.errors import CvgraderError
from cvgrader.batch.grader import Outcome

CONNECT_TIMEOUT = "30s"  # to reach the scheduler; grading itself is bounded by counts, not by this
_LOOPBACK_NAMES = frozenset({"localhost", "localhost.localdomain", "ip6-localhost"})


class DaskError(CvgraderError, RuntimeError):
    """The Dask cluster cannot be used: not installed, refused by the trust policy, unreachable, or speaking
    something that is not Dask's protocol. str() says what happened and what to check."""


@dataclass(frozen=True, slots=True)
class DaskSettings:
    """How to reach a cluster: its address and, for `tls://`, the certificates (PEM files).

    Without certificate files, a `tls://` address uses those of Dask's own configuration
    (`distributed.comm.tls.*`, or the DASK_DISTRIBUTED__COMM__TLS__* environment variables).
    `insecure` lets plain `tcp://` reach another machine: only on a network nobody else can use.
    """

    address: str
    ca_file: Path | None = None
    cert_file: Path | None = None  # this client's certificate
    key_file: Path | None = None  # its private key, when not inside cert_file
    insecure: bool = False

    @property
    def scheme(self) -> str:
        return urlsplit(self.address if "://" in self.address else f"tcp://{self.address}").scheme


def is_loopback(address: str) -> bool:
    """Whether `address` (tcp://host:port, host:port, inproc://…) is on this machine only."""
    parts = urlsplit(address if "://" in address else f"tcp://{address}")
    if parts.scheme == "inproc":
        return True
    host = (parts.hostname or "").lower()
    if host in _LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def check_trust(settings: DaskSettings) -> None:
    """Refuse a cluster reached in a way that lets others forge grades. Raises DaskError."""
    scheme = settings.scheme
    if scheme not in ("tcp", "tls", "inproc", "ucx", "ws", "wss"):
        raise DaskError(f"--dask {settings.address}: unknown protocol {scheme!r}; write tls://host:port (or "
                        "tcp://127.0.0.1:port for a cluster on this machine)")
    given = [path for path in (settings.ca_file, settings.cert_file, settings.key_file) if path is not None]
    if given and scheme not in ("tls", "wss"):
        raise DaskError(f"--dask {settings.address}: the TLS certificates need a tls:// address")
    for path in given:
        if not path.is_file():
            raise DaskError(f"--dask: the certificate file {path} is not there")
    if scheme in ("tcp", "ws", "ucx") and not is_loopback(settings.address) and not settings.insecure:
        raise DaskError(
            f"--dask {settings.address}: plain {scheme} to another machine is refused: Dask's results are pickles, "
            "so anyone who can speak on that network could run code here and forge grades. Use a tls:// address "
            "with --dask-tls-ca, --dask-tls-cert and --dask-tls-key (see docs/security.md), or pass --dask-insecure "
            "if that network is yours alone")


def security_of(settings: DaskSettings) -> Any:
    """Dask's Security object for `settings`: its certificates, else Dask's own configuration."""
    from distributed.security import Security  # lazy for start-up time: the optional dask extra

    if not any((settings.ca_file, settings.cert_file, settings.key_file)):
        return Security()
    return Security(tls_ca_file=_text(settings.ca_file), tls_client_cert=_text(settings.cert_file),
                    tls_client_key=_text(settings.key_file), require_encryption=True)


def _text(path: Path | None) -> str | None:
    return str(path) if path is not None else None


def describe(error: BaseException) -> str:
    """A failure of the connection or of the protocol, in a line (struct.error, not just "error")."""
    kind = type(error)
    name = kind.__name__ if kind.__module__ == "builtins" else f"{kind.__module__}.{kind.__qualname__}"
    text = " ".join(str(error).split())[:300]
    return f"{name}: {text}" if text else name


def failure(settings: DaskSettings, error: BaseException, *, during: bool) -> DaskError:
    where = "lost the Dask cluster while grading" if during else "cannot use the Dask scheduler"
    after = ("; what was graded before is in the gradebook: run the same command again to grade the rest"
             if during else "")
    return DaskError(f"{where} at {settings.address} ({describe(error)}): check that the address is the "
                     f"scheduler's, that it runs the same Dask version, and its TLS settings{after}")


def open_client(settings: DaskSettings, timeout: str = CONNECT_TIMEOUT) -> Any:
    """A Dask client connected to the scheduler. Raises DaskError for any failure to connect or handshake.

    The scheduler is asked who it is on a connection of our own first, each step bounded by `timeout`:
    a peer that answers garbage, or nothing, is then refused without a half-made Client left behind.
    """
    check_trust(settings)
    try:
        from distributed import Client  # lazy for start-up time: the optional dask extra
    except ImportError:
        raise DaskError("--dask needs Dask: pip install 'cvgrader[dask]'") from None
    from dask.utils import parse_timedelta  # lazy for start-up time, with the line above

    security = security_of(settings)
    try:
        _run_apart(_identify(settings.address, security, parse_timedelta(timeout)))
        return Client(settings.address, security=security, timeout=timeout, set_as_default=False)
    except DaskError:
        raise
    except Exception as error:  # noqa: BLE001 - a hostile or broken peer can make any error; one message for all
        raise failure(settings, error, during=False) from error


def _run_apart(coroutine: Any) -> None:
    """Run a coroutine to its end: here, or in a thread of its own where this thread already runs an
    event loop (a notebook, a test harness), since asyncio.run refuses a second loop in one thread."""
    try:
        asyncio.get_running_loop()
    except RuntimeError:
        asyncio.run(coroutine)
        return
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        pool.submit(asyncio.run, coroutine).result()


async def _identify(address: str, security: Any, seconds: float) -> None:
    """Connect, ask the peer's identity and check it is a Dask scheduler; each step within `seconds`."""
    from distributed.comm import connect  # lazy for start-up time: the optional dask extra

    comm = await asyncio.wait_for(connect(address, timeout=seconds, **security.get_connection_args("client")),
                                  seconds)
    try:
        await asyncio.wait_for(comm.write({"op": "identity", "reply": True}), seconds)
        reply = await asyncio.wait_for(comm.read(), seconds)
    finally:
        comm.abort()
    if not isinstance(reply, dict) or reply.get("type") != "Scheduler":
        raise ProtocolMismatch(f"the peer is not a Dask scheduler (it answered {str(reply)[:80]!r})")


class ProtocolMismatch(Exception):
    """A peer that speaks Dask's protocol but is not a scheduler."""


def checked(sent: Sequence[Any], outcomes: Any, settings: DaskSettings) -> list[Any]:
    """A chunk's outcomes as a worker returned them, checked against what was sent: one per submission, in
    order, each about that submission (its name and source). Raises DaskError otherwise."""
    if not isinstance(outcomes, list) or len(outcomes) != len(sent) or not all(
            isinstance(outcome, Outcome) and outcome.stored.name == submission.name
            and outcome.stored.source == submission.source for outcome, submission in zip(outcomes, sent)):
        raise DaskError(f"the Dask cluster at {settings.address} returned results that are not those of the "
                        "submissions sent; nothing of them is stored. Check who runs its workers")
    return outcomes


def guarded(settings: DaskSettings, batches: Callable[[], Iterator[list[Any]]]) -> Iterator[list[Any]]:
    """`batches()`, with any failure of the cluster on the way turned into one DaskError."""
    try:
        yield from batches()
    except DaskError:
        raise
    except Exception as error:  # noqa: BLE001 - a connection lost, a worker killed, garbage on the wire
        raise failure(settings, error, during=True) from error
