"""The graph's contract (uam_sim.topics) against the message definitions, the objects that
produce each topic's fields, and the status lines of the plant (uam_sim.progress)."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

from uam_sim import progress, topics as contract

MSG_DIR = Path(__file__).resolve().parents[2] / 'src' / 'uam_interfaces' / 'msg'


def msg_fields(msgtype: str) -> set[str]:
    text = (MSG_DIR / f'{msgtype.split("/")[-1]}.msg').read_text()
    return {m.group(1) for m in re.finditer(r'^\s*[\w/\[\]<>=]+\s+(\w+)\s*(?:#.*)?$', text, re.M)}


@pytest.mark.parametrize('topic', [t for t in contract.STEPPED], ids=lambda t: t.name)
def test_every_message_field_is_in_the_contract(topic):
    # Each field of the .msg is either recorded (fields), an identifier (extra) or the header.
    assert msg_fields(topic.msgtype) == {'header', *topic.fields, *topic.extra}


def test_names_are_relative_except_the_clock():
    assert contract.CLOCK.name == '/clock'
    for topic in (*contract.STEPPED, contract.IMPULSE, contract.RUN_INFO):
        assert not topic.name.startswith('/') and topic.bag_name == f'/{topic.name}'
    assert contract.STATE.matches('/uam/state') and contract.STATE.matches('/robot1/uam/state')
    assert not contract.STATE.matches('/uam/state_estimate') and not contract.STATE.matches('/uam/measured')
    assert len({t.name for t in contract.RECORDED}) == len(contract.RECORDED)


def test_values_take_each_field_from_the_first_source_that_has_it():
    class Pose:
        base_pose, base_twist = (1.0, 2.0, 3.0), (4.0, 5.0, 6.0)

    class Other:
        base_pose = 'not this one'

    assert contract.values(contract.MEASURED, Pose(), Other()) == {'base_pose': Pose.base_pose,
                                                                   'base_twist': Pose.base_twist}
    with pytest.raises(AttributeError, match="uam/thrust: no source has the field 'actuation'"):
        contract.values(contract.THRUST, Pose())


@pytest.mark.parametrize('event', [progress.Connected(), progress.Progress(250, 8000),
                                   progress.Ended('completed', 8000, 3.456789012, '8000 steps simulated'),
                                   progress.Ended('diverged', 938, 0.5, 'base beyond 100 m'),
                                   progress.Refused(12, 'uam/impulse refused: impulse.peak: 2e+04 is outside')])
def test_status_lines_round_trip(event):
    line = progress.format_event(event)
    assert line.startswith(progress.PREFIX + ' ')
    assert progress.parse(line) == event
    assert progress.parse(line + '\n') == event


@pytest.mark.parametrize('line', ['', 'graph connected', 'progress 250 8000', '[INFO] [plant]: finished',
                                  'uam-status', 'uam-status jumped 3', 'uam-status progress 250',
                                  'uam-status progress x 8000', 'uam-status ended diverged 938 fast why',
                                  'uam-status ended diverged 938'])
def test_other_lines_are_not_events(line):
    assert progress.parse(line) is None


def test_ros_is_not_importable_in_the_unit_tests():
    from conftest import RosBlocker
    if not any(isinstance(finder, RosBlocker) for finder in sys.meta_path):
        pytest.skip('ROS is blocked only when tests/unit runs alone, as make test runs it')
    with pytest.raises(ModuleNotFoundError, match='ROS is not importable'):
        import rclpy  # noqa: F401
