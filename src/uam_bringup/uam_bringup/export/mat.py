"""`uam export BAG --mat FILE`: a recorded run as a MATLAB file (scipy.io.savemat, MAT 5).

One struct per recorded topic, named by the topic's last part (`state` for `uam/state`,
`clik_status`, `run_end`, ...), with one field per recorded field as the bag reader gives it
(one row per message, `step` and `t` [s] included: a time series is a column), and `run_info`,
the run's complete description (`RunInfo`, YAML) as text, and `dt` [s].

In MATLAB: `r = load('run.mat'); plot(r.state.t, r.state.base_pose(:, 1))`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from uam_bringup.record import Recording
from uam_sim.params import ParameterError


def struct_name(topic: str) -> str:
    """The MATLAB name of a topic's struct: its last part (`uam/clik_status` -> `clik_status`)."""
    return topic.rsplit('/', 1)[-1]


def mat_contents(recording: Recording) -> dict[str, object]:
    """The variables of the MAT file: a struct per topic, `run_info` and `dt`."""
    contents: dict[str, object] = {}
    for topic, table in recording.topics.items():
        struct = {name: np.asarray(values) for name, values in table.items()}
        struct['t'] = np.asarray(table['step']) * recording.dt
        contents[struct_name(topic)] = struct
    contents['run_info'] = recording.run_info.to_yaml() if recording.run_info else ''
    contents['dt'] = recording.dt
    return contents


def write_mat(recording: Recording, out: Path) -> Path:
    """Write `recording` as the MAT file `out` (a new file ending in .mat)."""
    from scipy.io import savemat  # only this command needs scipy.io
    if out.suffix != '.mat':
        raise ParameterError(f'--mat: {out.name} must end in .mat')
    if out.exists():
        raise ParameterError(f'--mat: {out} exists; name a new file')
    try:
        savemat(out, mat_contents(recording), oned_as='column', do_compression=True)
    except OSError as error:
        raise ParameterError(f'--mat: cannot write {out} ({error.strerror or error})') from None
    return out
