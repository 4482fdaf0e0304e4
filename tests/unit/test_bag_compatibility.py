"""Bags recorded before a change of the message definitions read as if recorded today
(docs/architecture.md, "Messages"): through their own schemas, renamed fields under today's names."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.analysis.score import score_recording
from uam_bringup.analysis.tables import score_table
from uam_bringup.running.runner import run_scenario
from uam_sim import topics as contract

FIXED_SIZE = Path(__file__).parents[1] / 'data' / 'bags' / 'fixed_size_messages'


def test_a_bag_of_fixed_size_messages_equals_a_run_of_today():
    old = read_recording(FIXED_SIZE)
    assert old.partial is None and old.corrupt is None and old.end is not None and not old.end.status.failed
    assert old.run_info is not None and old.run_info.git_revision.startswith('3e18a15')
    # The graph equals the in-process run bit for bit (tests/graph/test_graph.py), and the code
    # changed no number since the bag was recorded: so every recorded field equals a new run's.
    new = run_scenario(old.run_info.scenario)
    assert set(new.topics) <= set(old.topics)
    for topic, table in new.topics.items():
        for field, values in table.items():
            recorded = old.topics[topic][field]
            assert recorded.shape == values.shape and recorded.tobytes() == values.tobytes(), (topic, field)
    thrust = old.topics[contract.THRUST.name]['actuation']
    assert thrust.shape == (61, 2) and np.all(thrust[:, 0] > 40.0)      # U1 about the weight, U2 beside it
    assert len(old.impulses) == 1 and old.impulses[0].direction == 3.0
    # Scored as before: the table `uam score` printed at that commit, line for line.
    table = score_table(score_recording(old)).splitlines()[1:]
    assert table[-2] == ('  base: max |x| 0.0079 m, max |z| 0.0022 m, max |pitch| 0.0283 rad, x drift -0.0078 m, '
                         'max CoG offset 0.0080 m')
    assert table[-1].startswith('  effort: u1 peak 49.14 rms 47.73, u2 peak 4.836 rms 2.545, ')
