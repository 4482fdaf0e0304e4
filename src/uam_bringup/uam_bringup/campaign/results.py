"""A campaign's results folder: the spec it runs, the journal of finished runs, and the
tables made from it.

    spec.yaml       the spec, as run; a later `uam campaign` on the folder must match it
    scenarios.json  the sha256 of each base scenario's mapping, as run; a resume must match it
    runs.jsonl      the journal: one JSON row per finished run, appended and flushed to disk
                    as each run finishes, so an interrupted campaign keeps every finished run
    runs.parquet    the rows as a table (pyarrow), rewritten from the journal whenever a
    runs.csv        campaign stops, and by `uam campaign report`; the CSV has no list columns
    campaign.lock   held (fcntl) by the one `uam campaign` writing the folder

spec.yaml, scenarios.json and the tables are written whole or not at all (a temporary file,
fsync, rename). A row is appended by one write of the whole line, then fsync. A torn last line
(the process killed, or the disk full, while writing it) is dropped on reading: that run is
simply not done yet; a campaign that opens the folder first sets the fragment aside in
runs.jsonl.torn and cuts it off, so the next row starts a line of its own. A run recorded as an
error of the engine (`status: error`) is run again by the next `uam campaign` on the folder; its
new row replaces the old one.
"""

from __future__ import annotations

import fcntl
import json
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq
import yaml

from uam_bringup.campaign.spec import CampaignSpec, PlannedRun
from uam_bringup.campaign.task import Row
from uam_sim.params import ParameterError, quoted
from uam_sim.yaml_loading import dump_yaml, load_yaml

SPEC, SCENARIOS, JOURNAL, PARQUET, CSV = 'spec.yaml', 'scenarios.json', 'runs.jsonl', 'runs.parquet', 'runs.csv'
LOCK, TORN = 'campaign.lock', 'runs.jsonl.torn'
TEMPORARY = '.tmp'   # the suffix of a file being written, renamed when whole
LIST_COLUMNS = ('trace', 'tested')


class JournalError(RuntimeError):
    """A row could not be written (a full disk, say): the campaign stops; every row before it is kept."""


def scenario_digests(runs: Iterable[PlannedRun]) -> dict[str, str]:
    """{scenario: sha256 of its base mapping} of the scenarios `runs` are built from."""
    return {run.scenario: run.scenario_sha256 for run in runs}


class Journal:
    """The append-only record of finished runs in a results folder, held by one campaign at a time."""

    def __init__(self, folder: Path, spec: CampaignSpec, runs: Sequence[PlannedRun]) -> None:
        digests = scenario_digests(runs)
        check_folder(folder, spec, runs)
        try:
            folder.mkdir(parents=True, exist_ok=True)
            self._lock = lock(folder)
            try:
                if recorded(folder / SPEC) is None:
                    write_atomically(folder / SPEC, dump_yaml(spec.to_mapping()).encode())
                if recorded(folder / SCENARIOS) is None:
                    write_atomically(folder / SCENARIOS, json.dumps(digests, indent=1).encode())
                check_contents(folder, spec, runs)   # again, now that this process holds the folder
                repair_tail(folder / JOURNAL)
                self.rows = read_rows(folder)
                self._fd = os.open(folder / JOURNAL, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
            except BaseException:
                self._lock.close()
                raise
        except OSError as error:
            raise ParameterError(f'--out: cannot write {folder} ({error.strerror or error})') from None
        self.folder = folder

    @property
    def done(self) -> set[str]:
        """The runs with a result (an error of the engine is not one)."""
        return {row['run_id'] for row in self.rows if row['status'] != 'error'}

    def append(self, row: Row) -> None:
        """Write the row as one whole line (one write, then fsync): a crash or a full disk leaves at
        most a torn last line, which the next campaign on the folder sets aside."""
        line = (json.dumps(row, allow_nan=True) + '\n').encode()
        try:
            write_all(self._fd, line)
            os.fsync(self._fd)
        except OSError as error:
            raise JournalError(f'cannot write {self.folder / JOURNAL} ({error.strerror or error}, '
                               f'errno {error.errno})') from None
        self.rows = [old for old in self.rows if old['run_id'] != row['run_id']] + [row]

    def close(self) -> str:
        """Close the journal and release the folder; the tables written from it, or why not (the
        journal is what counts: `uam campaign report` writes them again). Returns '' or the reason."""
        os.close(self._fd)
        try:
            write_tables(self.folder, self.rows)
            return ''
        except OSError as error:
            return f'{PARQUET} and {CSV} not written ({error.strerror or error}); `uam campaign report` writes them'
        finally:
            self._lock.close()


def lock(folder: Path) -> Any:
    """The folder's lock file, held (released when the returned file is closed, or when this
    process ends however it ends); a folder another campaign holds is refused at once."""
    handle = open(folder / LOCK, 'a+', encoding='utf-8')   # noqa: SIM115 (held open: it is the lock)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        handle.seek(0)
        holder = handle.read(20).strip() or 'unknown'
        handle.close()
        raise ParameterError(f'--out: {folder} is in use by another `uam campaign` (pid {holder}); '
                             'wait for it to end or choose another folder') from None
    handle.truncate(0)
    handle.write(str(os.getpid()))
    handle.flush()
    return handle


def check_unlocked(folder: Path) -> None:
    """Refuse a folder another campaign holds now (a check before the cluster starts; the
    Journal takes the lock itself)."""
    if (folder / LOCK).exists():
        lock(folder).close()


def write_all(fd: int, data: bytes) -> None:
    """`data` written at `fd`, in one write unless the disk fills (then the next write fails)."""
    written = 0
    while written < len(data):   # a regular file writes short only when the disk fills
        written += os.write(fd, data[written:])


def write_atomically(path: Path, data: bytes) -> None:
    """`path` holds `data` whole, or is as it was: a full disk never leaves half a file."""
    def write(temporary: Path) -> None:
        fd = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        try:
            write_all(fd, data)
        finally:
            os.close(fd)
    write_file_atomically(path, write)


def write_file_atomically(path: Path, write: Callable[[Path], object]) -> None:
    """`write(temporary)`, fsync, then rename over `path`; the temporary file is removed on failure."""
    temporary = path.with_name(path.name + TEMPORARY)
    try:
        write(temporary)
        with open(temporary, 'rb') as handle:
            os.fsync(handle.fileno())
        os.replace(temporary, path)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise
    directory = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(directory)   # the rename itself survives a crash
    finally:
        os.close(directory)


def recorded(path: Path) -> Any:
    """The mapping a folder file records, or None where there is none to hold a campaign to:
    no file, or an empty or unreadable one (the disk full when it was written by an older
    campaign, which wrote in place)."""
    try:
        data = load_yaml(path)   # JSON is YAML
    except (OSError, UnicodeDecodeError, yaml.YAMLError, ParameterError):
        return None
    return data if isinstance(data, Mapping) and data else None


def check_folder(folder: Path, spec: CampaignSpec, runs: Sequence[PlannedRun]) -> None:
    """`folder` is new, or holds results of this very spec and of the same scenario files (a
    resume) and no other campaign holds it; nothing is written."""
    if folder.exists() and not folder.is_dir():
        raise ParameterError(f'--out: {folder} is not a folder')
    if folder.exists():
        check_unlocked(folder)
        check_contents(folder, spec, runs)


def check_contents(folder: Path, spec: CampaignSpec, runs: Sequence[PlannedRun]) -> None:
    """The existing `folder` holds nothing but a campaign's files, of this spec and scenarios."""
    ours = {SPEC, SCENARIOS, JOURNAL, TORN, LOCK, PARQUET, CSV}
    if not (folder / SPEC).exists() and any(path.name.removesuffix(TEMPORARY) not in ours
                                             for path in folder.iterdir()):
        raise ParameterError(f'--out: {folder} exists and is not a campaign results folder')
    old = recorded(folder / SPEC)
    if old is None and read_rows(folder):
        raise ParameterError(f'--out: {folder / SPEC} is empty or unreadable but {JOURNAL} holds runs; '
                             'put the spec back or choose another folder')
    if old is not None and old != spec.to_mapping():
        raise ParameterError(f'--out: {folder} holds the results of another spec ({folder / SPEC}); '
                             'resume with the same spec or choose another folder')
    digests = recorded(folder / SCENARIOS) or {}
    for name, digest in scenario_digests(runs).items():
        if digests.get(name, digest) != digest:
            raise ParameterError(f'--out: the scenario {name} changed since this campaign started (its sha256 is '
                                 f'not the one in {folder / SCENARIOS}); put it back as it was, or choose another '
                                 'folder for the new experiment')


def repair_tail(path: Path) -> None:
    """A journal that ends in a torn line ends at the last whole one: a fragment that is a whole
    row gets its newline, anything else is set aside (appended to runs.jsonl.torn) and cut off."""
    if not path.exists():
        return
    with open(path, 'rb+') as handle:
        start = _last_line_start(handle, handle.seek(0, os.SEEK_END))
        handle.seek(start)
        tail = handle.read()
        if not tail or tail.endswith(b'\n'):
            return
        if _row_or_none(tail) is not None:
            handle.write(b'\n')
        else:
            with open(path.with_name(TORN), 'ab') as torn:
                torn.write(tail + b'\n')
                torn.flush()
                os.fsync(torn.fileno())
            handle.truncate(start)
        handle.flush()
        os.fsync(handle.fileno())


def _last_line_start(handle: Any, size: int, block: int = 1 << 16) -> int:
    """The offset just after the last newline of the file's first `size` bytes (0: none), read
    backwards a block at a time (a journal of a million runs is gigabytes)."""
    end = size
    while end > 0:
        begin = max(0, end - block)
        handle.seek(begin)
        at = handle.read(end - begin).rfind(b'\n')
        if at >= 0:
            return begin + at + 1
        end = begin
    return 0


def _row_or_none(line: bytes | str) -> Row | None:
    """The row a line holds: a JSON object with a text run_id and status; else None."""
    try:
        row = json.loads(line)
    except (json.JSONDecodeError, UnicodeDecodeError, RecursionError):
        return None
    if isinstance(row, dict) and isinstance(row.get('run_id'), str) and isinstance(row.get('status'), str):
        return row
    return None


def read_rows(folder: Path) -> list[Row]:
    """The journal's rows, one per run (the last of a repeated run id), a torn last line dropped.
    Every line is checked: anything but a row gives one line naming the file and line."""
    path = folder / JOURNAL
    if not path.exists():
        return []
    rows: dict[str, Row] = {}
    try:
        lines = path.read_text(encoding='utf-8').splitlines(keepends=True)
    except (OSError, UnicodeDecodeError) as error:
        raise ParameterError(f'{path}: cannot be read as a journal ({type(error).__name__})') from None
    for number, line in enumerate(lines, 1):
        row = _row_or_none(line)
        if row is None:
            if number == len(lines) and not line.endswith('\n'):
                break   # a torn last line: that run is not done
            raise ParameterError(f'{path}:{number}: not a journal row (a JSON object with run_id and status), '
                                 f'got {quoted(line.strip())}; the journal is damaged')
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
    write_file_atomically(folder / PARQUET, lambda path: pq.write_table(_table(rows), path))
    write_file_atomically(folder / CSV, lambda path: pa_csv.write_csv(_table(rows, drop=LIST_COLUMNS, flat=True), path))


def load_rows(folder: Path) -> list[dict[str, Any]]:
    """The rows of a results folder, for the report."""
    if not (folder / JOURNAL).exists():
        raise ParameterError(f'{folder}: no {JOURNAL}; not a campaign results folder')
    return read_rows(folder)
