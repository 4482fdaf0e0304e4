"""The Python API through the node graph (uam_bringup.run(..., in_process=False)): the launcher's
run gives the DataFrames and the score of the in-process run, to the last bit."""

from __future__ import annotations

import pandas

import uam_bringup


def test_a_graph_run_equals_the_in_process_run(tmp_path):
    # The launcher takes a DDS domain of its own (uam_bringup.running.domain_id), as for `uam run`.
    short = ['trajectory.t_path=0.3', 'trajectory.t_post=0.1']
    graph = uam_bringup.run('fig12_acc', short, seed=5, in_process=False, out=tmp_path / 'graph')
    in_process = uam_bringup.run('fig12_acc', short, seed=5, out=tmp_path / 'in_process')
    assert graph.bag == tmp_path / 'graph' and (tmp_path / 'graph.logs').is_dir()
    assert graph.score.status == 'completed' and graph.score.phases == in_process.score.phases
    for topic, data in in_process.topics.items():
        pandas.testing.assert_frame_equal(graph.topics[topic], data, obj=topic)
