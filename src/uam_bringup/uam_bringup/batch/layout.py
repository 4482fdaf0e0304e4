"""Where the batched kernel streams a run's figures (uam_bringup.batch.kernel): the slots of its
output arrays, named once here and read by uam_bringup.batch.scores.

Per run (the leading axis of every array), memory O(1) in the steps:

- `phases` (runs, 3 + impulses, PHASE_SLOTS): per phase of the score (uam_bringup.analysis.score:
  whole, path [0, T_path), hold [T_path, end], impulse_i [start_i, end]) the count, sum, sum of
  squares, max, min and count under the threshold of the error e [m], and Welford's mean and M2
  (the standard deviation without cancellation).
- `responses` (runs, impulses, RESPONSE_SLOTS): after each impulse (t >= start - 1e-12, metrics.
  impulse_response) the peak error [m], its step, and the last step with e >= the settling band.
- `base` (runs, BASE_SLOTS): the largest |x|, |z| [m], |pitch| [rad], the first and last x [m], the
  largest |cog_x - x| [m].
- `effort` (runs, EFFORTS, EFFORT_SLOTS): per actuation coordinate (u1 [N], u2 [N m]) and joint rate
  [rad/s], acceleration [rad/s^2], torque [N m]: the peak |value|, the sum of squares, the count.
- `counts` (runs, COUNT_SLOTS): the end (step, ExitStatus code), singular steps, the first singular
  step, the singular stretches; `limits` (runs, 2, 4, 2): servo / CLIK, per limit kind of
  uam_sim.models.servo.LIMIT_BITS, (steps it acted on any joint, first step); `events` (runs,
  MAX_EVENTS, 2): the first singular stretches (first step, length).
"""

from __future__ import annotations

from uam_sim.termination import ExitStatus

# phases
WHOLE, PATH, HOLD, FIRST_IMPULSE = 0, 1, 2, 3
P_N, P_SUM, P_SUMSQ, P_MAX, P_MIN, P_UNDER, P_MEAN, P_M2 = range(8)
PHASE_SLOTS = 8

# responses
R_PEAK, R_PEAK_STEP, R_LAST_OUTSIDE = range(3)
RESPONSE_SLOTS = 3

# base
B_MAX_X, B_MAX_Z, B_MAX_PITCH, B_FIRST_X, B_LAST_X, B_COG = range(6)
BASE_SLOTS = 6

# effort: u1, u2, then the joints' rate, acceleration and torque
E_U1, E_U2, E_RATE, E_ACCELERATION, E_TORQUE = range(5)
EFFORTS = 5
E_PEAK, E_SUMSQ, E_COUNT = range(3)
EFFORT_SLOTS = 3

# counts
C_END_STEP, C_END_CODE, C_SINGULAR_STEPS, C_FIRST_SINGULAR, C_EVENTS = range(5)
COUNT_SLOTS = 5
SERVO, CLIK = 0, 1
L_STEPS, L_FIRST = 0, 1
MAX_EVENTS = 64     # singular stretches kept per run (the rest counted)

# The kernel's end codes: 0 while a run goes on, else the index of its ExitStatus here.
END_STATUSES = (None, ExitStatus.COMPLETED, ExitStatus.DIVERGED, ExitStatus.SINGULAR)
COMPLETED, DIVERGED, SINGULAR = 1, 2, 3

# Per-step traces, when asked: the columns of a step's row.
def trace_width(n: int) -> int:
    """Columns of a trace row for n joints: base pose (3), q (n), dq (n), ee_position (2), e (1)."""
    return 3 + 2 * n + 3
