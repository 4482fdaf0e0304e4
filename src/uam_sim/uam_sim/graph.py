"""The graph's nodes: the one registry of who they are, where they live, which scenario sections
they take as parameters and which stepped topics they take and give.

The launcher's processes and parameter files, the container's nodes, each node's name, the
start-up wait (`ENDPOINTS`: who publishes and who subscribes each stepped topic) and the
stray-publisher check all derive from here; a test holds each node's declared parameters to the
launcher's (tests/graph/test_node_parameters.py). ROS-free: the nodes' modules are named, not
imported.
"""

from __future__ import annotations

import dataclasses

from uam_sim import topics
from uam_sim.topics import Topic


@dataclasses.dataclass(frozen=True)
class NodeSpec:
    name: str                         # the node's name, its executable's and its parameter file's
    package: str                      # the ROS package of its executable
    module: str                       # the module of its MAIN (uam_sim.nodes.runtime.NodeMain) and main()
    sections: tuple[str, ...]         # the scenario sections it declares as parameters (`plant.*`, ...)
    inputs: tuple[Topic, ...] = ()    # the stepped topics it subscribes
    outputs: tuple[Topic, ...] = ()   # the stepped topics it publishes
    # It exits 0 by itself once the run is over: the recorder once it holds the whole run, a node of
    # the loop once it has answered the state that ends it (topics.RUN_END); the plant's exit ends it.
    ends_itself: bool = False


RECORDER = NodeSpec('recorder', 'uam_sim', 'uam_sim.nodes.recorder_node', (),
                    inputs=(*topics.LOCK_STEPPED, *topics.STANDARD_STEPPED), ends_itself=True)
SENSOR = NodeSpec('sensor', 'uam_sim', 'uam_sim.nodes.sensor_node', ('plant', 'noise'), inputs=(topics.STATE,),
                  outputs=(topics.MEASURED,), ends_itself=True)
PID_HOVER = NodeSpec('pid_hover', 'uam_sim', 'uam_sim.nodes.pid_hover_node', ('plant', 'initial', 'pid'),
                     inputs=(topics.STATE,), outputs=(topics.THRUST,), ends_itself=True)
CLIK = NodeSpec('clik', 'uam_clik', 'uam_clik.nodes.clik_node',
                ('plant', 'initial', 'model_error', 'clik', 'trajectory'), inputs=(topics.MEASURED, topics.THRUST),
                outputs=(topics.JOINT_COMMAND, topics.EE_REFERENCE, topics.CLIK_STATUS), ends_itself=True)
PLANT = NodeSpec('plant', 'uam_sim', 'uam_sim.nodes.plant_node', ('plant', 'initial', 'wind', 'impulses'),
                 inputs=topics.PLANT_COMMANDS, outputs=(topics.STATE, topics.CLOCK, topics.DISTURBANCE))
# Watches the lock-step without taking part in it (`uam run --standard`): it publishes the standard
# messages of each step; the publishers of its inputs then wait for its subscriptions too.
OBSERVER = NodeSpec('standard_topics', 'uam_sim', 'uam_sim.nodes.standard_topics_node', ('plant',),
                    inputs=topics.OBSERVED, outputs=topics.STANDARD_STEPPED)

# The graph of a run, in the order its nodes start: the plant last, so that the others are up when
# it looks for them.
GRAPH = (RECORDER, SENSOR, PID_HOVER, CLIK, PLANT)
# The lock-step loop: its nodes take turns, so one process runs them as fast as four.
LOOP = (PLANT, SENSOR, PID_HOVER, CLIK)
NODES = {spec.name: spec for spec in (*GRAPH, OBSERVER)}


def _endpoints() -> dict[Topic, tuple[str, tuple[str, ...]]]:
    """Each stepped topic's publishing node and the graph's subscribing nodes (the observer's
    subscriptions are awaited only when it runs: the launcher adds them)."""
    publishers = {topic: spec.name for spec in NODES.values() for topic in spec.outputs}
    return {topic: (publisher, tuple(spec.name for spec in GRAPH if topic in spec.inputs))
            for topic, publisher in publishers.items()}


# Who talks to whom. Before a node publishes a topic for the first time, it waits until that many
# subscribers are matched (docs/architecture.md, "Start-up"): a reader that matches after the first
# messages depends on transient-local history, which Fast DDS does not always deliver to a late joiner.
ENDPOINTS = _endpoints()
