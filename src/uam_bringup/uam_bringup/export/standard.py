"""`uam export BAG`: a recorded run with standard ROS 2 messages beside its own (uam_sim.topics,
STANDARD; docs/viewing.md), so that evo, Foxglove and RViz read it.

The new bag holds every message of the recording as it was and, on the same simulated stamps,
`robot_description` (the plant model's URDF, at t = 0), per step `joint_states`, `uam/ee_pose`,
`uam/ee_pose_reference`, `uam/ee_error` and `uam/ee_wrench`, `/tf` at `tf_rate` and `uam/markers` at a tenth of
it: the messages of uam_sim.recording.standard, which says what each holds.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
from rosbags.rosbag2 import Reader
from rosbags.typesys.store import Typestore

from uam_bringup.analysis.bag_reader import BagError, read_intact
from uam_bringup.configuration.run_info import METADATA_KEY
from uam_bringup.record import Recording
from uam_bringup.running.progress_bar import ProgressBar
from uam_sim import topics as contract
from uam_sim.params import ParameterError, shortened
from uam_sim.recording.bag import BagWriter, message_dir, project_typestore
from uam_sim.recording.standard import INPUTS, StandardMessages, StepValues

TF_RATE = 100.0          # [Hz] what a viewer needs; crazyswarm2 settled on the same
MARKER_EVERY = 10        # /tf messages between two of uam/markers (10 Hz at the default rate)
WRITTEN_EVERY = 1000     # messages written between two updates of the progress bar (100,000 a run)

Message = tuple[int, str, bytes]    # (stamp [ns], bag topic name, CDR)


def _aligned(recording: Recording) -> tuple[np.ndarray, dict[str, dict[str, np.ndarray]]]:
    """The steps every input topic has, and each topic's fields at those steps."""
    steps = recording.topics[contract.STATE.name]['step']
    for topic in INPUTS[1:]:
        steps = np.intersect1d(steps, recording.topics[topic.name]['step'])
    if not len(steps):
        raise ParameterError(f'{recording.path}: no step has the state, reference, thrust and disturbance together')
    tables = {}
    for topic in INPUTS:
        table = recording.topics[topic.name]
        index = np.searchsorted(table['step'], steps)
        tables[topic.name] = {name: np.asarray(table[name])[index] for name in topic.fields}
    return steps, tables


def standard_messages(recording: Recording, store: Typestore, tf_rate: float = TF_RATE) -> Iterator[Message]:
    """Every message of the STANDARD topics for a recorded run (uam_sim.recording.standard)."""
    if recording.run_info is None:
        raise ParameterError(f'{recording.path}: the bag has no run info, so its plant (and URDF) is unknown')
    scenario = recording.run_info.scenario
    build = StandardMessages(store, scenario.plant)
    steps, tables = _aligned(recording)
    stamps = (steps.astype(np.int64) * int(round(scenario.dt * 1e9))).tolist()
    state, reference = tables[contract.STATE.name], tables[contract.EE_REFERENCE.name]
    thrust, disturbance = tables[contract.THRUST.name], tables[contract.DISTURBANCE.name]
    yield 0, contract.ROBOT_DESCRIPTION.bag_name, build.description(build.model.description(scenario.wind))
    for i, stamp in enumerate(stamps):
        values = StepValues(state['base_pose'][i], state['base_twist'][i], state['q'][i], state['dq'][i],
                            state['tau'][i], state['ee_position'][i], reference['position'][i],
                            disturbance['ee_force'][i], thrust['actuation'][i], disturbance['wind_force'][i])
        for topic, data in build.step(stamp, values):
            yield stamp, topic.bag_name, data
    every = max(1, int(round(1.0 / (tf_rate * scenario.dt))))
    path = reference['position'][::every]        # the whole desired path, known from the start
    for n, i in enumerate(range(0, len(stamps), every)):
        yield stamps[i], contract.TF.bag_name, build.tf(stamps[i], state['base_pose'][i], state['q'][i])
        if n % MARKER_EVERY == 0:
            yield stamps[i], contract.MARKERS.bag_name, build.markers(stamps[i], path,
                                                                      state['ee_position'][:i + 1:every])


def _recorded_messages(bag: Path, recording: Recording) -> tuple[dict[str, str], list[Message]]:
    """Every message of the bag (rosbags reads it, through its metadata.yaml), and each topic's type;
    a BagError when it cannot, or holds other state messages than the recording read."""
    try:
        with Reader(bag) as reader:
            recorded = {connection.topic: connection.msgtype for connection in reader.connections}
            messages: list[Message] = [(stamp, connection.topic, bytes(data))
                                       for connection, stamp, data in reader.messages()]
    except Exception as error:   # rosbags raises ReaderError, or whatever a damaged metadata.yaml makes it raise
        partial = f'partial: {recording.partial}; ' if recording.partial else ''
        raise BagError(f'{bag}: {partial}rosbags cannot read it ({type(error).__name__}: '
                       f'{shortened(str(error))}); uam export reads whole bags') from None
    states = sum(1 for _, name, _ in messages if contract.STATE.matches(name))
    if states != len(recording.topics[contract.STATE.name]['step']):
        raise BagError(f'{bag}: its metadata.yaml gives {states} state messages where the .mcap holds '
                       f'{len(recording.topics[contract.STATE.name]["step"])}; uam export reads whole bags')
    return recorded, messages


def export(bag: Path, out: Path, tf_rate: float = TF_RATE, shown: bool = False) -> Path:
    """Write the bag at `out`: every message of `bag`, and the standard topics derived from it
    that it does not hold already (a graph run with `--standard` has the per-step ones).
    `shown`: progress on stderr, the steps derived and then the messages written (progress_bar)."""
    if not 1.0 <= tf_rate <= 10_000.0:
        raise ParameterError(f'--tf-rate: {tf_rate:g} Hz is outside the allowed range [1, 10000]')
    if out.exists():
        raise ParameterError(f'--out: {out} exists; name a new directory')
    recording = read_intact(bag)
    store = project_typestore(message_dir())
    recorded, messages = _recorded_messages(bag, recording)
    with ProgressBar('uam export: deriving', len(recording.topics[contract.STATE.name]['step']), 'step',
                     shown=shown) as bar:
        for message in standard_messages(recording, store, tf_rate):
            if message[1] == contract.JOINT_STATES.bag_name:    # one a step
                bar.update()
            if message[1] not in recorded:
                messages.append(message)
    assert recording.run_info is not None     # standard_messages has checked it
    topics = {**recorded, **{topic.bag_name: topic.msgtype for topic in contract.STANDARD}}
    writer = BagWriter(out, topics, store, {METADATA_KEY: recording.run_info.to_yaml()})
    try:
        with ProgressBar('uam export: writing', len(messages), 'message', shown=shown) as bar:
            for n, (stamp, name, data) in enumerate(sorted(messages, key=lambda message: (message[0], message[1]))):
                writer.write(name, stamp, data)
                if n % WRITTEN_EVERY == 0 or n == len(messages) - 1:
                    bar.to(n + 1)
    finally:
        writer.close()
    return out
