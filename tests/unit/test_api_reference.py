"""docs/api/ is what the sources' docstrings give (tools/api_reference.py): a docstring changed without
regenerating the reference fails here, with the command that regenerates it."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_api_reference_matches_the_sources():
    result = subprocess.run([sys.executable, str(ROOT / 'tools' / 'api_reference.py'), '--check'],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr


def test_a_stale_page_is_named(tmp_path):
    # A copy of the checkout whose uam_clik page was edited by hand: the check names it and fails.
    copy = tmp_path / 'checkout'
    (copy / 'tools').mkdir(parents=True)
    (copy / 'tools' / 'api_reference.py').write_text((ROOT / 'tools' / 'api_reference.py').read_text())
    (copy / 'src').symlink_to(ROOT / 'src', target_is_directory=True)
    shutil.copytree(ROOT / 'docs' / 'api', copy / 'docs' / 'api')
    page = copy / 'docs' / 'api' / 'uam_clik.md'
    page.write_text(page.read_text().replace('Acceleration-level CLIK', 'Acceleration CLIK'))
    result = subprocess.run([sys.executable, str(copy / 'tools' / 'api_reference.py'), '--check'],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 1
    assert 'docs/api/uam_clik.md not what the sources give' in result.stderr and 'api_reference.py' in result.stderr
