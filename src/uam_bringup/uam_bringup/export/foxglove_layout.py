"""The Foxglove layout of config/foxglove/uam.json, built with foxglove-sdk's typed layout API
(`foxglove.layouts`, the SDK's generated model of Foxglove's layout format), for a bag from
`uam export` and for a live run (`uam run --live`; docs/viewing.md).

Left: a 3D panel in `world` with the robot (its URDF from /robot_description, placed by /tf), the
end-effector's pose and reference, and the desired path and trace (uam/markers). Right, stacked:
the true end-effector error (uam/ee_error: the plant's end-effector less its reference, x and z),
the CLIK's estimate of it (clik_status.error_norm, from the measured base: noisier), the thrust,
the arm's joint angles, and a Publish panel that pushes the end-effector (/uam/impulse, live only).
Every topic it names is one the live view serves (uam_sim.recording.live.SERVED, TAKEN).
`uam layout` prints it; a test keeps the shipped file equal to it.
"""

from __future__ import annotations

import json

import foxglove.layouts as fl

from uam_sim import topics as contract
from uam_sim.models.planar.urdf import WORLD

PUSH = {'start': 0.0, 'duration': 0.2, 'peak': 12.0, 'direction': 3.141592653589793, 'profile': 'triangular'}


TRUE_ERROR = 'end-effector error [m], true (plant)'
ESTIMATED_ERROR = "CLIK's estimate of the error norm [m] (measured base, noisy)"


def _plot(title: str, *series: tuple[str, str]) -> fl.SplitItem:
    """A plot panel of (label, message path) series against their header stamps."""
    paths = [fl.PlotSeries(value=path, label=label, timestamp_method='headerStamp') for label, path in series]
    return fl.SplitItem(content=fl.PlotPanel(title=title, config=fl.PlotConfig(paths=paths)))


ROBOT_LAYER = 'uam-urdf'


def layout() -> fl.Layout:
    robot = fl.BaseRendererUrdfLayerSettings(instance_id=ROBOT_LAYER, layer_id='foxglove.Urdf', label='uam',
                                             source_type='topic', topic=contract.ROBOT_DESCRIPTION.bag_name,
                                             visible=True)
    poses: dict[str, fl.BaseRendererTopicSettings] = {
        contract.EE_POSE.bag_name: fl.BaseRendererPoseTopicSettings(visible=True, type='axis', axis_scale=0.05),
        contract.EE_POSE_REFERENCE.bag_name: fl.BaseRendererPoseTopicSettings(visible=True, type='arrow',
                                                                              color='#1ea7fd'),
        contract.MARKERS.bag_name: fl.BaseRendererRosMarkerTopicSettings(visible=True)}
    scene = fl.ThreeDeePanel(title='x-z plane', config=fl.ThreeDeeConfig(
        follow_tf=WORLD, fixed_frame=WORLD, layers={ROBOT_LAYER: robot}, topics=poses))
    state, status, thrust = contract.STATE.bag_name, contract.CLIK_STATUS.bag_name, contract.THRUST.bag_name
    error = contract.EE_ERROR.bag_name
    plots = [_plot(TRUE_ERROR, ('x', f'{error}.vector.x'), ('z', f'{error}.vector.z')),
             _plot(ESTIMATED_ERROR, ('|e| estimated', f'{status}.error_norm')),
             _plot('thrust U1 [N], U2 [N m]', ('U1', f'{thrust}.actuation[0]'), ('U2', f'{thrust}.actuation[1]')),
             _plot('joint angles [rad]', ('q1', f'{state}.q[0]'), ('q2', f'{state}.q[1]')),
             fl.SplitItem(content=fl.PublishPanel(title='push the end-effector (live)', config=fl.PublishConfig(
                 topic_name=contract.IMPULSE.bag_name, datatype=contract.IMPULSE.msgtype.replace('/msg/', '/'),
                 button_text='push', advanced_view=True, value=json.dumps(PUSH))))]
    return fl.Layout(content=fl.SplitContainer(direction='row', items=[
        fl.SplitItem(proportion=3, content=scene),
        fl.SplitItem(proportion=2, content=fl.SplitContainer(direction='column', items=plots))]))


def layout_json() -> str:
    """The layout as the file holds it: indented JSON, one trailing newline."""
    return json.dumps(json.loads(layout().to_json()), indent=2) + '\n'
