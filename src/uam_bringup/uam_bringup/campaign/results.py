"""A campaign's results folder: the spec it runs, the journal of finished runs, and the
tables made from it.

    spec.yaml       the spec, as run; a later `uam campaign` on the folder must match it
    runs.jsonl      the journal: one JSON row per finished run, appended and flushed to disk
                    as each run finishes, so an interrupted campaign keeps every finished run
    runs.parquet    the rows as a table (pyarrow), rewritten from the journal whenever a
    runs.csv        campaign stops, and by `uam campaign report`; the CSV has no list columns

A torn last line (the process killed while writing it) is dropped on reading: that run is
simply not done yet. A run recorded as an error of the engine (`status: error`) is run again
by the next `uam campaign` on the folder; its new row replaces the old one.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq
import yaml

from uam_bringup.campaign.spec import CampaignSpec
from uam_bringup.campaign.task import Row
from uam_sim.params import ParameterError

SPEC, JOURNAL, PARQUET, CSV = 'spec.yaml', 'runs.jsonl', 'runs.parquet', 'runs.csv'
LIST_COLUMNS = ('trace', 'tested')


class Journal:
    """The append-only record of finished runs in a results folder."""

    def __init__(self, folder: Path, spec: CampaignSpec) -> None:
        check_folder(folder, spec)
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise ParameterError(f'--out: cannot create {folder} ({error.strerror or error})') from None
        if not (folder / SPEC).exists():
            (folder / SPEC).write_text(yaml.safe_dump(spec.to_mapping(), sort_keys=False))
        self.folder = folder
        self.rows = read_rows(folder)
        self._file = open(folder / JOURNAL, 'a', encoding='utf-8')

    @property
    def done(self) -> set[str]:
        """The runs with a result (an error of the engine is not one)."""
        return {row['run_id'] for row in self.rows if row['status'] != 'error'}

    def append(self, row: Row) -> None:
        self._file.write(json.dumps(row, allow_nan=True) + '\n')
        self._file.flush()
        os.fsync(self._file.fileno())
        self.rows = [old for old in self.rows if old['run_id'] != row['run_id']] + [row]

    def close(self) -> None:
        self._file.close()
        write_tables(self.folder, self.rows)


def check_folder(folder: Path, spec: CampaignSpec) -> None:
    """`folder` is new, or holds results of this very spec (a resume); nothing is written."""
    path = folder / SPEC
    if folder.exists() and not folder.is_dir():
        raise ParameterError(f'--out: {folder} is not a folder')
    if path.exists() and yaml.safe_load(path.read_text()) != spec.to_mapping():
        raise ParameterError(f'--out: {folder} holds the results of another spec ({path}); '
                             'resume with the same spec or choose another folder')
    if folder.exists() and not path.exists() and any(folder.iterdir()):
        raise ParameterError(f'--out: {folder} exists and is not a campaign results folder')


def read_rows(folder: Path) -> list[Row]:
    """The journal's rows, one per run (the last of a repeated run id), a torn last line dropped."""
    path = folder / JOURNAL
    if not path.exists():
        return []
    rows: dict[str, Row] = {}
    lines = path.read_text(encoding='utf-8').splitlines()
    for number, line in enumerate(lines, 1):
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            if number == len(lines):
                break
            raise ParameterError(f'{path}:{number}: not a JSON row; the journal is damaged') from None
        rows.pop(row['run_id'], None)
        rows[row['run_id']] = row
    return list(rows.values())


def _table(rows: Iterable[Row], drop: tuple[str, ...] = (), flat: bool = False) -> pa.Table:
    """The rows as columns; `flat` writes a list or mapping value (a point's `set.plant.joint_limits`,
    say) as its JSON text, for a CSV, which has no nested types."""
    rows = list(rows)
    columns = list(dict.fromkeys(key for row in rows for key in row if key not in drop))

    def cell(value: Any) -> Any:
        return json.dumps(value) if flat and isinstance(value, (dict, list)) else value
    return pa.table({column: [cell(row.get(column)) for row in rows] for column in columns})


def write_tables(folder: Path, rows: list[Row]) -> None:
    """runs.parquet (every column) and runs.csv (without the traces)."""
    if not rows:
        return
    pq.write_table(_table(rows), folder / PARQUET)
    pa_csv.write_csv(_table(rows, drop=LIST_COLUMNS, flat=True), folder / CSV)


def load_rows(folder: Path) -> list[dict[str, Any]]:
    """The rows of a results folder, for the report."""
    if not (folder / JOURNAL).exists():
        raise ParameterError(f'{folder}: no {JOURNAL}; not a campaign results folder')
    return read_rows(folder)
