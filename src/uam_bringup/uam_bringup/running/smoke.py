"""`uam smoke`: the smallest graph, two node processes (uam_sim's state_talker, uam_clik's
state_listener) exchanging state messages in a DDS domain of their own."""

from __future__ import annotations

import os
import subprocess

from uam_bringup.running.domain_id import reserved_domain_id

MESSAGES = 200


def smoke(messages: int = MESSAGES, timeout_s: float = 60.0) -> int:
    """The listener's exit code: 0 once it has received `messages` within `timeout_s`."""
    from uam_bringup.running.executables import find_executable  # the ament index: ROS
    with reserved_domain_id() as reservation:
        domain_id = reservation.domain_id
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
        env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
        print(f'uam smoke: ROS_DOMAIN_ID={domain_id}, discovery {env["ROS_AUTOMATIC_DISCOVERY_RANGE"]}')
        listener = subprocess.Popen(
            [find_executable('uam_clik', 'state_listener'), '--ros-args',
             '-p', f'expected:={messages}', '-p', f'timeout_s:={timeout_s}'], env=env)
        talker = subprocess.Popen(
            [find_executable('uam_sim', 'state_talker'), '--ros-args',
             '-p', f'count:={messages}', '-p', 'rate_hz:=1000.0'], env=env)
        try:
            code = listener.wait(timeout=timeout_s + 30)
        finally:
            for process in (listener, talker):
                if process.poll() is None:
                    process.terminate()
                    process.wait(timeout=10)
    print('uam smoke: ' + ('ok' if code == 0 else f'FAILED (state_listener exit {code})'))
    return code
