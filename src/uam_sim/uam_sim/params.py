"""Parameters of the plant and its disturbances as frozen dataclasses.

Defaults are the paper's Tables 2-5 (see docs/model.md). Every dataclass checks
itself on construction; `from_mapping` builds one from a YAML mapping and
rejects unknown keys, so a typo in a config file is an error that names the key
instead of a silently ignored setting.
"""

from __future__ import annotations

import dataclasses
import math
import reprlib
import typing
from collections.abc import Mapping
from typing import Any, TypeVar

KNOTS_TO_MPS = 0.514444
DT = 1e-3                 # [s] the time step: 1 kHz of simulated time
DT_RANGE = (1e-6, 0.1)    # [s] the steps a run accepts
MAX_STEPS = 100_000_000   # the most steps a node runs or records
COMMAND_TIMEOUT_RANGE = (0.01, 3600.0)   # [s] the plant's wait for a step's commands (uam run --command-timeout)


class ParameterError(ValueError):
    """A parameter value outside its allowed range; the message names the key."""


class RangeError(ParameterError):
    """A number outside a fixed range: the key, and the range [low, high] (None: unbounded;
    `low_open`: low itself is outside). What `allowed_range` reads a field's range from."""

    def __init__(self, message: str, key: str, low: float | None, high: float | None, low_open: bool) -> None:
        super().__init__(message)
        self.key, self.low, self.high, self.low_open = key, low, high, low_open


QUOTE_LIMIT = 80
_QUOTE = reprlib.Repr()
_QUOTE.maxstring = _QUOTE.maxother = QUOTE_LIMIT
_QUOTE.maxlist = _QUOTE.maxtuple = _QUOTE.maxset = 10
_QUOTE.maxdict, _QUOTE.maxlevel = 6, 4


def quoted(value: Any, limit: int = QUOTE_LIMIT) -> str:
    """The repr of a user's value for an error message: at most `limit` characters and '...'.
    reprlib looks at a few elements only: the full repr of a YAML alias bomb is gigabytes."""
    return shortened(_QUOTE.repr(value), limit)


def shortened(text: str, limit: int = QUOTE_LIMIT) -> str:
    """A user's text (a key, a line) in an error message: its first `limit` characters and '...'."""
    return text if len(text) <= limit else text[:limit] + '...'


def check_number(key: str, value: Any, low: float | None = None, high: float | None = None,
                  low_open: bool = False, relative: bool = False) -> float:
    """`value` as a float if it is a finite number in the range; else ParameterError naming `key`.
    A range of fixed numbers raises RangeError, which states the range (the parameters' descriptors
    take it from there); `relative`: the range depends on other values, a plain ParameterError."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(f'{key}: expected a number, got {quoted(value)}')
    value = float(value)
    if not math.isfinite(value):
        raise ParameterError(f'{key}: must be finite, got {value}')
    below = value <= low if low_open else value < low if low is not None else False
    if low is not None and below or high is not None and value > high:
        lo = '-inf' if low is None else f'{low:g}'
        hi = 'inf' if high is None else f'{high:g}'
        bracket = '(' if low_open else '['
        message = f'{key}: {value:g} is outside the allowed range {bracket}{lo}, {hi}]'
        raise ParameterError(message) if relative else RangeError(message, key, low, high, low_open)
    return value


def check_integer(key: str, value: Any, low: int, high: int) -> int:
    """`value` if it is an integer (not a bool) in [low, high]; else RangeError naming `key`."""
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise RangeError(f'{key}: {quoted(value)} is outside the allowed range [{low}, {high}]', key, low, high,
                         False)
    return value


def positive(key: str, value: Any) -> float:
    return check_number(key, value, 0.0, None, low_open=True)


def vector(key: str, value: Any, length: int | None = None) -> tuple[float, ...]:
    if isinstance(value, (str, bytes)) or not hasattr(value, '__len__'):
        raise ParameterError(f'{key}: expected a list of numbers, got {quoted(value)}')
    if length is not None and len(value) != length:
        raise ParameterError(f'{key}: expected {length} values, got {len(value)}')
    return tuple(check_number(f'{key}[{i}]', v) for i, v in enumerate(value))


@dataclasses.dataclass(frozen=True)
class UavParams:
    """The base (Table 2): rigid body in the x-z plane."""

    mass: float = 4.2                                  # m_B [kg]
    inertia: float = 0.4097                            # I_B about the base CoG [kg m^2]
    joint_offset: tuple[float, float] = (0.0, -0.1)    # (x_o, z_o) of joint 1, body frame [m]

    def __post_init__(self) -> None:
        object.__setattr__(self, 'mass', positive('uav.mass', self.mass))
        object.__setattr__(self, 'inertia', positive('uav.inertia', self.inertia))
        object.__setattr__(self, 'joint_offset', vector('uav.joint_offset', self.joint_offset, 2))


@dataclasses.dataclass(frozen=True)
class ArmParams:
    """A planar serial arm of n >= 1 revolute links (Table 2; the paper uses 2 and 3)."""

    masses: tuple[float, ...] = (0.3, 0.3)             # m_i [kg]
    inertias: tuple[float, ...] = (0.0016, 0.0016)     # I_Gi about the link CoG [kg m^2]
    lengths: tuple[float, ...] = (0.25, 0.25)          # l_i [m]
    com_distances: tuple[float, ...] = (0.125, 0.125)  # a_i, joint i to the CoG of link i [m]

    def __post_init__(self) -> None:
        if not hasattr(self.masses, '__len__') or len(self.masses) < 1:
            raise ParameterError(f'arm.masses: need at least one link, got {quoted(self.masses)}')
        n = len(self.masses)
        for name in ('masses', 'inertias', 'lengths'):
            values = vector(f'arm.{name}', getattr(self, name), n)
            for i, v in enumerate(values):
                positive(f'arm.{name}[{i}]', v)
            object.__setattr__(self, name, values)
        distances = vector('arm.com_distances', self.com_distances, n)
        for i, (a, length) in enumerate(zip(distances, self.lengths, strict=True)):
            check_number(f'arm.com_distances[{i}]', a, 0.0, None)
            check_number(f'arm.com_distances[{i}]', a, 0.0, length, relative=True)
        object.__setattr__(self, 'com_distances', distances)

    @property
    def n(self) -> int:
        return len(self.masses)

    @classmethod
    def uniform(cls, n: int, mass: float = 0.3, inertia: float = 0.0016, length: float = 0.25,
                com_distance: float | None = None) -> ArmParams:
        """n identical links; the CoG at mid-length unless told (the paper's a_i = l_i / 2)."""
        if not isinstance(n, int) or n < 1:
            raise ParameterError(f'arm.n: need an integer >= 1, got {quoted(n)}')
        a = length / 2 if com_distance is None else com_distance
        return cls((mass,) * n, (inertia,) * n, (length,) * n, (a,) * n)


def _bound(key: str, value: Any, none: float) -> float:
    """A limit that may be absent: null or an infinity of the sign `none` is no limit."""
    if value is None or value == none:
        return none
    return check_number(key, value)


def _magnitudes(key: str, value: Any, n: int) -> tuple[float, ...]:
    """n limits > 0 (inf: none) from a list of n entries or one entry for every joint."""
    entries = (value,) * n if value is None or isinstance(value, (int, float)) else value
    if isinstance(entries, (str, bytes)) or not hasattr(entries, '__len__') or len(entries) != n:
        raise ParameterError(f'{key}: expected {n} values (one per joint) or one for every joint, got {quoted(value)}')
    limits = tuple(_bound(f'{key}[{i}]', v, math.inf) for i, v in enumerate(entries))
    for i, v in enumerate(limits):
        if v != math.inf:
            check_number(f'{key}[{i}]', v, 0.0, None, low_open=True)
    return limits


def _intervals(key: str, value: Any, n: int) -> tuple[tuple[float, float], ...]:
    """n (lower, upper) pairs from n pairs, one pair for every joint, or the 2n numbers of a
    ROS parameter (which cannot nest lists); a null pair or bound is no limit."""
    if value is None or isinstance(value, (str, bytes)) or not hasattr(value, '__len__'):
        raise ParameterError(f'{key}: expected {n} pairs [lower, upper] or one for every joint, got {quoted(value)}')
    flat = all(v is None or isinstance(v, (int, float)) for v in value)
    if flat and len(value) in (2, 2 * n):
        pairs = [value[i:i + 2] for i in range(0, len(value), 2)] * (n if len(value) == 2 else 1)
    elif not flat and len(value) == n:
        pairs = [(None, None) if pair is None else pair for pair in value]
    else:
        raise ParameterError(f'{key}: expected {n} pairs [lower, upper] or one for every joint, got {quoted(value)}')
    intervals = []
    for i, pair in enumerate(pairs):
        if isinstance(pair, (str, bytes)) or not hasattr(pair, '__len__') or len(pair) != 2:
            raise ParameterError(f'{key}[{i}]: expected [lower, upper], got {quoted(pair)}')
        low, high = _bound(f'{key}[{i}][0]', pair[0], -math.inf), _bound(f'{key}[{i}][1]', pair[1], math.inf)
        if not low < high:
            raise ParameterError(f'{key}[{i}]: the lower limit {low:g} must be below the upper one {high:g}')
        intervals.append((low, high))
    return tuple(intervals)


@dataclasses.dataclass(frozen=True)
class JointLimits:
    """The joint servos' limits (docs/model.md, "Joint limits"), per joint. An empty list (the
    default) or null is no limit of that kind, and a null (or .inf) entry frees one joint; one
    entry instead of a list applies to every joint. UamParams sizes them to its arm."""

    position: tuple[tuple[float, float], ...] = ()   # (lower, upper) of each relative joint angle [rad]
    velocity: tuple[float, ...] = ()                 # |q_dot_i| [rad/s]
    acceleration: tuple[float, ...] = ()             # |q_ddot_i| [rad/s^2]
    torque: tuple[float, ...] = ()                   # |tau_i| [N m]

    def sized(self, n: int) -> JointLimits:
        """These limits checked against an arm of n joints, each kind either () or n entries."""
        key = 'plant.joint_limits'
        none = {'position': (-math.inf, math.inf)}
        values: dict[str, Any] = {}
        for name in ('position', 'velocity', 'acceleration', 'torque'):
            raw = getattr(self, name)
            if raw is None or isinstance(raw, (list, tuple)) and not raw:
                values[name] = ()
                continue
            limits = _intervals(f'{key}.{name}', raw, n) if name == 'position' else _magnitudes(
                f'{key}.{name}', raw, n)
            values[name] = () if all(v == none.get(name, math.inf) for v in limits) else limits
        return JointLimits(**values)

    @property
    def any(self) -> bool:
        return bool(self.position or self.velocity or self.acceleration or self.torque)


@dataclasses.dataclass(frozen=True)
class UamParams:
    """The whole plant: its model, base, arm, gravity and the limits of the arm's joints; or, for a model that
    reads one (plant.model: spatial), a vehicle file in place of uav, arm and gravity."""

    model: str = 'planar'                              # the plant model (uam_sim.models.registry)
    uav: UavParams = dataclasses.field(default_factory=UavParams)
    arm: ArmParams = dataclasses.field(default_factory=ArmParams)
    gravity: float = 9.81                              # g [m/s^2], acting along -z
    joint_limits: JointLimits = dataclasses.field(default_factory=JointLimits)
    vehicle: str = ''                                  # a vehicle file's path ('' none; the scenario loader
                                                       # resolves a name of config/plants/)

    def __post_init__(self) -> None:
        if not isinstance(self.model, str):   # which names exist, the registry checks (make_model)
            raise ParameterError(f'plant.model: expected a name, got {quoted(self.model)}')
        if not isinstance(self.vehicle, str):
            raise ParameterError(f'plant.vehicle: expected a file name, got {quoted(self.vehicle)}')
        object.__setattr__(self, 'gravity', check_number('gravity', self.gravity, 0.0, 100.0))
        if not isinstance(self.joint_limits, JointLimits):
            raise ParameterError(f'plant.joint_limits: expected a mapping, got {quoted(self.joint_limits)}')
        if not self.vehicle:   # a vehicle's joints are the file's: its model sizes the limits (PlantModel.joint_limits)
            object.__setattr__(self, 'joint_limits', self.joint_limits.sized(self.arm.n))

    @property
    def total_mass(self) -> float:
        return self.uav.mass + sum(self.arm.masses)


@dataclasses.dataclass(frozen=True)
class WindParams:
    """Dryden gusts as a sum of sines (Eqs 29-33) and the force model (Eqs 34-36, Table 3); the
    MIL-F-8785C shaping filters (wind.model: mil_f_8785c, docs/wind.md) read altitude, w20_knots,
    static_wind and airspeed_min."""

    enabled: bool = True
    model: str = 'paper'                               # the wind model (uam_sim.disturbances.registry)
    n_sines: int = 40                                  # n in Eq 30
    omega_min: float = 0.1                             # [rad/s]
    omega_max: float = 1.5                             # [rad/s]
    altitude: float = 3.0                              # z in Eq 33 [m]
    w20_knots: float = 15.0                            # wind speed at 20 ft [kt]
    static_wind: tuple[float, float] = (0.0, 0.0)      # w_0 of Eq 29 (h, v) [m/s]; the paper drops it
    air_factor: float = 0.61                           # A in Eq 34 [kg/m^3]
    cylinder_radius: float = 0.454                     # r [m]
    cylinder_height: float = 0.175                     # h [m]
    alpha: float = 0.2736                              # base area fill factor
    beta: float = 0.2768                               # lateral area fill factor
    # mil_f_8785c (docs/wind.md): the floor of the frozen-turbulence airspeed V = max(|w_0|, this);
    # 1 m/s makes omega = Omega, the paper's own reading of Eq 30 (Omega_i t), when w_0 = 0 (hover)
    airspeed_min: float = 1.0                          # V_min [m/s]

    def __post_init__(self) -> None:
        if not isinstance(self.enabled, bool):
            raise ParameterError(f'wind.enabled: expected true or false, got {quoted(self.enabled)}')
        if not isinstance(self.model, str):   # which names exist, the registry checks (make_wind)
            raise ParameterError(f'wind.model: expected a name, got {quoted(self.model)}')
        check_integer('wind.n_sines', self.n_sines, 1, 10000)
        positive('wind.omega_min', self.omega_min)
        positive('wind.omega_max', self.omega_max)
        check_number('wind.omega_max', self.omega_max, self.omega_min, None, low_open=True, relative=True)
        positive('wind.altitude', self.altitude)
        check_number('wind.w20_knots', self.w20_knots, 0.0, 200.0)
        object.__setattr__(self, 'static_wind', vector('wind.static_wind', self.static_wind, 2))
        for key in ('air_factor', 'cylinder_radius', 'cylinder_height', 'airspeed_min'):
            positive(f'wind.{key}', getattr(self, key))
        for key in ('alpha', 'beta'):
            check_number(f'wind.{key}', getattr(self, key), 0.0, 1.0)


@dataclasses.dataclass(frozen=True)
class NoiseParams:
    """Standard deviations of the base measurement noise (Table 4), and the random walks of two
    biases (not in the paper; 0, none, by default): the angular rates' (a gyro's) and the one the
    velocity integrates (an accelerometer's; uam_sim.sensors.noise)."""

    enabled: bool = True
    position: float = 0.005                            # [m]
    velocity: float = 0.005                            # [m/s]
    angle: float = 0.001                               # [rad]
    angular_rate: float = 0.005                        # [rad/s]
    gyro_bias_walk: float = 0.0                        # [rad/s / sqrt(s)] the angular-rate bias's random walk
    accel_bias_walk: float = 0.0                       # [m/s^2 / sqrt(s)] the acceleration bias's random walk

    def __post_init__(self) -> None:
        if not isinstance(self.enabled, bool):
            raise ParameterError(f'noise.enabled: expected true or false, got {quoted(self.enabled)}')
        for key in ('position', 'velocity', 'angle', 'angular_rate', 'gyro_bias_walk', 'accel_bias_walk'):
            check_number(f'noise.{key}', getattr(self, key), 0.0, 10.0)


@dataclasses.dataclass(frozen=True)
class ModelErrorParams:
    """Relative error of the controller's inertial parameters (Table 5).

    `mode` 'max' applies `+variation` to every parameter (the paper's runs);
    'sampled' draws each factor uniformly in [-variation, +variation] from the
    seed (Monte Carlo); 'none' gives the controller the true model.
    """

    mode: str = 'max'
    uav_mass: float = 0.15
    link_mass: float = 0.02
    uav_inertia: float = 0.15
    link_inertia: float = 0.05
    inertia_axes: float = 0.0    # [rad] the base inertia's principal axes turned by up to this (a 3x3 error; 0: none)

    MODES = ('max', 'sampled', 'none')

    def __post_init__(self) -> None:
        if self.mode not in self.MODES:
            raise ParameterError(f"model_error.mode: {quoted(self.mode)} is not one of {', '.join(self.MODES)}")
        for key in ('uav_mass', 'link_mass', 'uav_inertia', 'link_inertia'):
            check_number(f'model_error.{key}', getattr(self, key), 0.0, 0.9)
        check_number('model_error.inertia_axes', self.inertia_axes, 0.0, math.pi / 2)


T = TypeVar('T')


def unflatten(values: Mapping[str, Any]) -> dict[str, Any]:
    """{'a.b.c': 1} -> {'a': {'b': {'c': 1}}}: dotted parameter names as nested sections."""
    nested: dict[str, Any] = {}
    for name, value in values.items():
        target = nested
        parts = name.split('.')
        for part in parts[:-1]:
            target = target.setdefault(part, {})
        target[parts[-1]] = value
    return nested


def nested_sections(cls: type) -> dict[str, type]:
    """The fields of the dataclass `cls` that are dataclasses themselves, by their annotations."""
    hints = typing.get_type_hints(cls)
    return {f.name: hints[f.name] for f in dataclasses.fields(cls)
            if isinstance(hints[f.name], type) and dataclasses.is_dataclass(hints[f.name])}


def from_mapping(cls: type[T], data: Mapping[str, Any] | None, prefix: str = '') -> T:
    """Build the dataclass `cls` from a mapping, naming any unknown key with the allowed ones."""
    data = {} if data is None else data
    if not isinstance(data, Mapping):
        raise ParameterError(f'{prefix or cls.__name__}: expected a mapping, got {quoted(data)}')
    fields = [f.name for f in dataclasses.fields(cls)]  # type: ignore[arg-type]
    unknown = sorted(set(data) - set(fields), key=str)
    if unknown:
        where = f'{prefix}.' if prefix else ''
        raise ParameterError(f"unknown key {where}{shortened(str(unknown[0]))}; allowed: {', '.join(fields)}")
    sections = nested_sections(cls)
    kwargs = {}
    for name, value in data.items():
        nested = sections.get(name)
        kwargs[name] = from_mapping(nested, value, f'{prefix}.{name}' if prefix else name) if nested else value
    return cls(**kwargs)


def to_mapping(instance: Any) -> dict[str, Any]:
    """A dataclass as plain YAML data (tuples as lists); from_mapping reads it back."""
    def plain(value: Any) -> Any:
        if isinstance(value, dict):
            return {key: plain(v) for key, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [plain(v) for v in value]
        return value
    return plain(dataclasses.asdict(instance))


def _flattened(values: tuple[Any, ...]) -> list[Any]:
    """Nested tuples as one list (joint_limits.position: pairs become 2n numbers)."""
    return [leaf for v in values for leaf in (_flattened(v) if isinstance(v, tuple) else [v])]


def flat_parameters(instance: Any, prefix: str) -> dict[str, Any]:
    """{'prefix.field.leaf': value} for every leaf of the dataclass `instance`: the ROS 2
    parameters of a section (tuples as lists of floats, the type a parameter file declares; a tuple of
    str as a list of str)."""
    values: dict[str, Any] = {}
    sections = nested_sections(type(instance))
    hints = typing.get_type_hints(type(instance))
    for field in dataclasses.fields(instance):
        name, value = f'{prefix}.{field.name}', getattr(instance, field.name)
        if field.name in sections:
            values.update(flat_parameters(value, name))
        elif hints[field.name] == tuple[str, ...]:
            values[name] = list(value)
        elif isinstance(value, tuple):
            values[name] = [float(v) for v in _flattened(value)]
        elif hints[field.name] is float and not isinstance(value, bool):
            # YAML reads `30` as an int; a parameter declared double refuses an integer.
            values[name] = float(value)
        else:
            values[name] = value
    return values


@dataclasses.dataclass(frozen=True)
class AllowedRange:
    """The fixed range of a number (or of each number of a list) [low, high]; None: unbounded."""

    low: float | None
    high: float | None
    low_open: bool = False

    def text(self) -> str:
        """As the checks' messages write it: '(0, inf]', '[1, 10000]'."""
        lo = '-inf' if self.low is None else f'{self.low:g}'
        hi = 'inf' if self.high is None else f'{self.high:g}'
        return f"{'(' if self.low_open else '['}{lo}, {hi}]"


PROBE = 1e300   # a number beyond every fixed bound of the checks, finite


def allowed_range(cls: type, prefix: str, name: str, default: Any) -> AllowedRange | None:
    """The fixed range the dataclass `cls` (a section at `prefix`) allows its flat parameter `name`
    (uam_sim.params.flat_parameters), read from its own checks: built with -PROBE and +PROBE there,
    the RangeError that names the parameter states the bound (none: unbounded on that side). None
    for what is not a number or a list of numbers. A bound that depends on another value (e.g.
    wind.omega_max above wind.omega_min) is not a fixed one: the check states it, not this."""
    if isinstance(default, (bool, str)) or isinstance(default, list) and any(
            isinstance(v, (bool, str)) for v in default):
        return None
    leaf = name.split('.', 1)[1] if '.' in name else name   # 'plant.uav.mass' -> 'uav.mass'
    found: dict[float, RangeError] = {}
    for probe in (-PROBE, PROBE):
        value: Any = [probe] * len(default) if isinstance(default, list) and default else probe
        try:
            from_mapping(cls, unflatten({name: value})[prefix], prefix)
        except RangeError as error:
            key = error.key.split('[', 1)[0]
            if key in (name, leaf) or name.endswith(f'.{key}'):
                found[probe] = error
        except (ParameterError, TypeError, ValueError):
            pass
    below, above = found.get(-PROBE), found.get(PROBE)
    return AllowedRange(below.low if below else None, above.high if above else None,
                        bool(below and below.low_open))
