"""The Fast DDS profile a graph run is launched with (uam_bringup.running.launcher.FASTDDS_PROFILE):
present in the checkout, well formed, and announcing every 0.25 s (docs/architecture.md)."""

from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from pathlib import Path

from uam_bringup.running.launcher import FASTDDS_PROFILE

ROOT = Path(__file__).resolve().parents[2]
NS = {'dds': 'http://www.eprosima.com'}


def test_the_default_participant_announces_every_quarter_second():
    tree = ElementTree.parse(ROOT / FASTDDS_PROFILE)
    (participant,) = tree.getroot().findall('dds:profiles/dds:participant', NS)
    assert participant.get('is_default_profile') == 'true'
    period = participant.find('dds:rtps/dds:builtin/dds:discovery_config/dds:leaseAnnouncement', NS)
    seconds = int(period.find('dds:sec', NS).text) + int(period.find('dds:nanosec', NS).text) * 1e-9
    assert seconds == 0.25
