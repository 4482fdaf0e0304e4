"""Parameter dataclasses: the paper's defaults, and errors that name the key and range; the table of
their units and meanings (uam_sim.parameter_docs) holds every field, and the ranges the nodes' descriptors
state are those of the checks."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

from uam_clik.params import ClikParams
from uam_clik.trajectory import TrajectoryParams
from uam_sim.control.pid_hover import MAX_TILT, PidGains
from uam_sim.disturbances.impulse import Impulse, impulses_from_list
from uam_sim.models.start import InitialParams
from uam_sim.parameter_docs import SECTION_DOCS
from uam_sim.params import (
    ArmParams,
    ModelErrorParams,
    NoiseParams,
    ParameterError,
    UamParams,
    UavParams,
    WindParams,
    allowed_range,
    flat_parameters,
    from_mapping,
)
from uam_sim.plant_config import PlantConfig, load_plant_config

CONFIG = Path(__file__).resolve().parents[2] / 'config' / 'plant.yaml'


def test_defaults_are_the_papers_tables():
    p = UamParams()
    assert (p.uav.mass, p.uav.inertia, p.uav.joint_offset) == (4.2, 0.4097, (0.0, -0.1))
    assert p.arm.masses == (0.3, 0.3) and p.arm.inertias == (0.0016, 0.0016)
    assert p.arm.lengths == (0.25, 0.25) and p.arm.com_distances == (0.125, 0.125)
    assert math.isclose(p.total_mass, 4.8)
    w = WindParams()
    assert (w.n_sines, w.omega_min, w.omega_max, w.altitude, w.w20_knots) == (40, 0.1, 1.5, 3.0, 15.0)
    assert (w.alpha, w.beta, w.cylinder_radius, w.cylinder_height, w.air_factor) == (0.2736, 0.2768, 0.454, 0.175, 0.61)
    n = NoiseParams()
    assert (n.position, n.velocity, n.angle, n.angular_rate) == (0.005, 0.005, 0.001, 0.005)
    e = ModelErrorParams()
    assert (e.mode, e.uav_mass, e.link_mass, e.uav_inertia, e.link_inertia) == ('max', 0.15, 0.02, 0.15, 0.05)


def test_config_file_holds_the_defaults():
    assert load_plant_config(CONFIG) == PlantConfig()


def test_three_link_arm():
    arm = ArmParams.uniform(3)
    assert arm.n == 3 and arm.com_distances == (0.125,) * 3


@pytest.mark.parametrize('build, message', [
    (lambda: UavParams(mass=-1.0), r'uav.mass: -1 is outside the allowed range \(0, inf\]'),
    (lambda: UavParams(inertia=0.0), r'uav.inertia: 0 is outside the allowed range \(0, inf\]'),
    (lambda: UavParams(mass=float('nan')), 'uav.mass: must be finite'),
    (lambda: UavParams(joint_offset=(0.0,)), r'uav.joint_offset: expected 2 values, got 1'),
    (lambda: ArmParams(masses=(0.3, 0.3), inertias=(0.0016,)), r'arm.inertias: expected 2 values, got 1'),
    (lambda: ArmParams(masses=()), 'arm.masses: need at least one link'),
    (lambda: ArmParams(lengths=(0.25, -0.1)), r'arm.lengths\[1\]: -0.1 is outside'),
    (lambda: ArmParams(com_distances=(0.125, 0.3)),
     r'arm.com_distances\[1\]: 0.3 is outside the allowed range \[0, 0.25\]'),
    (lambda: UamParams(gravity=-9.81), r'gravity: -9.81 is outside the allowed range \[0, 100\]'),
    (lambda: WindParams(n_sines=0), r'wind.n_sines: 0 is outside the allowed range \[1, 10000\]'),
    (lambda: WindParams(omega_max=0.05), r'wind.omega_max: 0.05 is outside the allowed range \(0.1, inf\]'),
    (lambda: NoiseParams(angle=-0.001), r'noise.angle: -0.001 is outside'),
    (lambda: ModelErrorParams(mode='worst'), "model_error.mode: 'worst' is not one of max, sampled, none"),
    (lambda: Impulse(profile='square'), "impulse.profile: 'square' is not one of"),
    (lambda: Impulse(duration=0.0), r'impulse.duration: 0 is outside the allowed range \(0, inf\]'),
    (lambda: UavParams(mass='heavy'), "uav.mass: expected a number, got 'heavy'"),
])
def test_bad_values_name_key_and_range(build, message):
    with pytest.raises(ParameterError, match=message):
        build()


def test_unknown_keys_are_named():
    with pytest.raises(ParameterError, match=r'unknown key plant.uav.masss; allowed: mass, inertia, joint_offset'):
        from_mapping(PlantConfig, {'plant': {'uav': {'masss': 4.0}}})
    with pytest.raises(ParameterError, match=r'unknown key wnd'):
        from_mapping(PlantConfig, {'wnd': {}})
    with pytest.raises(ParameterError, match=r'unknown key impulses\[1\].peek'):
        impulses_from_list([{'peak': 1.0}, {'peek': 2.0}])


def test_yaml_overrides(tmp_path):
    path = tmp_path / 'p.yaml'
    path.write_text('plant:\n  arm:\n    masses: [0.3, 0.3, 0.3]\n    inertias: [0.0016, 0.0016, 0.0016]\n'
                    '    lengths: [0.25, 0.25, 0.25]\n    com_distances: [0.125, 0.125, 0.125]\n'
                    'noise: {enabled: false}\n')
    config = load_plant_config(path)
    assert config.plant.arm.n == 3 and not config.noise.enabled
    assert config.wind == WindParams()


def test_flat_parameters_write_a_float_field_as_a_float():
    # A scenario's `clik.kd: 30` is an int in YAML; the node declares a double and refuses an int.
    from uam_clik.params import ClikParams
    from uam_clik.trajectory import TrajectoryParams
    from uam_sim.params import flat_parameters
    clik = flat_parameters(ClikParams(kd=30, kp=50), 'clik')
    assert type(clik['clik.kd']) is float and type(clik['clik.kp']) is float
    assert clik['clik.algorithm'] == 'acceleration'
    assert type(flat_parameters(TrajectoryParams(t_post=0), 'trajectory')['trajectory.t_post']) is float
    assert type(flat_parameters(UamParams(), 'plant')['plant.arm.masses']) is list


SECTIONS = {'plant': UamParams, 'initial': InitialParams, 'wind': WindParams, 'noise': NoiseParams,
            'model_error': ModelErrorParams, 'pid': PidGains, 'clik': ClikParams, 'trajectory': TrajectoryParams}


def test_the_parameter_table_holds_every_section_parameter_and_no_other():
    flat = {name for prefix, cls in SECTIONS.items() for name in flat_parameters(cls(), prefix)}
    impulses = {f'impulses.{field.name}' for field in dataclasses.fields(Impulse)}
    assert set(SECTION_DOCS) == flat | impulses
    for name, (unit, meaning) in SECTION_DOCS.items():
        assert unit and len(meaning) >= 12, name


def test_a_parameter_range_is_that_of_its_dataclass_check():
    def text(cls, prefix, name):
        allowed = allowed_range(cls, prefix, name, flat_parameters(cls(), prefix)[name])
        return allowed and allowed.text()
    assert text(UamParams, 'plant', 'plant.uav.mass') == '(0, inf]'
    assert text(UamParams, 'plant', 'plant.gravity') == '[0, 100]'
    assert text(UamParams, 'plant', 'plant.joint_limits.torque') == '(0, inf]'
    assert text(UamParams, 'plant', 'plant.model') is None
    assert text(WindParams, 'wind', 'wind.n_sines') == '[1, 10000]'
    # A bound on another field's value is not a fixed range: the check states it.
    assert text(WindParams, 'wind', 'wind.omega_max') == '(0, inf]'
    assert text(UamParams, 'plant', 'plant.arm.com_distances') == '[0, inf]'
    assert text(PidGains, 'pid', 'pid.max_tilt') == f'[0, {MAX_TILT:g}]'
    assert text(ClikParams, 'clik', 'clik.damping') == '(0, 1000]'
    assert text(TrajectoryParams, 'trajectory', 'trajectory.t_post') == '[0, inf]'
    assert text(InitialParams, 'initial', 'initial.base_pose') == '[-inf, inf]'
    with pytest.raises(ParameterError, match=r'wind.omega_max: 0.05 is outside the allowed range \(0.1, inf\]'):
        WindParams(omega_max=0.05)
