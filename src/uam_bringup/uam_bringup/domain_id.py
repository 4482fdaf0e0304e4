"""Reserve a ROS_DOMAIN_ID that no other run or test on this host is using.

Each run of the graph gets a domain of its own so that parallel runs never see
each other's topics. The reservation is an exclusive lock on a file per id: the
kernel drops it when the holder exits, however it exits, so a crashed run never
leaks its id; a run's nodes inherit the lock, so a domain stays reserved until the last
of them is gone, even when the launcher itself is killed.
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
        handle = open(lock_path(domain_id), 'w')
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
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
        f'every ROS_DOMAIN_ID in {DOMAIN_IDS[0]}..{DOMAIN_IDS[-1]} is held by another run on this host '
        f'(locks in {LOCK_DIR})')
