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
def _score_step(k, dt, t_path, threshold, band, impulse_starts, desired, ee, pose, cog, actuation, dq, ddq, tau,
                saturation, clik_bits, singular, singular_before, phases, responses, base, effort, counts, limits,
                events):
    """State k's part of every streamed figure (layout; uam_bringup.analysis.score: the phases, the impulse
    responses, base excursion, effort, limits, singular stretches); returns its error e [m]."""
    t = k * dt
    dx, dz = desired[0] - ee[0], desired[1] - ee[1]
    e = math.sqrt(dx * dx + dz * dz)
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
    return e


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


@jit
def simulate(true_base, true_links, model_base, model_links, gravity_base, gravity_links, pose0, q0, hover, pid,
             algorithm, gains_row, options_row, clik_limits, clik_limited, plant_limits, plant_limited,
             torque_limited, noise_on, sigma, draws, wind_velocity, areas, ee_forces, reference, steps, dt, t_path,
             threshold, band, impulse_starts, trace_every, phases, responses, base, effort, counts, limits, events,
             final, trace, error_trace, traced):
    """One realization from its start until it ends (uam_sim.termination), the streamed figures and
    the final state into the output rows (layout); per-step rows into `trace` when `traced`, and e [m]
    every `trace_every` steps into `error_trace`. Units SI; the arrays as uam_bringup.batch.inputs
    builds them."""
    n = q0.shape[0]
    plant = PlanarChain(true_base, true_links)
    model = PlanarChain(model_base, model_links)
    gravity = PlanarChain(gravity_base, gravity_links)
    gains = (gains_row[0], gains_row[1], gains_row[2], gains_row[3], gains_row[4], gains_row[5])
    options = (options_row[0] != 0, options_row[1], np.arange(TASK_AXES))   # every task row (inputs.prepare)
    s_ex, s_ez, air_factor = areas[0], areas[1], areas[2]
    tau_max = np.ascontiguousarray(plant_limits[:, 4])

    pose, twist, q, dq = pose0.copy(), np.zeros(3), q0.copy(), np.zeros(n)
    last_actuation, last_ddq = hover.copy(), np.zeros(n)
    last_wind_x = last_wind_z = last_ee_x = last_ee_z = 0.0
    saturation = np.zeros(n, np.uint8)
    integral_z = integral_pitch = 0.0
    clik_q, clik_dq = q0.copy(), np.zeros(n)
    memory = (np.zeros(3), np.zeros(3), np.zeros(3), False)
    _start_figures(phases, responses, base, effort, counts, pose0)
    singular_before = False
    end = 0
    k = 0
    while True:
        # plant: state k and its observation under the inputs of step k-1
        _, tau, ee, _, cog, _ = planar.observe(true_base, true_links, pose, q, twist, dq, last_actuation[0],
                                               last_actuation[1], last_ddq, last_wind_x, last_wind_z, last_ee_x,
                                               last_ee_z)
        # sensor
        measured = _measure(plant, noise_on, sigma, draws[k], pose, twist)
        # PID, from the true state
        u1, u2, integral_z, integral_pitch = pid_command(pid, integral_z, integral_pitch, pose[0], pose[1],
                                                         pose[2], twist[0], twist[1], twist[2], dt)
        actuation = np.array([u1, u2])
        # CLIK
        desired = (reference[k, 0].copy(), reference[k, 1].copy(), reference[k, 2].copy())
        out = _clik_step(algorithm, model, gravity, measured, actuation, desired, clik_q, clik_dq, memory, gains,
                         options, dt)
        new_q, new_dq, ddq, singular, memory = out[0], out[1], out[2], out[7], out[8]
        clik_q, clik_dq, ddq, clik_bits = _clamp(clik_limited, clik_limits, clik_q, clik_dq, new_q, new_dq, ddq, dt)

        # score: the step's figures
        e = _score_step(k, dt, t_path, threshold, band, impulse_starts, reference[k, 0], ee, pose, cog, actuation, dq,
                        last_ddq, tau, saturation, clik_bits, singular, singular_before, phases, responses, base,
                        effort, counts, limits, events)
        singular_before = singular
        if traced:
            _trace_row(trace[k], pose, q, dq, ee, e)
        if k % trace_every == 0:
            error_trace[k // trace_every] = e
        if end != 0:
            break

        # plant: the commands of step k over [t_k, t_k+1)
        wind_x, wind_z = plane_force(s_ex, s_ez, air_factor, wind_velocity[k, 0], wind_velocity[k, 1])
        ee_x, ee_z = ee_forces[k, 0], ee_forces[k, 1]
        applied, saturation = _servo(plant_limited, torque_limited, plant_limits, tau_max, true_base, true_links, pose,
                                     q, twist, dq, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z, dt, saturation)
        y = planar.rk4_step(true_base, true_links, pose, q, twist, dq, u1, u2, applied, wind_x, wind_z, ee_x, ee_z,
                            dt)
        pose, q, twist, dq = y[:3].copy(), y[3:3 + n].copy(), y[3 + n:6 + n].copy(), y[6 + n:].copy()
        last_actuation, last_ddq = actuation, applied
        last_wind_x, last_wind_z, last_ee_x, last_ee_z = wind_x, wind_z, ee_x, ee_z
        k += 1
        end = _end_code(pose, twist, q, dq, actuation, applied, k, steps)

    counts[slot.C_END_STEP], counts[slot.C_END_CODE] = k, end
    final[:3], final[3:6], final[6:6 + n], final[6 + n:6 + 2 * n] = pose, twist, q, dq
    final[6 + 2 * n:8 + 2 * n], final[8 + 2 * n:8 + 3 * n] = last_actuation, last_ddq


@numba.njit(cache=True, parallel=True)
def run_batch(true_base, true_links, model_base, model_links, gravity_base, gravity_links, pose0, q0, hover, pid,
              algorithm, gains, options, clik_limits, clik_limited, plant_limits, plant_limited, torque_limited,
              noise_on, sigma, draws, wind_velocity, areas, ee_forces, ee_index, references, reference_index, steps,
              dt, t_path, threshold, band, impulse_starts, impulse_count, trace_every, phases, responses, base, effort,
              counts, limits, events, final, trace, error_trace, traced):
    """`simulate` for every realization r of the batch (the leading axis of each array), in parallel over r
    (numba's threads: numba.set_num_threads). Realization r reads the shared signals ee_forces[ee_index[r]]
    and references[reference_index[r]], and its first impulse_count[r] impulses."""
    for r in numba.prange(pose0.shape[0]):
        m = impulse_count[r]
        simulate(true_base[r], true_links[r], model_base[r], model_links[r], gravity_base[r], gravity_links[r],
                 pose0[r], q0[r], hover[r], pid[r], algorithm[r], gains[r], options[r], clik_limits[r],
                 clik_limited[r], plant_limits[r], plant_limited[r], torque_limited[r], noise_on[r], sigma[r],
                 draws[r], wind_velocity[r], areas[r], ee_forces[ee_index[r]], references[reference_index[r]],
                 steps[r], dt[r], t_path[r], threshold[r], band[r], impulse_starts[r, :m], trace_every[r],
                 phases[r, :3 + m], responses[r, :m], base[r], effort[r], counts[r], limits[r], events[r], final[r],
                 trace[r], error_trace[r], traced)
