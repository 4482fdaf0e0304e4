"""`uam score --plot`: every figure of a run, the error figure's claim, threshold and settling
lines, and log axes whose ticks read as numbers."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from test_scoring import synthetic_bag  # noqa: F401   (the fixture)

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.analysis.figures import error_figure, legible_log_axis, run_figures
from uam_bringup.analysis.score import score_recording


def test_every_figure_of_a_run_is_written(synthetic_bag, tmp_path):  # noqa: F811
    recording = read_recording(synthetic_bag)
    written = run_figures(recording, score_recording(recording), tmp_path, log=True)
    assert [path.name for path in written] == ['synthetic_error.png', 'synthetic_components.png',
                                               'synthetic_plane.png', 'synthetic_states.png']
    assert all(path.stat().st_size > 10_000 for path in written)


def test_the_error_figure_draws_the_bounds(synthetic_bag, tmp_path, monkeypatch):  # noqa: F811
    # The synthetic run: threshold 5 mm, band 0.1 mm, one impulse at 1.5 s that settles after
    # 0.2 s * ln(100) (its error decays from 10 mm with tau 0.2 s).
    recording = read_recording(synthetic_bag)
    score = score_recording(recording)
    kept = {}
    monkeypatch.setattr(plt, 'close', lambda fig: kept.setdefault('fig', fig))
    error_figure(recording, score, tmp_path / 'e.png', log=True)
    ax = kept['fig'].axes[0]
    labels = {line.get_label(): line for line in ax.get_lines()}
    assert labels['threshold 5 mm'].get_ydata()[0] == pytest.approx(5.0)
    assert labels['settling band 0.1 mm'].get_ydata()[0] == pytest.approx(0.1)
    settled = labels['inside the band from here'].get_xdata()[0]
    assert settled == pytest.approx(1.5 + score.impulses[0].settling_time) and 2.4 < settled < 2.5
    assert ax.get_yscale() == 'log' and ax.get_ylim()[0] == pytest.approx(1e-3)


def test_log_ticks_read_as_numbers():
    fig, ax = plt.subplots()
    ax.plot([0.5, 200.0], [1, 2])
    legible_log_axis(ax, 'x')
    fig.canvas.draw()
    shown = [label.get_text() for label in ax.get_xticklabels() if label.get_text()]
    assert {'1', '2', '5', '10', '100'} <= set(shown) and not any('10^' in text or '$' in text for text in shown)
    plt.close(fig)
    assert np.isfinite(ax.get_xlim()).all()
