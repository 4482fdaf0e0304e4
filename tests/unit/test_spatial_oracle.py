"""The spatial model against pinocchio (an outside oracle; tests/unit/oracle/spatial.py says how its
conventions map to ours): random vehicles with 1 to 6 joints, revolute and prismatic, arbitrary axes
and inertias, and random states. Both are exact rigid-body algorithms in double precision: 1e-10 allows
rounding only. bench/spatial_oracle.py runs 10,000 states."""

from __future__ import annotations

import pytest

pytest.importorskip('pinocchio')

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from uam_sim.models.spatial.model import SpatialModel  # noqa: E402
from uam_sim.models.spatial.vehicle import load_vehicle  # noqa: E402
from uam_sim.params import UamParams  # noqa: E402

from oracle.spatial import worst, worst_of  # noqa: E402

VEHICLES = Path(__file__).resolve().parents[2] / 'config' / 'plants'

TOLERANCE = 1e-10


def test_agrees_with_pinocchio():
    errors = worst(seed=24, vehicles=5, states=10)    # 6 arms x 5 vehicles x 10 states = 300 states
    assert max(errors.values()) <= TOLERANCE, errors


@pytest.mark.parametrize('vehicle', sorted(VEHICLES.glob('*.yaml')), ids=lambda path: path.stem)
def test_the_reference_vehicles_agree_with_pinocchio(vehicle):
    """Every vehicle of config/plants/ (the paper's octocopter, the hexarotor with its 6-DOF arm), read
    from its file, in random states."""
    found = worst_of(SpatialModel(UamParams(), load_vehicle(vehicle)), np.random.default_rng(7), 40)
    assert max(found.values()) <= TOLERANCE, found
