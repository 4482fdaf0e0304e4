"""The plant node's own logic, exercised in-process: impulse injection, the lock-step
gate, and the watchdog's message."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
import rclpy
from builtin_interfaces.msg import Time
from rclpy.executors import SingleThreadedExecutor
from rclpy.serialization import serialize_message

from uam_interfaces.msg import ImpulseRequest, JointCommand, ThrustCommand
from uam_sim import progress
from uam_sim.models.planar.urdf import urdf
from uam_sim.nodes.messages import message_class
from uam_sim.nodes.plant_node import MAX_PENDING_IMPULSES, PlantNode
from uam_sim.nodes.runtime import DESCRIPTION_QOS
from uam_sim.params import WindParams
from uam_sim.topics import JOINT_COMMAND, ROBOT_DESCRIPTION, THRUST


@pytest.fixture
def plant(ros_env, monkeypatch):
    for key, value in ros_env.items():
        monkeypatch.setenv(key, value)
    rclpy.init(args=['--ros-args', '-p', 'steps:=5', '-p', 'command_timeout_s:=0.05'])
    node = PlantNode()
    yield node
    node.destroy_node()
    rclpy.try_shutdown()


def _stamp(step: int) -> Time:
    return Time(sec=0, nanosec=step * 1_000_000)


def test_injected_impulse_acts_from_the_next_step(plant):
    plant.start()
    request = ImpulseRequest(start=0.0, duration=0.2, peak=10.0, direction=math.pi, profile='rectangular')
    plant._on_impulse(request)
    (impulse,) = plant.simulation.impulses
    assert impulse.start == pytest.approx(1e-3) and impulse.profile == 'rectangular'
    plant._on_impulse(ImpulseRequest(start=1.0, duration=-1.0, peak=1.0))   # rejected, logged
    assert len(plant.simulation.impulses) == 1
    hover = ThrustCommand(actuation=[47.088, 0.0])
    hover.header.stamp = _stamp(0)
    hold = JointCommand(ddq=[0.0, 0.0])
    hold.header.stamp = _stamp(0)
    plant._on_command(THRUST, serialize_message(hover))
    assert plant.simulation.step == 0, 'one command alone must not advance the plant'
    plant._on_command(JOINT_COMMAND, serialize_message(hold))
    assert plant.simulation.step == 1
    np.testing.assert_allclose(plant.simulation.sample().disturbance.ee_force, [-10.0, 0.0], atol=1e-12)


def test_a_live_impulse_shorter_than_a_step_is_refused_on_the_console(plant, capsys):
    # Before: 10 kN for 1e-9 s acted over the whole step (10 N s instead of 1e-5 N s), nothing said.
    plant.start()
    plant._on_impulse(ImpulseRequest(start=0.0, duration=1e-9, peak=1e4, profile='rectangular'))
    assert plant.simulation.impulses == ()
    out, err = capsys.readouterr()
    reason = ('uam/impulse refused: impulse.duration: 1e-09 s is shorter than one step; allowed [0.001, inf) '
              '(dt = 0.001 s)')
    assert progress.parse(out.splitlines()[-1]) == progress.Refused(0, reason)   # the launcher repeats it
    assert f'plant: {reason}; at step 0' in err


def test_live_impulses_past_the_bound_are_refused(plant, capsys):
    # Before: any number was taken (a flood of 2,000 slowed every later step 2.5x).
    plant.start()
    for _ in range(MAX_PENDING_IMPULSES + 1):
        plant._on_impulse(ImpulseRequest(start=0.0, duration=0.002, peak=1.0))
    assert len(plant.simulation.impulses) == MAX_PENDING_IMPULSES
    assert f'{MAX_PENDING_IMPULSES} impulses are acting or due already' in capsys.readouterr().err


def test_watchdog_names_the_missing_topic(plant):
    plant.start()
    hover = ThrustCommand(actuation=[47.088, 0.0])
    hover.header.stamp = _stamp(0)
    plant._on_command(THRUST, serialize_message(hover))
    plant._waiting_since -= 1.0
    assert plant.poll()
    assert plant.failure == 'no /uam/joint_command for step 0 (t = 0.000 s) within 0.05 s'


def test_plant_publishes_its_urdf_latched(plant):
    # robot_description is transient local: a subscriber that comes after the plant still gets it.
    listener = rclpy.create_node('description_listener')
    received = []
    listener.create_subscription(message_class(ROBOT_DESCRIPTION), ROBOT_DESCRIPTION.name,
                                 lambda message: received.append(message.data), DESCRIPTION_QOS)
    executor = SingleThreadedExecutor()
    for node in (plant, listener):
        executor.add_node(node)
    deadline = time.monotonic() + 10.0
    while not received and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.1)
    executor.shutdown()
    listener.destroy_node()
    assert received == [urdf(plant.simulation.plant.params, WindParams())]
