"""The graph's registry (uam_sim.graph): the topology derived from it is the lock-step's, and every
node it names has its executable and its module."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

from uam_sim import topics
from uam_sim.graph import ENDPOINTS, GRAPH, LOOP, NODES, OBSERVER, PLANT, RECORDER

SRC = Path(__file__).resolve().parents[2] / 'src'


def test_each_stepped_topic_has_one_publisher_and_the_recorder_listens():
    assert set(ENDPOINTS) == {*topics.LOCK_STEPPED, *topics.STANDARD_STEPPED}
    for topic, (publisher, listeners) in ENDPOINTS.items():
        assert [spec.name for spec in NODES.values() if topic in spec.outputs] == [publisher], topic
        assert RECORDER.name in listeners and publisher not in listeners, topic
    # The lock-step: the plant's state goes to the sensor and the PID, their outputs to the CLIK,
    # the commands back to the plant; the observer listens only when it runs (the launcher adds it).
    subscribers = {topic: set(listeners) - {RECORDER.name} for topic, (_, listeners) in ENDPOINTS.items()}
    assert subscribers[topics.STATE] == {'sensor', 'pid_hover'}
    assert subscribers[topics.MEASURED] == {'clik'}
    assert subscribers[topics.THRUST] == {'clik', PLANT.name}
    assert subscribers[topics.JOINT_COMMAND] == {PLANT.name}
    assert all(OBSERVER.name not in listeners for _, listeners in ENDPOINTS.values())


def test_the_plant_starts_last_and_the_loop_is_the_graph_less_the_recorder():
    assert GRAPH[-1] is PLANT and set(LOOP) == set(GRAPH) - {RECORDER}


def test_every_node_has_its_module_and_its_executable():
    for spec in NODES.values():
        assert importlib.util.find_spec(spec.module) is not None, spec.module
        setup = (SRC / spec.package / 'setup.py').read_text()
        assert re.search(rf"'{spec.name} = {re.escape(spec.module)}:main'", setup), spec.name
