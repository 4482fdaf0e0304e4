"""The graph's contract: every topic's name, message type, and the fields a run records.

Nodes, the recorder, the in-process runner, bag export and the bag reader all take
their topics from here. Names are relative, so a graph started in a namespace
(`--ros-args -r __ns:=/robot1`) keeps working; `/clock` stays absolute, where ROS
time sources look for it.

`fields` are the message fields that carry the step's numbers; the in-process runner
records them as arrays and the bag reader reads them back. Each is the attribute of
the same name of the objects that produce it (`values`), so a field is named once
here and once in the `.msg`. `extra` are message fields that identify rather than
measure (a step counter, an algorithm's name). Every message of a stepped topic is
stamped with its step's simulated time t_k = k dt, which is how its step is known.
"""

from __future__ import annotations

import dataclasses
from typing import Any


@dataclasses.dataclass(frozen=True)
class Topic:
    name: str                          # relative to the node's namespace; absolute if it starts with '/'
    msgtype: str                       # e.g. 'uam_interfaces/msg/UamState'
    fields: tuple[str, ...] = ()       # recorded and scored, one array each
    extra: tuple[str, ...] = ()        # set by the publisher, not recorded as arrays

    @property
    def bag_name(self) -> str:
        """The name in the root namespace, as a bag of a graph run holds it."""
        return self.name if self.name.startswith('/') else f'/{self.name}'

    def matches(self, recorded: str) -> bool:
        """Whether a recorded topic name is this topic, in any namespace."""
        return recorded == self.bag_name or recorded.endswith(f'/{self.name}')


def sources_of(topic: Topic, *sources: object) -> tuple[int, ...]:
    """For each of the topic's fields, the index of the first source with an attribute of its name."""
    indices = []
    for field in topic.fields:
        found = [i for i, source in enumerate(sources) if hasattr(source, field)]
        if not found:
            raise AttributeError(f'{topic.name}: no source has the field {field!r}')
        indices.append(found[0])
    return tuple(indices)


# Which source holds which field, by the topic and the sources' types: found on their first message.
_PLANS: dict[tuple[Topic, tuple[type, ...]], tuple[tuple[str, int], ...]] = {}


def values(topic: Topic, *sources: object) -> dict[str, Any]:
    """The topic's fields, each taken from the first source that has an attribute of its name."""
    key = (topic, tuple(map(type, sources)))
    plan = _PLANS.get(key)
    if plan is None:
        plan = _PLANS[key] = tuple(zip(topic.fields, sources_of(topic, *sources), strict=True))
    return {field: getattr(sources[i], field) for field, i in plan}


CLOCK = Topic('/clock', 'rosgraph_msgs/msg/Clock')
STATE = Topic('uam/state', 'uam_interfaces/msg/UamState',
              ('base_pose', 'base_twist', 'q', 'dq', 'ddq', 'tau', 'ee_position', 'ee_velocity', 'cog_position',
               'momentum', 'saturation'), extra=('step',))
DISTURBANCE = Topic('uam/disturbance', 'uam_interfaces/msg/Disturbance', ('wind_velocity', 'wind_force', 'ee_force'))
MEASURED = Topic('uam/measured', 'uam_interfaces/msg/BaseMeasurement', ('base_pose', 'base_twist'))
THRUST = Topic('uam/thrust', 'uam_interfaces/msg/ThrustCommand', ('actuation',))
JOINT_COMMAND = Topic('uam/joint_command', 'uam_interfaces/msg/JointCommand', ('q', 'dq', 'ddq'))
EE_REFERENCE = Topic('uam/ee_reference', 'uam_interfaces/msg/EndEffectorReference',
                     ('position', 'velocity', 'acceleration'))
CLIK_STATUS = Topic('uam/clik_status', 'uam_interfaces/msg/ClikStatus',
                    ('error', 'error_norm', 'manipulability', 'arm_manipulability', 'singular', 'saturation'),
                    extra=('algorithm',))
IMPULSE = Topic('uam/impulse', 'uam_interfaces/msg/ImpulseRequest')
# An impulse the plant took from IMPULSE while running, as it applies it: stamped with the step
# at which it took it, `start` the time from which it acts. With the scenario's own impulses it
# makes a run replayable from its bag (`uam run --replay`).
# Its fields are an impulse's (uam_sim.disturbances.impulse.Impulse): the one list of them that the
# plant's parameters, the scenario's impulses sent to it and the live view's requests use.
IMPULSE_APPLIED = Topic('uam/impulse_applied', 'uam_interfaces/msg/ImpulseRequest',
                        ('start', 'duration', 'peak', 'direction', 'profile', 'heading'))
# A live request of IMPULSE the plant refused, and why (one line), as it refuses it: the live view
# shows it to the Foxglove clients (one may have sent it). Not recorded: the bag holds the request
# on IMPULSE and no IMPULSE_APPLIED for it.
IMPULSE_REFUSED = Topic('uam/impulse_refused', 'std_msgs/msg/String')
# How the run ended (uam_sim.termination), published by the plant once, stamped with the state
# that ends it: the last step of the run, or the one where it failed.
RUN_END = Topic('uam/run_end', 'uam_interfaces/msg/RunEnd', ('status', 'reason'))
RUN_INFO = Topic('uam/run_info', 'std_msgs/msg/String')
# The URDF of the plant (uam_sim.models.planar.urdf), published once by the plant, transient local,
# where robot_state_publisher users look for it.
ROBOT_DESCRIPTION = Topic('robot_description', 'std_msgs/msg/String')

# One message per step on each, every step including the last: a run of N steps has N + 1.
STEPPED = (STATE, DISTURBANCE, MEASURED, THRUST, JOINT_COMMAND, EE_REFERENCE, CLIK_STATUS)
LOCK_STEPPED = (CLOCK, *STEPPED)
# A message when something happens, any number per run.
EVENTS = (IMPULSE, IMPULSE_APPLIED, RUN_END)
RECORDED = (*LOCK_STEPPED, *EVENTS)
# Standard ROS 2 messages of a run, for the tools ROS users reach for (evo, Foxglove, RViz),
# built by uam_sim/recording/standard.py: live by the standard_topics node (`uam run --standard`,
# recorded), or from a bag by `uam export` (docs/viewing.md). ROBOT_DESCRIPTION is the URDF they
# refer to; /tf goes into exported bags only (tf2_msgs has no wheel on PyPI).
JOINT_STATES = Topic('joint_states', 'sensor_msgs/msg/JointState')
EE_POSE = Topic('uam/ee_pose', 'geometry_msgs/msg/PoseStamped')
EE_POSE_REFERENCE = Topic('uam/ee_pose_reference', 'geometry_msgs/msg/PoseStamped')
EE_WRENCH = Topic('uam/ee_wrench', 'geometry_msgs/msg/WrenchStamped')
# The true end-effector position error [m], the plant's end-effector less its reference, (x, 0, z)
# in `world`: what EE_POSE and EE_POSE_REFERENCE differ by, for plots (CLIK_STATUS.error is the
# controller's estimate, from the measured base).
EE_ERROR = Topic('uam/ee_error', 'geometry_msgs/msg/Vector3Stamped')
TF = Topic('/tf', 'tf2_msgs/msg/TFMessage')
# The desired path and the end-effector's trace so far, as two line strips (exports, the live view).
MARKERS = Topic('uam/markers', 'visualization_msgs/msg/MarkerArray')
STANDARD = (ROBOT_DESCRIPTION, JOINT_STATES, EE_POSE, EE_POSE_REFERENCE, EE_ERROR, EE_WRENCH, TF, MARKERS)
# What the node that publishes them live (uam_sim.graph.OBSERVER) takes, and gives.
OBSERVED = (STATE, EE_REFERENCE, THRUST, DISTURBANCE)
STANDARD_STEPPED = (JOINT_STATES, EE_POSE, EE_POSE_REFERENCE, EE_ERROR, EE_WRENCH)   # one message per step, live
# The end-effector's messages of a step, built from its state and reference alone (the live view's too).
EE_TRACKING = (EE_POSE, EE_POSE_REFERENCE, EE_ERROR)
def subscribers_parameter(topic: Topic) -> str:
    """The publishing node's parameter that holds how many subscribers of `topic` to wait for."""
    return f'subscribers.{topic.name.rsplit("/", 1)[-1]}'


PLANT_COMMANDS = (THRUST, JOINT_COMMAND)

# QoS of every graph topic: reliable, transient local, keep-last of this depth (one
# second at 1 kHz; nodes/runtime.py builds the rclpy profile, recording/bag.py the
# profile a bag states).
QOS_DEPTH = 1000
