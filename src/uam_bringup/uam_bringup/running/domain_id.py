"""Reserve a ROS_DOMAIN_ID that no other run or test on this host is using.

Each run of the graph gets a domain of its own so that parallel runs never see
each other's topics. The reservation is an exclusive lock on a file per id: the
kernel drops it when the holder exits, however it exits, so a crashed run never
leaks its id; a run's nodes inherit the lock, so a domain stays reserved until the last
of them is gone, even when the launcher itself is killed.

The locks only coordinate `uam` runs. A domain that any other DDS participant on this
host uses (a graph started by hand, `ros2 topic echo`, another tool) is skipped too:
RTPS maps domain d to the UDP ports 7400 + 250 d ... + 249 (the standard port mapping, which
Fast DDS and Cyclone DDS follow), so a socket bound in that range means a participant of
that domain lives here (`domain_in_use`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

# Fast DDS maps a domain to UDP ports 7400 + 250 * id + ...; ids above 232 do not
# fit in 16 bits, and 0 is everyone's default, so runs use 1..100, except the id the
# README's manual example exports (a graph started by hand there must not meet a run).
EXAMPLE_IDS = (42,)
DOMAIN_IDS = tuple(i for i in range(1, 101) if i not in EXAMPLE_IDS)
LOCK_DIR = Path(tempfile.gettempdir()) / 'uam-ros-domain-ids'
PORT_BASE, DOMAIN_GAIN = 7400, 250     # RTPS port mapping: domain d owns [7400 + 250 d, 7400 + 250 (d + 1))
UDP_TABLES = (Path('/proc/net/udp'), Path('/proc/net/udp6'))


def bound_udp_ports() -> set[int]:
    """The local ports of every UDP socket on this host (Linux /proc/net tables)."""
    ports = set()
    for table in UDP_TABLES:
        if table.exists():
            for line in table.read_text().splitlines()[1:]:
                ports.add(int(line.split()[1].rsplit(':', 1)[1], 16))
    return ports


def domain_in_use(domain_id: int, ports: set[int] | None = None) -> bool:
    """Whether a DDS participant of `domain_id` runs on this host."""
    base = PORT_BASE + DOMAIN_GAIN * domain_id
    return any(base <= port < base + DOMAIN_GAIN for port in (bound_udp_ports() if ports is None else ports))


@dataclasses.dataclass(frozen=True)
class Reservation:
    domain_id: int
    lock_fd: int      # the locked file; a child process given it (pass_fds) holds the reservation too


def lock_path(domain_id: int) -> Path:
    return LOCK_DIR / f'{domain_id}.lock'


@contextlib.contextmanager
def reserved_domain_id() -> Iterator[Reservation]:
    """Hold a free domain id for the duration of the `with` block, and as long as any process
    that inherited the lock's file descriptor lives: the lock belongs to the open file, so it is
    released when the last descriptor of it closes, whoever holds it and however it ends."""
    LOCK_DIR.mkdir(exist_ok=True)
    # Start the search at a pid-dependent id so that concurrent callers rarely race.
    offset = os.getpid() % len(DOMAIN_IDS)
    candidates = list(DOMAIN_IDS[offset:]) + list(DOMAIN_IDS[:offset])
    for domain_id in candidates:
        handle = open(lock_path(domain_id), 'w')   # noqa: SIM115 (held open past the yield: it is the lock)
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.close()
            continue
        if domain_in_use(domain_id):   # checked under the lock: no uam run can be starting in it
            handle.close()
            continue
        try:
            yield Reservation(domain_id, handle.fileno())
        finally:
            # Closing, not unlocking: an explicit unlock would free the domain for children
            # that still run with the inherited descriptor.
            handle.close()
        return
    raise RuntimeError(
        f'every ROS_DOMAIN_ID in {DOMAIN_IDS[0]}..{DOMAIN_IDS[-1]} is held by another run or used by another '
        f'DDS participant on this host (locks in {LOCK_DIR})')
