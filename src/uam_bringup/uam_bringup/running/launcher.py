"""Running a scenario through the node graph, in a DDS domain of the run's own: the nodes of
the lock-step loop (plant, sensor, PID, CLIK) in one process (uam_bringup.running.container), the
recorder in its own; or, with `process_per_node`, every node its own process, the same
executables `ros2 run` starts.

The launcher derives each node's parameters from the validated scenario and its
initial condition, solved once (uam_bringup.running.node_parameters: ROS 2 parameter files, passed with
--params-file), starts the processes, follows the plant's progress events
(uam_sim.progress), and stops every process when the run ends, fails, or stops answering.
"""

from __future__ import annotations

import contextlib
import ctypes
import dataclasses
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

from uam_bringup.configuration.scenario import Scenario
from uam_bringup.running.domain_id import reserved_domain_id
from uam_bringup.running.executables import find_executable
from uam_bringup.running.node_parameters import write_parameter_files
from uam_sim import progress as status
from uam_sim.graph import GRAPH, LOOP, NODES, OBSERVER, PLANT, RECORDER
from uam_sim.params import ParameterError
from uam_sim.recording.standard import check_drawn
from uam_sim.termination import ExitStatus, RunEnd

# The lock-step loop's nodes take turns, so one process runs them as fast as four, and their
# messages to each other skip the inter-process transport (docs/architecture.md, "Processes").
# The recorder and the observer keep processes of their own, on the other core.
CONTROL_LOOP = 'control_loop'   # the process of uam_sim.graph.LOOP
CONTAINER = ('uam_bringup', 'container')
STOP_TIMEOUT_S = 10.0
POLL_S = 0.05   # [s] between looks at the plant's progress and the processes
# With a process per node, once the graph is connected, the nodes nothing in the lock-step waits
# for yield the cores to the four on its critical path; they catch up in its gaps, with a second
# of QoS history as slack (docs/architecture.md). Not before: at start-up they would come up last.
# With the loop in one process the recorder has the other core, and yielding slowed the loop.
NICENESS = {RECORDER.name: 10, OBSERVER.name: 10}
# Fast DDS announces each participant every 0.25 s instead of 3 s: discovery of nodes started
# together takes that long at most (the file says why).
FASTDDS_PROFILE = Path('config/fastdds/graph.xml')


@dataclasses.dataclass
class GraphRun:
    bag: Path
    logs: Path
    end: RunEnd               # how it ended: the simulation's end (uam_sim.termination), or FAILED
    wall_time: float          # [s] the whole run, process start-up included
    startup_time: float       # [s] from the launch to the graph connecting (processes up, discovery)
    stepping_time: float      # [s] from the graph connecting to the last step
    simulated_time: float     # [s]

    @property
    def completed(self) -> bool:
        return self.end.status is ExitStatus.COMPLETED

    @property
    def reason(self) -> str:
        return self.end.reason

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall second while stepping."""
        return self.simulated_time / self.stepping_time if self.stepping_time > 0 else 0.0


class Stopped(KeyboardInterrupt):
    """The launcher was asked to stop (SIGTERM, SIGHUP): handled like Ctrl-C, never caught
    as an ordinary error; the nodes are stopped on the way out."""

    def __init__(self, signal_number: int) -> None:
        super().__init__(f'stopped by {signal.Signals(signal_number).name}')
        self.signal_number = signal_number


@contextlib.contextmanager
def _signals_stop_the_run() -> Iterator[None]:
    """SIGTERM and SIGHUP end the run as Ctrl-C does: the nodes are stopped before the launcher exits."""
    def stop(signal_number: int, _frame: object) -> None:
        for number in previous:   # a second signal must not cut the stopping of the nodes short
            signal.signal(number, signal.SIG_IGN)
        raise Stopped(signal_number)
    previous = {number: signal.signal(number, stop) for number in (signal.SIGTERM, signal.SIGHUP)}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


PR_SET_PDEATHSIG = 1   # linux/prctl.h


def _die_with(launcher: int) -> Callable[[], None]:
    """In a node's process, before exec: SIGTERM when the launcher dies, however it dies (even SIGKILL)."""
    def set_death_signal() -> None:
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
        if os.getppid() != launcher:   # the launcher died before the request took effect
            os.kill(os.getpid(), signal.SIGTERM)
    return set_death_signal


def _renice(pid: int, niceness: int) -> None:
    """Set the niceness of every thread of a process: Linux keeps one per thread, and the DDS
    threads of a node are already running."""
    for thread in Path(f'/proc/{pid}/task').iterdir():
        with contextlib.suppress(ProcessLookupError):   # a thread that has just ended
            os.setpriority(os.PRIO_PROCESS, int(thread.name), niceness)


def _tail(path: Path, lines: int = 8) -> str:
    try:
        return '\n'.join(path.read_text(errors='replace').strip().splitlines()[-lines:])
    except OSError:
        return ''


def processes_of(standard: bool = False, process_per_node: bool = False) -> dict[str, tuple[str, ...]]:
    """The run's processes by name, each with the nodes it runs, in the order they start; each
    logs to `<name>.log` in the run's log folder."""
    nodes = [spec.name for spec in GRAPH + ((OBSERVER,) if standard else ())]
    if process_per_node:
        return {node: (node,) for node in nodes}
    loop = tuple(spec.name for spec in LOOP)
    return {**{node: (node,) for node in nodes if node not in loop}, CONTROL_LOOP: loop}


def process_of(node: str, layout: dict[str, tuple[str, ...]]) -> str:
    """The name of the process of `layout` (processes_of) that runs `node`."""
    return next(process for process, nodes in layout.items() if node in nodes)


def _command(nodes: tuple[str, ...], params: Callable[[str], Path]) -> list[str]:
    """The command line of a process running `nodes`, each node's parameters in its own file."""
    files = [arg for node in nodes for arg in ('--params-file', str(params(node)))]
    if len(nodes) == 1:
        return [str(find_executable(NODES[nodes[0]].package, nodes[0])), '--ros-args', *files]
    return [str(find_executable(*CONTAINER)), *nodes, '--ros-args', *files]


def _what(process: str, nodes: tuple[str, ...]) -> str:
    """A process in words, as the run's failures name it."""
    return f'node {process}' if nodes == (process,) else f'process {process} (nodes {", ".join(nodes)})'


def run_graph(scenario: Scenario, bag: Path, logs: Path, root: Path, progress: Callable[[str], None] = print,
              command_timeout_s: float = 10.0, stall_timeout_s: float = 60.0, live_port: int = 0,
              standard: bool = False, process_per_node: bool = False) -> GraphRun:
    """Run `scenario` through the node graph, recording into the new directory `bag`; with a
    `live_port`, the recorder serves the run to Foxglove there; with `standard`, the
    standard_topics node publishes the standard ROS 2 messages and the bag holds them
    (docs/viewing.md); with `process_per_node`, every node runs in a process of its own."""
    if standard or live_port:
        check_drawn(scenario.plant)
    try:
        logs.mkdir(parents=True)
    except FileExistsError:
        raise ParameterError(f'{logs} exists already: another run writes its logs there') from None
    bag.parent.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()
    files = write_parameter_files(logs, scenario, bag, root, command_timeout_s, live_port, standard)
    layout = processes_of(standard, process_per_node)
    processes: dict[str, subprocess.Popen[bytes]] = {}
    with reserved_domain_id() as reservation, _signals_stop_the_run():
        env = dict(os.environ, ROS_DOMAIN_ID=str(reservation.domain_id))
        env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
        env.setdefault('FASTDDS_DEFAULT_PROFILES_FILE', str(root / FASTDDS_PROFILE))
        progress(f'ROS_DOMAIN_ID={reservation.domain_id}, discovery {env["ROS_AUTOMATIC_DISCOVERY_RANGE"]}, '
                 f'logs in {logs}')
        try:
            for process, nodes in layout.items():
                with open(logs / f'{process}.log', 'w') as log:
                    processes[process] = subprocess.Popen(
                        _command(nodes, files.__getitem__),
                        env=env, stdout=log, stderr=subprocess.STDOUT, pass_fds=(reservation.lock_fd,),
                        preexec_fn=_die_with(os.getpid()))
            end, connected, stepping = _supervise(
                processes, layout, NICENESS if process_per_node else {}, logs, scenario, progress, stall_timeout_s)
        finally:
            _stop_all(processes)
    wall = time.monotonic() - start
    startup = connected - start if connected is not None else wall
    return GraphRun(bag, logs, end, wall, startup, stepping, end.time)


def _supervise(processes: dict[str, subprocess.Popen[bytes]], layout: dict[str, tuple[str, ...]],
               niceness: dict[str, int], logs: Path, scenario: Scenario, progress: Callable[[str], None],
               stall_timeout_s: float) -> tuple[RunEnd, float | None, float]:
    """Follow the run until the plant and the recorder are done, or something fails; once the graph
    is connected, the processes in `niceness` yield the cores.

    Returns (how the run ended, monotonic time the graph connected (None: never), wall seconds
    spent stepping).
    """
    plant = process_of(PLANT.name, layout)
    plant_log = logs / f'{plant}.log'
    follower = _LogFollower(plant_log)
    run = _Followed(scenario.dt)
    last_report = 0.0
    released: set[str] = set()    # asked to stop once the bag held the whole run

    def failed(reason: str) -> tuple[RunEnd, float | None, float]:
        return RunEnd(ExitStatus.FAILED, run.steps, run.steps * scenario.dt, reason), run.connected, stepping

    while True:
        time.sleep(POLL_S)
        # Poll before reading the log, so that the lines of a plant that has just exited are all read.
        plant_code = processes[plant].poll()
        for event in map(status.parse, follower.new_lines()):
            if isinstance(event, status.Refused):
                print(f'uam run: {event.line()}', file=sys.stderr, flush=True)
            if event is not None and run.take(event):
                progress('graph connected')
                _yield_cores(processes, niceness)
        now = time.monotonic()
        if run.connected is not None and now - last_report > 1.0 and run.steps:
            last_report = now
            progress(f't = {run.steps * scenario.dt:6.2f} / {scenario.duration:g} s simulated, '
                     f'real-time factor {run.steps * scenario.dt / (now - run.connected):.2f}')
        stepping = run.stepping(now)
        exited = _exited(processes, layout, plant, released)
        if exited is not None:
            name, code = exited
            return failed(f'{_what(name, layout[name])} exited with code {code} during the run:\n'
                          f'{_tail(logs / f"{name}.log")}')
        if run.ended is not None and not released and processes[RECORDER.name].poll() == 0:
            released = _release(processes, plant)
        if plant_code is not None:
            # A plant that published the run's end exits with its status's code.
            if run.ended is None or plant_code != run.ended.status.exit_code:
                return failed(f'{_what(plant, layout[plant])} exited with code {plant_code}:\n{_tail(plant_log)}')
            recorded = _wait_for_recorder(processes[RECORDER.name], logs)
            return (run.ended, run.connected, stepping) if recorded is None else failed(recorded)
        if now - run.last_change > stall_timeout_s:
            return failed(f'no progress for {stall_timeout_s:g} s (stuck at step {run.steps}):\n{_tail(plant_log)}')


def _yield_cores(processes: dict[str, subprocess.Popen[bytes]], niceness: dict[str, int]) -> None:
    """The processes named in `niceness` take that niceness."""
    for name, value in niceness.items():
        if name in processes:
            _renice(processes[name].pid, value)


def _release(processes: dict[str, subprocess.Popen[bytes]], plant: str) -> set[str]:
    """Once the bag holds the whole run, every process but the plant and the recorder is asked to
    stop, while the plant's exits, not after; their names."""
    released = set(processes) - {plant, RECORDER.name}
    for name in released:
        processes[name].send_signal(signal.SIGTERM)
    return released


@dataclasses.dataclass
class _Followed:
    """What the plant's progress events (uam_sim.progress) have said of the run so far."""

    dt: float
    steps: int = 0                                              # the last step reported
    last_change: float = dataclasses.field(default_factory=time.monotonic)   # when `steps` last changed
    connected: float | None = None   # monotonic time the graph connected (None: not yet)
    ended: RunEnd | None = None      # the simulation's end, once the plant has published it
    stepped_in: float | None = None  # [s] the plant's own measure of its stepping, once it has finished

    def take(self, event: status.Event) -> bool:
        """Take one event in; whether it is the graph connecting."""
        if isinstance(event, status.Progress):
            self.steps = event.step
            self.last_change = time.monotonic()
        elif isinstance(event, status.Connected):
            self.connected = time.monotonic()
            return True
        elif isinstance(event, status.Ended):
            self.steps, self.stepped_in = event.step, event.seconds
            self.ended = RunEnd(ExitStatus(event.status), event.step, event.step * self.dt, event.reason)
        return False

    def stepping(self, now: float) -> float:
        """[s] stepping so far: the plant's own measure once it has finished, the launcher's estimate until then."""
        if self.stepped_in is not None:
            return self.stepped_in
        return now - self.connected if self.connected is not None else 0.0


def _exited(processes: dict[str, subprocess.Popen[bytes]], layout: dict[str, tuple[str, ...]], plant: str,
            released: set[str]) -> tuple[str, int] | None:
    """The first process (name, exit code) that has exited during the run: not the plant, whose exit
    ends the run, nor one asked to stop, nor one whose nodes all end themselves exiting 0, which they
    do once the run is over (uam_sim.graph.NodeSpec.ends_itself), possibly before the plant has exited."""
    for name, process in processes.items():
        code = process.poll()
        ends_itself = all(NODES[node].ends_itself for node in layout[name])
        if code is None or name == plant or (ends_itself and code == 0) or name in released:
            continue
        return name, code
    return None


class _LogFollower:
    """The complete lines appended to a log file since the last call."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.offset = 0

    def new_lines(self) -> list[str]:
        try:
            with open(self.path, 'rb') as handle:
                handle.seek(self.offset)
                chunk = handle.read()
        except OSError:
            return []
        complete = chunk[:chunk.rfind(b'\n') + 1]
        self.offset += len(complete)
        return complete.decode(errors='replace').splitlines()


def _wait_for_recorder(recorder: subprocess.Popen[bytes], logs: Path) -> str | None:
    """None once the recorder has exited 0 (the bag holds the whole run), or what went wrong."""
    try:
        code = recorder.wait(timeout=60.0)
    except subprocess.TimeoutExpired:
        return f'recorder did not finish within 60 s after the plant:\n{_tail(logs / "recorder.log")}'
    if code != 0:
        return f'recorder exited with code {code}:\n{_tail(logs / "recorder.log")}'
    return None


def _stop_all(processes: dict[str, subprocess.Popen[bytes]]) -> None:
    """SIGTERM every node still running (the recorder last, so it closes the bag), then SIGKILL."""
    recorder = RECORDER.name
    order = [n for n in processes if n != recorder] + ([recorder] if recorder in processes else [])
    for node in order:
        if processes[node].poll() is None:
            processes[node].send_signal(signal.SIGTERM)
    deadline = time.monotonic() + STOP_TIMEOUT_S
    for node in order:
        try:
            processes[node].wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            processes[node].kill()
            processes[node].wait()
