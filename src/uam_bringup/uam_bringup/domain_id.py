"""Reserve a ROS_DOMAIN_ID that no other run or test on this host is using.

Each run of the graph gets a domain of its own so that parallel runs never see
each other's topics. The reservation is an exclusive lock on a file per id: the
kernel drops it when the holder exits, however it exits, so a crashed run never
leaks its id.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

# Fast DDS maps a domain to UDP ports 7400 + 250 * id + ...; ids above 232 do not
# fit in 16 bits, and 0 is everyone's default, so runs use 1..100.
DOMAIN_IDS = range(1, 101)
LOCK_DIR = Path(tempfile.gettempdir()) / 'uam-ros-domain-ids'


@contextlib.contextmanager
def reserved_domain_id() -> Iterator[int]:
    """Hold a free domain id for the duration of the `with` block."""
    LOCK_DIR.mkdir(exist_ok=True)
    # Start the search at a pid-dependent id so that concurrent callers rarely race.
    offset = os.getpid() % len(DOMAIN_IDS)
    candidates = list(DOMAIN_IDS[offset:]) + list(DOMAIN_IDS[:offset])
    for domain_id in candidates:
        handle = open(LOCK_DIR / f'{domain_id}.lock', 'w')
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.close()
            continue
        try:
            yield domain_id
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
            handle.close()
        return
    raise RuntimeError(
        f'every ROS_DOMAIN_ID in {DOMAIN_IDS.start}..{DOMAIN_IDS.stop - 1} is held by '
        f'another run on this host (locks in {LOCK_DIR})')
