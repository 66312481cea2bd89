"""The slave / master mesh-size ratio of a solved step and the warning for a finer slave."""

import logging

import numpy as np
import pytest

import mortar_contact as mc
from mortar_contact.resolution import SLAVE_FINER_WARNING, size_ratio


def test_size_ratio_of_uniform_lines():
    """Slave nodes every 0.1, master nodes every 0.25 on the same line: every node's mean
    segment length is its spacing, so the median ratio is 0.4 exactly; only active nodes
    count, and none active gives nan."""
    xs = np.stack([np.linspace(0, 1, 11), np.zeros(11)], axis=1)
    xm = np.stack([np.linspace(0, 1, 5), np.full(5, 1e-3)], axis=1)
    active = np.zeros(11, dtype=bool)
    active[2:9] = True
    r = size_ratio(np.full(11, 0.1), np.full(5, 0.25), xs, xm, active)
    assert r == pytest.approx(0.4, rel=1e-14)
    # the master sizes are read at the nearest master node of each active slave node
    h_m = np.array([1.0, 1.0, 0.5, 1.0, 1.0])  # node 2 at x = 0.5
    only_middle = np.zeros(11, dtype=bool)
    only_middle[[4, 5, 6]] = True  # x = 0.4, 0.5, 0.6: all nearest to master node 2
    assert size_ratio(np.full(11, 0.1), h_m, xs, xm, only_middle) == pytest.approx(0.2)
    assert np.isnan(size_ratio(np.full(11, 0.1), h_m, xs, xm, np.zeros(11, dtype=bool)))


def _hertz2d(h_slave, h_master):
    from examples import hertz2d

    cyl, _ = mc.meshing.hertz2d_meshes(h_slave)
    _, block = mc.meshing.hertz2d_meshes(h_master)
    problem, _, _ = hertz2d.build_problem(cyl, block, "alm")
    return problem


def test_finer_slave_is_reported_and_warned_once(caplog):
    """Hertz cylinder, slave (h 0.125) twice as fine as the master (h 0.25) in the zone:
    ratio about 1/2, one warning for the pair over two load steps; matched meshes: a
    ratio about 1 and no warning."""
    problem = _hertz2d(0.125, 0.25)
    with caplog.at_level(logging.WARNING, logger="mortar_contact.problem"):
        half = problem.solve(0.5)
        full = problem.solve(1.0)
    for r in (half, full):
        assert 0.4 < r.size_ratio[0] < 0.6
    warned = [m for m in caplog.messages if "times the size of the master facets" in m]
    assert len(warned) == 1 and "'cyl_contact'" in warned[0]

    caplog.clear()
    matched = _hertz2d(0.25, 0.25)
    with caplog.at_level(logging.WARNING, logger="mortar_contact.problem"):
        r = matched.solve()
    assert 0.8 < r.size_ratio[0] < 1.25 and r.size_ratio[0] > SLAVE_FINER_WARNING
    assert not [m for m in caplog.messages if "master facets" in m]


def test_no_active_node_gives_nan_and_no_warning(caplog, monkeypatch):
    """The cylinder lifted off the block: no active slave node, ratio nan, nothing
    logged."""
    from examples import hertz2d

    monkeypatch.setattr(hertz2d, "APPROACH", -0.5)
    problem = _hertz2d(0.125, 0.25)
    with caplog.at_level(logging.WARNING, logger="mortar_contact.problem"):
        r = problem.solve()
    assert not r.active[0].any() and np.isnan(r.size_ratio[0])
    assert not [m for m in caplog.messages if "master facets" in m]
