"""The batched lock-step, compiled: one realization's whole run in one numba loop (`simulate`), and a
batch of them in parallel over realizations (`run_batch`, numba prange). No Python per step.

Step k, exactly as the per-node runner (uam_bringup.running.runner) and the plant's simulation
(uam_sim.simulation.PlantSimulation) order it, with the same compiled kernels:

    plant   observation of state k under the inputs of step k-1       planar kernels.observe
    sensor  measured = displaced(pose, sigma * draw_k), twist + ...   uam_sim.models.compiled.displaced
    PID     (U1, U2) from the true state k (Eq 2)                      uam_sim.control.pid_hover.pid_command
    CLIK    its step kernel (Eqs 10, 20 or 21-28), then the clamp to    uam_clik.kernels.*_step,
            the joint limits it knows                                  servo._kinematic, servo.held_motion
    score   e_k = ||x_e,des(t_k) - x_e(t_k)|| into the streamed figures (uam_bringup.batch.layout)
    plant   the servo (rules 1-4), RK4 over [t_k, t_k+1) with the      servo._kinematic, kernels.torque_map,
            wind force (Eq 35) and the impulses' force of step k       servo._torque, kernels.rk4_step,
                                                                       uam_sim.disturbances.wind.plane_force
    end     the check of uam_sim.termination.end_of_step on state k+1

The signals that depend on a realization's seeds only, not on its state, are computed in Python
before the loop with the very code the per-node runner uses (uam_bringup.batch.inputs): the
sensor's standard normal draws (BaseSensor.presample), the wind velocity (the gust's numpy
expression for every step at once), the impulses' force and the reference trajectory.

Why the numbers are those of the per-node runner bit for bit: the same compiled functions on the
same inputs in the same order, with no fast-math (numba reorders no floating-point operation), and
the Python arithmetic between them (the PID, the wind force, the CLIK's clamp) moved into compiled
functions that the per-node path calls too. The one check written twice is the end of a run
(`_end_code`, below): the engine rebuilds the RunEnd with uam_sim.termination.end_of_step from the
final state and refuses a disagreement (uam_bringup.batch.engine).
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numba
import numpy as np

from uam_bringup.batch import layout as slot
from uam_clik import kernels as clik
from uam_sim.control.pid_hover import pid_command
from uam_sim.disturbances.wind import plane_force
from uam_sim.models import compiled as model_interface, servo
from uam_sim.models.planar import kernels as planar
from uam_sim.models.planar.newton_euler import PlanarChain
from uam_sim.termination import DIVERGENCE_LIMIT

TASK_AXES = 2   # the planar model's task rows (x, z), every one tracked: the CLIK's Options.task_rows

jit = numba.njit(cache=True)

def set_threads(threads: int) -> None:
    """numba's threads for `run_batch` from now on (at most numba.config.NUMBA_NUM_THREADS). Here, so that the
    modules around the kernel need not import numba (tools/env.sh keys numba's cache on the files that do)."""
    numba.set_num_threads(threads)


# clik.algorithm's kernels by code (uam_bringup.batch.inputs.ALGORITHMS gives the code of a controller class).
VELOCITY, ACCELERATION, FIXED_BASE, FROZEN = range(4)


@jit
def _max(current, value):
    """max as numpy's reduction takes it: a NaN, once seen, stays."""
    return value if (value != value or value > current) else current


@jit
def _min(current, value):
    return value if (value != value or value < current) else current


@jit
def _add_error(phase, e, threshold):
    """One sample e [m] into a phase's slots (layout.P_*)."""
    phase[slot.P_N] += 1.0
    phase[slot.P_SUM] += e
    phase[slot.P_SUMSQ] += e * e
    phase[slot.P_MAX] = _max(phase[slot.P_MAX], e)
    phase[slot.P_MIN] = _min(phase[slot.P_MIN], e)
    if e < threshold:
        phase[slot.P_UNDER] += 1.0
    delta = e - phase[slot.P_MEAN]
    phase[slot.P_MEAN] += delta / phase[slot.P_N]
    phase[slot.P_M2] += delta * (e - phase[slot.P_MEAN])


@jit
def _add_effort(effort, values):
    for value in values:
        effort[slot.E_PEAK] = _max(effort[slot.E_PEAK], abs(value))
        effort[slot.E_SUMSQ] += value * value
        effort[slot.E_COUNT] += 1.0


@jit
def _add_limits(limits, bits, k):
    """The servo bits of one step (servo.LIMIT_BITS order: position, velocity, acceleration, torque)."""
    for kind in range(4):
        acted = False
        for bit in bits:
            if bit & (1 << kind):
                acted = True
        if acted:
            if limits[kind, slot.L_STEPS] == 0:
                limits[kind, slot.L_FIRST] = k
            limits[kind, slot.L_STEPS] += 1


@jit
def _sum(values):
    """Python's sum(values.tolist()) in CPython 3.11: left to right from 0."""
    total = 0.0
    for value in values:
        total += value
    return total


@jit
def _end_code(pose, twist, q, dq, actuation, ddq, step, steps):
    """uam_sim.termination.end_of_step for the planar state (layout.END_STATUSES codes; 0: the run goes on):
    the commands' sum not finite, then the state's, then the base beyond DIVERGENCE_LIMIT [m], then the last step."""
    if not math.isfinite(0.0 + _sum(actuation) + _sum(ddq)):
        return slot.SINGULAR
    if not math.isfinite(0.0 + _sum(pose) + _sum(twist) + _sum(q) + _sum(dq)):
        return slot.DIVERGED
    if math.hypot(pose[0], pose[1]) > DIVERGENCE_LIMIT:
        return slot.DIVERGED
    if step >= steps:
        return slot.COMPLETED
    return 0


@jit
def _clik_step(code, model, gravity, measured, actuation, reference, q, dq, memory, gains, options, dt):
    if code == VELOCITY:
        return clik.velocity_step(model, gravity, measured, actuation, reference, q, dq, memory, gains, options, dt)
    if code == ACCELERATION:
        return clik.acceleration_step(model, gravity, measured, actuation, reference, q, dq, memory, gains, options,
                                      dt)
    if code == FIXED_BASE:
        return clik.fixed_base_step(model, gravity, measured, actuation, reference, q, dq, memory, gains, options, dt)
    return clik.frozen_step(model, gravity, measured, actuation, reference, q, dq, memory, gains, options, dt)


@jit
def _start_figures(phases, responses, base, effort, counts, pose0):
    """The streamed figures before the first step: extrema at -inf / inf, no peak, no singular step yet."""
    for p in range(phases.shape[0]):
        phases[p, slot.P_MAX], phases[p, slot.P_MIN] = -np.inf, np.inf
    for i in range(responses.shape[0]):
        responses[i, slot.R_PEAK], responses[i, slot.R_PEAK_STEP], responses[i, slot.R_LAST_OUTSIDE] = -np.inf, -1, -1
    base[slot.B_FIRST_X] = pose0[0]
    for e_slot in range(effort.shape[0]):
        effort[e_slot, slot.E_PEAK] = -np.inf
    counts[slot.C_FIRST_SINGULAR] = -1


@jit
def _score_step(k, dt, t_path, threshold, band, impulse_starts, e, pose, cog, actuation, dq, ddq, tau,
                saturation, clik_bits, singular, singular_before, phases, responses, base, effort, counts, limits,
                events):
    """State k's part of every streamed figure (layout; uam_bringup.analysis.score: the phases, the impulse
    responses, base excursion, effort, limits, singular stretches), its error e [m] given (`sense`)."""
    t = k * dt
    _add_error(phases[slot.WHOLE], e, threshold)
    _add_error(phases[slot.PATH if t < t_path else slot.HOLD], e, threshold)
    for i in range(impulse_starts.shape[0]):
        start = impulse_starts[i]
        if t >= start:
            _add_error(phases[slot.FIRST_IMPULSE + i], e, threshold)
        if t >= start - 1e-12:
            if e > responses[i, slot.R_PEAK] or responses[i, slot.R_PEAK_STEP] < 0:
                responses[i, slot.R_PEAK], responses[i, slot.R_PEAK_STEP] = e, k
            if e >= band:
                responses[i, slot.R_LAST_OUTSIDE] = k
    base[slot.B_MAX_X] = _max(base[slot.B_MAX_X], abs(pose[0]))
    base[slot.B_MAX_Z] = _max(base[slot.B_MAX_Z], abs(pose[1]))
    base[slot.B_MAX_PITCH] = _max(base[slot.B_MAX_PITCH], abs(pose[2]))
    base[slot.B_LAST_X] = pose[0]
    base[slot.B_COG] = _max(base[slot.B_COG], abs(cog[0] - pose[0]))
    _add_effort(effort[slot.E_U1], actuation[:1])
    _add_effort(effort[slot.E_U2], actuation[1:])
    _add_effort(effort[slot.E_RATE], dq)
    _add_effort(effort[slot.E_ACCELERATION], ddq)
    _add_effort(effort[slot.E_TORQUE], tau)
    _add_limits(limits[slot.SERVO], saturation, k)
    _add_limits(limits[slot.CLIK], clik_bits, k)
    if singular:
        _add_singular(k, singular_before, counts, events)


@jit
def _add_singular(k, singular_before, counts, events):
    """A singular step: the count, the first, and the stretch it opens or extends (score.singular_events)."""
    if counts[slot.C_FIRST_SINGULAR] < 0:
        counts[slot.C_FIRST_SINGULAR] = k
    counts[slot.C_SINGULAR_STEPS] += 1
    if not singular_before:
        if counts[slot.C_EVENTS] < events.shape[0]:
            events[counts[slot.C_EVENTS], 0] = k
        counts[slot.C_EVENTS] += 1
    if counts[slot.C_EVENTS] <= events.shape[0]:
        events[counts[slot.C_EVENTS] - 1, 1] += 1


@jit
def _trace_row(row, pose, q, dq, ee, e):
    """A step's trace row (layout.trace_width): base pose, q, dq, ee_position, e."""
    n = q.shape[0]
    row[:3] = pose
    row[3:3 + n] = q
    row[3 + n:3 + 2 * n] = dq
    row[3 + 2 * n:5 + 2 * n] = ee
    row[5 + 2 * n] = e


@jit
def _measure(plant, noise_on, sigma, draw, pose, twist):
    """The sensor (uam_sim.sensors.noise.BaseSensor.measure): the pose displaced by sigma * draw, the twist plus it."""
    if noise_on:
        noise = sigma * draw
        return model_interface.displaced(plant, pose, noise[:3]), twist + noise[3:]
    return pose.copy(), twist.copy()


@jit
def _clamp(clik_limited, clik_limits, q, dq, new_q, new_dq, ddq, dt):
    """ClikController.step's clamp to the joint limits it knows (servo rules 1-3 with braking): (q, dq, ddq, bits)."""
    bits = np.zeros(q.shape[0], np.uint8)
    if clik_limited:
        limited, bits = servo._kinematic(clik_limits, q, dq, ddq, dt, True)
        if bits.any():
            new_q, new_dq = servo.held_motion(q, dq, limited, dt)
            return new_q, new_dq, limited, bits
    return new_q, new_dq, ddq, bits


@jit
def _servo(plant_limited, torque_limited, plant_limits, tau_max, true_base, true_links, pose, q, twist, dq, u1, u2,
           ddq, wind_x, wind_z, ee_x, ee_z, dt, saturation):
    """uam_sim.models.servo.apply: (the joint accelerations the plant applies, the bits of the rules that acted);
    `saturation` (the last step's bits) kept without limits."""
    if not plant_limited:
        return ddq, saturation
    applied, bits = servo._kinematic(plant_limits, q, dq, ddq, dt, False)
    if torque_limited:
        a, b = planar.torque_map(true_base, true_links, pose, q, twist, dq, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z)
        applied, torque_bits = servo._torque(a, b, applied, tau_max)
        bits |= torque_bits
    return applied, bits


class Live(NamedTuple):
    """One realization's state between compiled steps (each field an array; a batch's with a leading
    realization axis): the plant, the PID's integrals, the CLIK's joints and memory, and what `_sense`
    gave of state k for `_act` (the CLIK's step solved, not yet committed). Units SI."""

    pose: np.ndarray            # (3,) base pose of state k
    twist: np.ndarray           # (3,)
    q: np.ndarray               # (n,)
    dq: np.ndarray              # (n,)
    last_actuation: np.ndarray  # (2,) the inputs of step k-1 (hover before the first)
    last_ddq: np.ndarray        # (n,)
    last_forces: np.ndarray     # (4,) wind x, z and end-effector x, z force of step k-1 [N]
    integrals: np.ndarray       # (2,) the PID's z and pitch integrals
    clik_q: np.ndarray          # (n,) the CLIK's own joints
    clik_dq: np.ndarray         # (n,)
    memory: np.ndarray          # (3, 3) its Memory: h, wrench, twist
    saturation: np.ndarray      # (n,) uint8: the servo's bits of step k-1
    counters: np.ndarray        # (COUNTERS,) int64: LIVE_* below
    measured: np.ndarray        # (6,) the sensor's pose and twist of state k
    tau: np.ndarray             # (n,) the observation's joint torques
    ee: np.ndarray              # (2,) the true end-effector position
    cog: np.ndarray             # (2,)
    actuation: np.ndarray       # (2,) the PID's command of step k
    solved: np.ndarray          # (3, n) the CLIK's q, dq, ddq of step k
    error: np.ndarray           # (2,) its estimate of x_e,des - x_e
    solved_memory: np.ndarray   # (3, 3)
    e: np.ndarray               # (1,) the scored error of state k [m]


# Live.counters: the step k, its end code (layout), the step k-1's singular flag, the Memory's `valid`, the
# solved step's singular flag and its memory's `valid`, and whether state k has been answered (the run over).
LIVE_K, LIVE_END, LIVE_SINGULAR_BEFORE, LIVE_VALID, LIVE_SINGULAR, LIVE_SOLVED_VALID, LIVE_FINISHED = range(7)
COUNTERS = 7
# What `_act` does with a residual (uam_gym's action modes): none, added to the rate or to the acceleration
# command (uam_clik.kernels.with_residual), or an acceleration in place of the CLIK's.
NO_RESIDUAL, RATE_RESIDUAL, ACCELERATION_RESIDUAL, JOINT_COMMAND = range(4)


# A realization's scalar field of Constants or Figures; in a batch's tuple, an array of them over realizations.
PerRealization = Any


class Constants(NamedTuple):
    """A realization's numbers as uam_bringup.batch.inputs prepares them (a batch's: each field stacked)."""

    true_base: np.ndarray
    true_links: np.ndarray
    model_base: np.ndarray
    model_links: np.ndarray
    gravity_base: np.ndarray
    gravity_links: np.ndarray
    pid: np.ndarray
    algorithm: PerRealization
    gains_row: np.ndarray
    options_row: np.ndarray
    clik_limits: np.ndarray
    clik_limited: PerRealization
    plant_limits: np.ndarray
    plant_limited: PerRealization
    torque_limited: PerRealization
    noise_on: PerRealization
    sigma: np.ndarray
    draws: np.ndarray
    wind_velocity: np.ndarray
    areas: np.ndarray
    ee_forces: np.ndarray
    reference: np.ndarray
    steps: PerRealization
    dt: PerRealization


class Figures(NamedTuple):
    """A realization's streamed figures and traces (layout), and what they need of the scenario (a batch's:
    each field stacked, `traced` one for all)."""

    t_path: PerRealization
    threshold: PerRealization
    band: PerRealization
    impulse_starts: np.ndarray
    trace_every: PerRealization
    phases: np.ndarray
    responses: np.ndarray
    base: np.ndarray
    effort: np.ndarray
    counts: np.ndarray
    limits: np.ndarray
    events: np.ndarray
    final: np.ndarray
    trace: np.ndarray
    error_trace: np.ndarray
    traced: PerRealization


@jit
def _chains(c):
    return (PlanarChain(c.true_base, c.true_links), PlanarChain(c.model_base, c.model_links),
            PlanarChain(c.gravity_base, c.gravity_links))


@jit
def start(live, c, pose0, q0, hover, f):
    """State 0 at rest at (pose0, q0) under `hover`, the figures before the first step (`_start_figures`)."""
    live.pose[:], live.twist[:], live.q[:], live.dq[:] = pose0, 0.0, q0, 0.0
    live.last_actuation[:], live.last_ddq[:], live.last_forces[:], live.integrals[:] = hover, 0.0, 0.0, 0.0
    live.clik_q[:], live.clik_dq[:], live.memory[:], live.saturation[:], live.counters[:] = q0, 0.0, 0.0, 0, 0
    _start_figures(f.phases, f.responses, f.base, f.effort, f.counts, pose0)


@jit
def sense(live, c):
    """Step k up to the CLIK's solve (the runner's Lockstep.sense): the plant's observation of state k under
    the inputs of step k-1, the sensor, the PID from the true state, the reference, the CLIK's kernel step."""
    plant, model, gravity = _chains(c)
    k = live.counters[LIVE_K]
    pose, twist, q, dq, dt = live.pose, live.twist, live.q, live.dq, c.dt
    forces = live.last_forces
    _, tau, ee, _, cog, _ = planar.observe(c.true_base, c.true_links, pose, q, twist, dq, live.last_actuation[0],
                                           live.last_actuation[1], live.last_ddq, forces[0], forces[1], forces[2],
                                           forces[3])
    measured = _measure(plant, c.noise_on, c.sigma, c.draws[k], pose, twist)
    u1, u2, live.integrals[0], live.integrals[1] = pid_command(c.pid, live.integrals[0], live.integrals[1], pose[0],
                                                               pose[1], pose[2], twist[0], twist[1], twist[2], dt)
    g = c.gains_row
    gains = (g[0], g[1], g[2], g[3], g[4], g[5])
    # Every task row (inputs.prepare); the limits the CLIK respects (engine's no_limits: none).
    options = (c.options_row[0] != 0, c.options_row[1], np.arange(TASK_AXES), c.clik_limits)
    desired = (c.reference[k, 0].copy(), c.reference[k, 1].copy(), c.reference[k, 2].copy())
    memory = (live.memory[0].copy(), live.memory[1].copy(), live.memory[2].copy(), live.counters[LIVE_VALID] != 0)
    out = _clik_step(c.algorithm, model, gravity, measured, np.array([u1, u2]), desired, live.clik_q, live.clik_dq,
                     memory, gains, options, dt)
    live.measured[:3], live.measured[3:] = measured[0], measured[1]
    live.tau[:], live.ee[:], live.cog[:], live.actuation[0], live.actuation[1] = tau, ee, cog, u1, u2
    live.solved[0], live.solved[1], live.solved[2], live.error[:] = out[0], out[1], out[2], out[3]
    solved_memory = out[8]
    live.solved_memory[0], live.solved_memory[1], live.solved_memory[2] = solved_memory[0], solved_memory[1], \
        solved_memory[2]
    live.counters[LIVE_SINGULAR], live.counters[LIVE_SOLVED_VALID] = out[7], solved_memory[3]
    reference = c.reference[k, 0]
    dx, dz = reference[0] - ee[0], reference[1] - ee[1]
    live.e[0] = math.sqrt(dx * dx + dz * dz)


@jit
def act(live, c, f, residual, mode):
    """The rest of step k (the runner's Lockstep.act): the CLIK's command committed (with `residual` as
    `mode` says: NO_RESIDUAL, ...) and clamped to the limits it knows, state k scored, then the plant
    integrated to k+1 (the servo, RK4 with the wind and impulse forces of step k) and the end checked,
    unless state k ends the run (then LIVE_FINISHED, and the final state into f.final)."""
    k, dt, n = live.counters[LIVE_K], c.dt, live.q.shape[0]
    pose, twist, q, dq = live.pose, live.twist, live.q, live.dq
    new_q, new_dq, ddq = live.solved[0].copy(), live.solved[1].copy(), live.solved[2].copy()
    if mode == JOINT_COMMAND:
        new_q, new_dq, ddq = clik.with_residual(live.clik_q, live.clik_dq, new_dq, ddq, residual - ddq, False, dt)
    elif mode != NO_RESIDUAL:
        new_q, new_dq, ddq = clik.with_residual(live.clik_q, live.clik_dq, new_dq, ddq, residual,
                                                mode == RATE_RESIDUAL, dt)
    clik_q, clik_dq, ddq, clik_bits = _clamp(c.clik_limited, c.clik_limits, live.clik_q, live.clik_dq, new_q, new_dq,
                                             ddq, dt)
    live.clik_q[:], live.clik_dq[:], live.memory[:] = clik_q, clik_dq, live.solved_memory
    live.counters[LIVE_VALID] = live.counters[LIVE_SOLVED_VALID]
    singular = live.counters[LIVE_SINGULAR] != 0
    actuation = live.actuation.copy()
    e = live.e[0]
    _score_step(k, dt, f.t_path, f.threshold, f.band, f.impulse_starts, e, pose, live.cog, actuation, dq,
                live.last_ddq, live.tau, live.saturation, clik_bits, singular, live.counters[LIVE_SINGULAR_BEFORE] != 0,
                f.phases, f.responses, f.base, f.effort, f.counts, f.limits, f.events)
    live.counters[LIVE_SINGULAR_BEFORE] = singular
    if f.traced:
        _trace_row(f.trace[k], pose, q, dq, live.ee, e)
    if k % f.trace_every == 0:
        f.error_trace[k // f.trace_every] = e
    if live.counters[LIVE_END] != 0:
        live.counters[LIVE_FINISHED] = 1
        f.counts[slot.C_END_STEP], f.counts[slot.C_END_CODE] = k, live.counters[LIVE_END]
        f.final[:3], f.final[3:6], f.final[6:6 + n], f.final[6 + n:6 + 2 * n] = pose, twist, q, dq
        f.final[6 + 2 * n:8 + 2 * n], f.final[8 + 2 * n:8 + 3 * n] = live.last_actuation, live.last_ddq
        return

    # plant: the commands of step k over [t_k, t_k+1)
    s_ex, s_ez, air_factor = c.areas[0], c.areas[1], c.areas[2]
    wind_x, wind_z = plane_force(s_ex, s_ez, air_factor, c.wind_velocity[k, 0], c.wind_velocity[k, 1])
    ee_x, ee_z = c.ee_forces[k, 0], c.ee_forces[k, 1]
    u1, u2 = actuation[0], actuation[1]
    tau_max = np.ascontiguousarray(c.plant_limits[:, 4])
    applied, saturation = _servo(c.plant_limited, c.torque_limited, c.plant_limits, tau_max, c.true_base,
                                 c.true_links, pose, q, twist, dq, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z, dt,
                                 live.saturation)
    y = planar.rk4_step(c.true_base, c.true_links, pose, q, twist, dq, u1, u2, applied, wind_x, wind_z, ee_x, ee_z,
                        dt)
    live.saturation[:] = saturation
    pose[:], q[:], twist[:], dq[:] = y[:3], y[3:3 + n], y[3 + n:6 + n], y[6 + n:]
    live.last_actuation[:], live.last_ddq[:] = actuation, applied
    live.last_forces[0], live.last_forces[1], live.last_forces[2], live.last_forces[3] = wind_x, wind_z, ee_x, ee_z
    live.counters[LIVE_K] = k + 1
    live.counters[LIVE_END] = _end_code(pose, twist, q, dq, actuation, applied, k + 1, c.steps)


@jit
def simulate(live, c, pose0, q0, hover, f):
    """One realization from its start until it ends (uam_sim.termination): `sense` and `act` in turn, as
    run_scenario drives the runner's Lockstep; the streamed figures and the final state into `f` (layout)."""
    start(live, c, pose0, q0, hover, f)
    no_residual = np.zeros(q0.shape[0])
    while True:
        sense(live, c)
        act(live, c, f, no_residual, NO_RESIDUAL)
        if live.counters[LIVE_FINISHED]:
            break


@jit
def advance(live, c, f, residual, mode, substeps):
    """`substeps` steps of a started realization with `residual` held (`act`), each followed by `sense` of the
    state it reached (a Gymnasium env step, uam_gym.vector); returns -dt times the sum of the errors e [m] of
    the states reached, as UamEnv's reward. The state that ends the run is answered at once (its command
    never applied), so the run is then finished."""
    reward = 0.0
    no_residual = np.zeros_like(residual)
    for _ in range(substeps):
        act(live, c, f, residual, mode)
        sense(live, c)
        reward -= c.dt * live.e[0]
        if live.counters[LIVE_END] != 0:
            act(live, c, f, no_residual, NO_RESIDUAL)
            break
    return reward


@jit
def _rows(live, c, f, r, ee_index, reference_index, impulse_count):
    """Realization r's Live, Constants and Figures (views) of a batch's (each field with a leading
    realization axis; the shared signals c.ee_forces[ee_index[r]], c.reference[reference_index[r]], its first
    impulse_count[r] impulses)."""
    m = impulse_count[r]
    return (Live(live.pose[r], live.twist[r], live.q[r], live.dq[r], live.last_actuation[r], live.last_ddq[r],
                 live.last_forces[r], live.integrals[r], live.clik_q[r], live.clik_dq[r], live.memory[r],
                 live.saturation[r], live.counters[r], live.measured[r], live.tau[r], live.ee[r], live.cog[r],
                 live.actuation[r], live.solved[r], live.error[r], live.solved_memory[r], live.e[r]),
            Constants(c.true_base[r], c.true_links[r], c.model_base[r], c.model_links[r], c.gravity_base[r],
                      c.gravity_links[r], c.pid[r], c.algorithm[r], c.gains_row[r], c.options_row[r],
                      c.clik_limits[r], c.clik_limited[r], c.plant_limits[r], c.plant_limited[r], c.torque_limited[r],
                      c.noise_on[r], c.sigma[r], c.draws[r], c.wind_velocity[r], c.areas[r],
                      c.ee_forces[ee_index[r]], c.reference[reference_index[r]], c.steps[r], c.dt[r]),
            Figures(f.t_path[r], f.threshold[r], f.band[r], f.impulse_starts[r, :m], f.trace_every[r],
                    f.phases[r, :3 + m], f.responses[r, :m], f.base[r], f.effort[r], f.counts[r], f.limits[r],
                    f.events[r], f.final[r], f.trace[r], f.error_trace[r], f.traced))


@numba.njit(cache=True, parallel=True)
def run_batch(live, c, f, ee_index, reference_index, impulse_count, pose0, q0, hover):
    """`simulate` for every realization r of the batch (`_rows`), in parallel over r (numba's threads:
    numba.set_num_threads), from (pose0[r], q0[r]) under hover[r]."""
    for r in numba.prange(pose0.shape[0]):
        live_r, c_r, f_r = _rows(live, c, f, r, ee_index, reference_index, impulse_count)
        simulate(live_r, c_r, pose0[r], q0[r], hover[r], f_r)


@numba.njit(cache=True, parallel=True)
def start_batch(live, c, f, ee_index, reference_index, impulse_count, pose0, q0, hover, which):
    """`start` and the first `sense` of each realization r with which[r] (a reset), in parallel."""
    for r in numba.prange(pose0.shape[0]):
        if which[r]:
            live_r, c_r, f_r = _rows(live, c, f, r, ee_index, reference_index, impulse_count)
            start(live_r, c_r, pose0[r], q0[r], hover[r], f_r)
            sense(live_r, c_r)


@numba.njit(cache=True, parallel=True)
def advance_batch(live, c, f, ee_index, reference_index, impulse_count, residual, mode, substeps, which, rewards):
    """`advance` of each realization r with which[r] by `substeps` steps with residual[r], in parallel; its
    reward into rewards[r]."""
    for r in numba.prange(residual.shape[0]):
        if which[r]:
            live_r, c_r, f_r = _rows(live, c, f, r, ee_index, reference_index, impulse_count)
            rewards[r] = advance(live_r, c_r, f_r, residual[r], mode, substeps)
