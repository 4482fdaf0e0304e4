"""Where a command's text goes: a file, or stdout for '-'."""

from __future__ import annotations

import sys
from pathlib import Path


def write(target: str, text: str) -> None:
    if target == '-':
        sys.stdout.write(text)
    else:
        Path(target).write_text(text)
