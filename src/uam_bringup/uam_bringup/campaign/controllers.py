"""`uam controllers`: every CLIK algorithm and variant on the paper's scenarios, in one table
(docs/controllers.md, "Every algorithm and variant").

Each variant is a set of scenario overrides on a 2- or 3-link arm. Three campaigns per arm,
generated here and run on the campaign engine (resumable; results under
bags/campaigns/controllers_*): the circle of Figs 8/9 (wind, noise, model error at its maximum)
over `realizations` draws; the 12 N impulse of Fig 10 (no wind or noise: one run); and the
impulse toward -x at which the run fails, by bisection, on the shortened impulse setting of
docs/controllers.md with the model error sampled. The table gives medians over realizations.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from uam_bringup.analysis.report import write_section
from uam_bringup.campaign.command import campaign_folder, run_spec
from uam_bringup.campaign.engine import connect, disconnect
from uam_bringup.campaign.results import check_folder
from uam_bringup.campaign.spec import CampaignSpec, plan, spec_from_mapping
from uam_bringup.campaign.task import Row
from uam_bringup.configuration.paths import scenario_path
from uam_bringup.configuration.scenario import load_scenario_data
from uam_sim.models.servo import LIMIT_BITS

CIRCLE = {2: 'fig08_vel', 3: 'fig09_vel_3dof'}      # the circle, by the arm's links
IMPULSE = 'fig10_vel_impulse'                       # the 12 N push; a 3-link arm takes fig09's arm
# The failure search of docs/controllers.md: the push 2 s after the start, the run 6 s after it.
ENVELOPE_SETTING = {'trajectory.t_path': 2.0, 'trajectory.t_post': 6.0, 'impulses.0.start': 2.0,
                    'model_error.mode': 'sampled'}
ENVELOPE = {'key': 'impulses.0.peak', 'low': 0.0, 'high': 128.0, 'tolerance': 0.5}
ENVELOPE_REALIZATIONS = 4
SEED = 2026


def servo_limits(n: int) -> dict[str, Any]:
    """The DYNAMIXEL XM540-W150 arm of docs/model.md, "Joint limits", for n joints."""
    return {'position': [[-math.pi, 0.0]] + [[-2.97, 2.97]] * (n - 1), 'velocity': 5.55, 'acceleration': 100.0,
            'torque': 7.3}


@dataclasses.dataclass(frozen=True)
class Variant:
    label: str
    overrides: tuple[tuple[str, Any], ...]
    links: int = 2


def _variant(label: str, links: int = 2, **overrides: Any) -> Variant:
    """A variant from keyword overrides, `__` for the dots of a key (clik__kp: clik.kp)."""
    return Variant(label, tuple((key.replace('__', '.'), value) for key, value in overrides.items()), links)


VARIANTS = (
    _variant('velocity (paper)', clik__algorithm='velocity'),
    _variant('velocity, momentum correction 5/s', clik__algorithm='velocity', clik__momentum_gain=5.0),
    _variant('acceleration (paper)', clik__algorithm='acceleration'),
    _variant('acceleration, base velocity by Eq 26', clik__algorithm='acceleration', clik__base_velocity='momentum'),
    _variant('fixed_base baseline', clik__algorithm='fixed_base'),
    _variant('frozen baseline', clik__algorithm='frozen'),
    _variant('velocity + base position loop', clik__algorithm='velocity', pid__control_x=True),
    _variant('acceleration + base position loop', clik__algorithm='acceleration', pid__control_x=True),
    _variant('velocity + servo limits', clik__algorithm='velocity', plant__joint_limits=servo_limits(2)),
    _variant('acceleration + servo limits', clik__algorithm='acceleration', plant__joint_limits=servo_limits(2)),
    _variant('velocity, 3-DOF', 3, clik__algorithm='velocity'),
    _variant('velocity, 3-DOF, manipulability task', 3, clik__algorithm='velocity', clik__null_space='manipulability'),
    _variant('velocity, 3-DOF, reaction task (k = 1000)', 3, clik__algorithm='velocity', clik__null_space='reaction',
             clik__null_space_gain=1000.0),
    _variant('acceleration, 3-DOF', 3, clik__algorithm='acceleration'),
    _variant('acceleration, 3-DOF, manipulability task', 3, clik__algorithm='acceleration',
             clik__null_space='manipulability'),
    _variant('acceleration, 3-DOF, reaction task (k = 1000)', 3, clik__algorithm='acceleration',
             clik__null_space='reaction', clik__null_space_gain=1000.0),
)


def specs(links: int, realizations: int) -> dict[str, CampaignSpec]:
    """The circle, impulse and envelope campaigns of the variants with `links` links."""
    variants = [v for v in VARIANTS if v.links == links]
    arm = ({'plant.arm': load_scenario_data(scenario_path(CIRCLE[3]))['plant']['arm']} if links == 3 else {})
    points = [dict(v.overrides) for v in variants]
    name = f'controllers_{links}dof'
    common = {'seed': SEED, 'description': f'docs/controllers.md, "Every algorithm and variant" ({links} links)'}
    return {
        'circle': spec_from_mapping({**common, 'name': f'{name}_circle', 'scenarios': [CIRCLE[links]],
                                     'realizations': realizations, 'points': points}),
        'impulse': spec_from_mapping({**common, 'name': f'{name}_impulse', 'scenarios': [IMPULSE], 'realizations': 1,
                                      'points': [{**arm, **p} for p in points]}),
        'envelope': spec_from_mapping({**common, 'name': f'{name}_envelope', 'scenarios': [IMPULSE],
                                       'realizations': ENVELOPE_REALIZATIONS, 'bisect': ENVELOPE,
                                       'points': [{**arm, **ENVELOPE_SETTING, **p} for p in points]}),
    }


def _median(rows: Sequence[Row], name: str) -> float:
    values = np.array([np.nan if row.get(name) is None else row[name] for row in rows], dtype=float)
    return float(np.nanmedian(values)) if np.isfinite(values).any() else math.nan


def _cell(value: float, scale: float = 1.0, digits: int = 3) -> str:
    return '-' if math.isnan(value) else f'{value * scale:.{digits}g}'


def _limit_steps(rows: Sequence[Row], where: str) -> str:
    """Median steps per limit kind, position / velocity / acceleration / torque; '-' when none acted."""
    counts = [_median(rows, f'{where}.{kind}.steps') for kind in LIMIT_BITS]
    return '-' if not any(c > 0 for c in counts) else ' / '.join(_cell(c, digits=4) for c in counts)


def table(rows: dict[str, list[Row]]) -> str:
    """The Markdown table: one line per variant, the medians of its runs."""
    lines = ['| variant | circle: max error [mm] | rms on the path [mm] | base max \\|x\\| [mm] | '
             'base max \\|pitch\\| [mrad] | servo limits (p / v / a / τ steps) | CLIK at its limits (p / v / a / τ) | '
             '12 N: peak [mm] | settling [s] | fails from [N] |', '|---|---|---|---|---|---|---|---|---|---|']
    for variant in VARIANTS:
        # A variant is point i of its arm's campaigns, i its place among the variants of that arm.
        point = [v for v in VARIANTS if v.links == variant.links].index(variant)
        kinds = {kind: [row for row in rows[f'{variant.links}:{kind}'] if row['status'] != 'error'
                        and int(row['run_id'].rsplit('/', 2)[1]) == point]
                 for kind in ('circle', 'impulse', 'envelope')}
        circle, impulse, envelope = kinds['circle'], kinds['impulse'], kinds['envelope']
        never = sum(row.get('threshold') is None for row in envelope)
        threshold = _cell(_median(envelope, 'threshold'), digits=4) + (f' ({never} never)' if never else '')
        lines.append(f'| {variant.label} | {_cell(_median(circle, "path.max"), 1e3)} | '
                     f'{_cell(_median(circle, "path.rmse"), 1e3)} | {_cell(_median(circle, "base.max_abs_x"), 1e3)} | '
                     f'{_cell(_median(circle, "base.max_abs_pitch"), 1e3)} | '
                     f'{_limit_steps(circle, "servo")} | {_limit_steps(circle, "clik")} | '
                     f'{_cell(_median(impulse, "impulse_0.peak"), 1e3)} | '
                     f'{_cell(_median(impulse, "impulse_0.settling_time"))} | {threshold} |')
    return '\n'.join(lines)


def run_controllers(realizations: int, workers: int | None, scheduler: str | None, markdown: Path | None) -> int:
    planned = {(links, kind): (spec, plan(spec, {name: scenario_path(name) for name in spec.scenarios}))
               for links in (2, 3) for kind, spec in specs(links, realizations).items()}
    for spec, runs in planned.values():
        check_folder(campaign_folder(spec), spec, runs)
    rows: dict[str, list[Row]] = {}
    client = connect(workers, scheduler)
    try:
        for (links, kind), (spec, runs) in planned.items():
            done = run_spec(spec, runs, campaign_folder(spec), client)
            if done is None:
                return 1
            rows[f'{links}:{kind}'] = done
    finally:
        disconnect(client)
    text = (f'{table(rows)}\n\nCircle: medians over {realizations} realizations; the 12 N push: one run (no wind '
            f'or noise); failure threshold: medians over {ENVELOPE_REALIZATIONS} searches to '
            f'{ENVELOPE["tolerance"]} N. `uam controllers --realizations {realizations}`.\n')
    if markdown:
        write_section(markdown, 'controllers:table', text)
        print(f'wrote {markdown}')
    print(text)
    return 0
