"""The spatial model against pinocchio (an outside oracle; tests/unit/oracle/spatial.py says how its
conventions map to ours): random vehicles with 1 to 6 joints, revolute and prismatic, arbitrary axes
and inertias, and random states. Both are exact rigid-body algorithms in double precision: 1e-10 allows
rounding only. bench/spatial_oracle.py runs 10,000 states."""

from __future__ import annotations

import pytest

pytest.importorskip('pinocchio')

from oracle.spatial import worst  # noqa: E402

TOLERANCE = 1e-10


def test_agrees_with_pinocchio():
    errors = worst(seed=24, vehicles=5, states=10)    # 6 arms x 5 vehicles x 10 states = 300 states
    assert max(errors.values()) <= TOLERANCE, errors
