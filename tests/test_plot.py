"""The plot helpers draw the result arrays (checked on the drawn line data), per-step
progress reaches the log, and the progress bar counts the steps."""

import logging

import numpy as np
import pytest

import mortar_contact as mc
from mortar_contact.errors import ContactInputError
from tests.test_patch import P, make_problem

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from mortar_contact import plot  # noqa: E402


def ramped_patch():
    """The patch test of two blocks with the traction P on the top ramped over [0, 1]: the
    contact pressure is P t everywhere and the normal force P t (unit width)."""
    return make_problem(False, history=mc.Ramp(0.0, 1.0))[0]


@pytest.fixture(scope="module")
def steps():
    return ramped_patch().solve_history([0.25, 0.5, 1.0])


def test_contact_profile_draws_the_sorted_pressure_gap_and_analytic_curve(steps):
    c = steps[-1].contact[0]
    fig, ax = plt.subplots()
    plot.contact_profile(c, lambda s: np.full_like(s, P), ax=ax)
    pressure, analytic = ax.get_lines()
    order = np.argsort(c.X[:, 0])
    np.testing.assert_array_equal(pressure.get_xdata(), c.X[order, 0])
    np.testing.assert_array_equal(pressure.get_ydata(), c.pressure[order])
    np.testing.assert_allclose(pressure.get_ydata(), P, rtol=1e-10)  # the patch test
    np.testing.assert_allclose(analytic.get_ydata(), P)
    assert analytic.get_xdata()[[0, -1]].tolist() == [c.X[:, 0].min(), c.X[:, 0].max()]
    (gap,) = fig.axes[1].get_lines()
    np.testing.assert_array_equal(gap.get_ydata(), c.gap[order])
    plt.close(fig)
    with pytest.raises(ContactInputError, match="axis = 2: must be an integer in \\[0, 2\\)"):
        plot.contact_profile(c, axis=2)


def test_force_history_is_the_normal_force_and_its_components(steps):
    fig, ax = plt.subplots()
    plot.force_history(steps, ax=ax, reference=([0.0, 1.0], [0.0, P]))
    line, ref = ax.get_lines()
    np.testing.assert_array_equal(line.get_xdata(), [0.25, 0.5, 1.0])
    np.testing.assert_allclose(line.get_ydata(), P * np.array([0.25, 0.5, 1.0]), rtol=1e-10)
    ax.clear()
    plot.force_history(steps, component=1, ax=ax)
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), P * np.array([0.25, 0.5, 1.0]),
                               rtol=1e-10)  # fmt: skip
    plt.close(fig)
    with pytest.raises(ContactInputError, match="pair = 1: must be an integer in \\[0, 1\\)"):
        plot.force_history(steps, pair=1)
    with pytest.raises(ContactInputError, match="results is empty"):
        plot.force_history([])


def test_convergence_history_one_curve_per_step(steps):
    fig, ax = plt.subplots()
    plot.convergence_history(steps, ax=ax)
    lines = ax.get_lines()
    assert len(lines) == len(steps)
    for line, r in zip(lines, steps, strict=True):
        res = [h["res"] for h in r.history if np.isfinite(h["res"])]
        np.testing.assert_array_equal(line.get_ydata(), np.maximum(res, np.finfo(float).tiny))
    plt.close(fig)


def test_section_keeps_the_nodes_of_a_plane(steps):
    c = steps[-1].contact[0]
    x0 = c.X[3, 0]
    s = plot.section(c, axis=0, value=x0)
    np.testing.assert_array_equal(s.nodes, c.nodes[np.isclose(c.X[:, 0], x0)])
    np.testing.assert_array_equal(s.pressure, c.pressure[np.isclose(c.X[:, 0], x0)])
    with pytest.raises(ContactInputError, match="no slave node .* within"):
        plot.section(c, axis=1, value=5.0)


def test_every_step_logs_its_summary(caplog):
    with caplog.at_level(logging.INFO, logger="mortar_contact.problem"):
        results = ramped_patch().solve_history([0.5, 1.0])
    lines = [r.getMessage() for r in caplog.records if r.name == "mortar_contact.problem"]
    assert len(lines) == 2
    for line, r in zip(lines, results, strict=True):
        n_active = int(r.active[0].sum())
        assert line.startswith(f"step t = {r.load_factor:g}: {r.newton_iterations} Newton")
        assert f"{n_active} active slave nodes" in line


def test_progress_bar_counts_the_steps(capsys):
    pytest.importorskip("tqdm")
    ramped_patch().solve_history([0.5, 1.0], progress=True)
    err = capsys.readouterr().err
    assert "2/2" in err and "load steps" in err
