"""One realization as the batched kernel takes it: its constants and the signals that depend on its
seeds only, prepared in Python before the loop with the code the per-node runner runs.

What the per-node runner builds per run (uam_bringup.running.runner.run_scenario), built the same
way here: the plant model (uam_sim.models.registry.make_model), the wind realization
(uam_sim.disturbances.registry.make_wind), the impulses in the model's world, the sensor
(BaseSensor), the PID holding the start (make_hover), the controller's believed model
(Table 5) and its CLIK (make_clik), the trajectory. Of these, the kernel takes
numbers: the chains' arrays, the PID's constants, the CLIK's gains, options and limits.

The signals, O(steps) floats per run:

- the sensor's standard normal draws, one row per step (BaseSensor.presample: the draws of
  `measure`, BLOCK at a time from one Generator per measured quantity);
- the wind velocity w(t_k) [m/s] (Eqs 29-30): for the paper's gust, its own numpy expression for
  every step at once (numpy's np.sin and pairwise np.sum give each step's value bit for bit as the
  per-step call does; tests/unit/test_batch.py holds it), for any other wind model its `velocity`
  step by step;
- the impulses' force on the end-effector [N] (uam_sim.disturbances.impulse.ee_force), shared by
  the realizations of one scenario: exactly +0.0 outside [start, start + duration) of every impulse
  (a retired or future impulse adds +-0.0 to +0.0), computed by ee_force inside;
- the reference x_e,des(t_k), its velocity and acceleration (the Trajectory), shared likewise.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from uam_bringup.batch import kernel
from uam_bringup.configuration.scenario import Scenario
from uam_clik.acceleration_clik import AccelerationClik
from uam_clik.algorithms import make_clik
from uam_clik.baselines import FixedBaseClik, FrozenArm
from uam_clik.kernels import Options
from uam_clik.trajectory import Trajectory, TrajectoryParams
from uam_clik.velocity_clik import VelocityClik
from uam_sim.control.pid_hover import PidHover
from uam_sim.control.registry import make_hover
from uam_sim.disturbances.base import world_indices
from uam_sim.disturbances.impulse import Impulse, ee_force, in_world
from uam_sim.disturbances.registry import make_wind
from uam_sim.disturbances.wind import SumOfSinesGust, effective_areas
from uam_sim.models import servo
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.registry import initial_condition, make_model
from uam_sim.models.start import InitialCondition
from uam_sim.params import ParameterError
from uam_sim.sensors.noise import BaseSensor

# The controller classes the kernel runs, by its codes (kernel.VELOCITY, ...).
ALGORITHMS = {VelocityClik: kernel.VELOCITY, AccelerationClik: kernel.ACCELERATION, FixedBaseClik: kernel.FIXED_BASE,
              FrozenArm: kernel.FROZEN}
BATCHED_MODEL = PlanarModel.name   # the plant.model the engine runs (others: ParameterError naming plant.model)
WIND_CHUNK = 2048   # steps of the gust evaluated at once (memory: chunk x axes x sines floats)

# The start posture depends on the plant and the initial section only (as the campaign's task caches it).
cached_initial_condition = functools.lru_cache(maxsize=64)(initial_condition)


@dataclasses.dataclass
class Realization:
    """One run's numbers for the kernel (SI units; n joints, S = scenario.steps)."""

    scenario: Scenario
    initial: InitialCondition
    chains: tuple[np.ndarray, ...]   # (true base (6,), true links (n, 4), believed ..., gravity ...)
    pid: np.ndarray                  # (15,) pid_hover.PID_CONSTANTS
    algorithm: int                   # kernel.VELOCITY, ...
    gains: np.ndarray                # (6,) uam_clik.kernels.Gains
    options: np.ndarray              # (2,) int: uam_clik.kernels.Options
    clik_limits: np.ndarray | None   # (n, 5) servo.limits_array, or None
    plant_limits: np.ndarray | None  # (n, 5), or None
    noise_on: bool
    sigma: np.ndarray                # (6,) [m, m, rad, m/s, m/s, rad/s]
    draws: np.ndarray                # (S + 1, 6) standard normal
    wind_velocity: np.ndarray        # (S + 1, 2) [m/s]
    areas: np.ndarray                # (S_ex [m^2], S_ez [m^2], A [kg/m^3]) of Eqs 35-36
    ee_forces: np.ndarray            # (S + 1, 2) [N], shared by the realizations of a scenario
    reference: np.ndarray            # (S + 1, 3, 2): position [m], velocity [m/s], acceleration [m/s^2], shared
    impulse_starts: np.ndarray       # (impulses,) [s]


def _refuse(scenario: Scenario) -> PlanarModel:
    model = make_model(scenario.plant)
    if not isinstance(model, PlanarModel):
        raise ParameterError(f'plant.model: the batched engine runs the planar model only, got '
                             f'{scenario.plant.model!r} (run it with the per-run path)')
    return model


@functools.lru_cache(maxsize=32)
def reference_of(params: TrajectoryParams, start: tuple[float, ...], dt: float, steps: int) -> np.ndarray:
    """(steps + 1, 3, 2): the Trajectory's reference at t_k = k dt, as the runner asks it."""
    trajectory = Trajectory(params, start, ('x', 'z'))
    out = np.empty((steps + 1, 3, 2))
    for k in range(steps + 1):
        out[k] = trajectory(k * dt)
    out.setflags(write=False)
    return out


@functools.lru_cache(maxsize=32)
def ee_forces_of(impulses: tuple[Impulse, ...], dt: float, steps: int) -> np.ndarray:
    """(steps + 1, 2) [N]: the impulses' force at t_k = k dt, as PlantSimulation samples it (finished impulses
    retired: they would add exactly 0)."""
    axes = world_indices(('x', 'z'))
    out = np.zeros((steps + 1, 2))
    for impulse in impulses:
        first = max(0, math.floor(impulse.start / dt) - 1)
        last = min(steps, math.ceil((impulse.start + impulse.duration) / dt) + 1)
        for k in range(first, last + 1):
            t = k * dt
            out[k] = ee_force(tuple(i for i in impulses if not i.finished(t)), t, axes)
    out.setflags(write=False)
    return out


def wind_velocities(scenario: Scenario, axes: tuple[str, ...]) -> np.ndarray:
    """(steps + 1, 2) [m/s]: the wind realization of the run's seed at t_k = k dt."""
    dt, steps = scenario.dt, scenario.steps
    wind = make_wind(scenario.wind, scenario.seeds.wind, axes, dt)
    out = np.zeros((steps + 1, len(axes)))
    if isinstance(wind, SumOfSinesGust):
        if not wind.params.enabled:
            return out
        for first in range(0, steps + 1, WIND_CHUNK):
            t = np.arange(first, min(first + WIND_CHUNK, steps + 1)) * dt
            # SumOfSinesGust.velocity's expression, a step per row.
            out[first:first + len(t)] = wind.static + np.sum(
                wind.amplitudes * np.sin(wind.omega * t[:, None, None] + wind.phases), axis=2)
        return out
    for k in range(steps + 1):
        out[k] = wind.velocity(k * dt)
    return out


def prepare(scenario: Scenario, initial: InitialCondition | None = None) -> Realization:
    """The kernel's numbers for one run of `scenario` (refused unless plant.model is planar)."""
    plant = _refuse(scenario)
    if initial is None:
        initial = cached_initial_condition(scenario.plant, scenario.initial)
    dt, steps, seeds, n = scenario.dt, scenario.steps, scenario.seeds, scenario.plant.arm.n
    axes = plant.dimensions.task
    world = world_indices(axes)
    impulses = tuple(in_world(f'impulses[{i}]', impulse, world) for i, impulse in enumerate(scenario.impulses))
    for key in ('gyro_bias_walk', 'accel_bias_walk'):
        if getattr(scenario.noise, key):
            raise ParameterError(f'noise.{key}: the batched engine has no bias walks (run it with the per-run path)')
    sensor = BaseSensor(scenario.noise, seeds.noise, plant, dt)
    hover = make_hover(plant, scenario.pid, initial)
    if not isinstance(hover, PidHover):
        raise ParameterError(f'plant.model: the batched engine runs the PID hover only, got {type(hover).__name__}')
    controller = make_clik(scenario.clik, scenario.plant, scenario.model_error, seeds.model_error, initial.q, dt)
    code = ALGORITHMS.get(type(controller))
    if code is None:
        raise ParameterError(f'clik.algorithm: the batched engine has no kernel for {scenario.clik.algorithm!r}')
    believed, gravity, gains, options, clik_limits = controller.compiled_arguments()
    if len(Options(*options).task_rows) != len(axes):
        raise ParameterError('clik.task_axes: the batched engine tracks every task axis (run it with the per-run path)')
    limits = scenario.plant.joint_limits
    s_ex, s_ez = effective_areas(scenario.wind)
    return Realization(
        scenario, initial,
        (plant.chain.base, plant.chain.links, believed.base, believed.links, gravity.base, gravity.links),
        hover.constants(), code, np.array(gains, dtype=float), np.array(options[:2], dtype=np.int64),
        clik_limits, servo.limits_array(limits, n) if limits.any else None, bool(scenario.noise.enabled),
        sensor.sigma.copy(), sensor.presample(steps + 1) if scenario.noise.enabled else np.zeros((steps + 1, 6)),
        wind_velocities(scenario, axes), np.array([s_ex, s_ez, scenario.wind.air_factor]),
        ee_forces_of(impulses, dt, steps),
        reference_of(scenario.trajectory, tuple(scenario.initial.ee_start), dt, steps),
        np.array([impulse.start for impulse in impulses], dtype=float))
