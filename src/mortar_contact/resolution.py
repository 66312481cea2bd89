"""Mesh-size ratio of a contact pair over its active zone.

The multipliers live on the slave mesh, so the nodal pressure resolves what the slave sees
of the master, including the kinks of the deformed master's facets. A slave finer than its
master shows the master's node spacing as a pressure oscillation (measured in
``docs/usage.md``: Hertz cylinder, slave 4 x finer, e_L2 7.75 % against 1.57 % matched;
sphere on tetrahedra, slave 2 x finer, 15.7 % against 4.29 %). The ratio below tells a
user which case a solved step is in; it costs one nearest-node query per step.
"""

from __future__ import annotations

import numpy as np

#: slave / master size below which a solved step logs a warning: a slave 1.5 times finer
#: than its master (2D 2 x finer: e_L2 4.52 % against 1.57 % matched)
SLAVE_FINER_WARNING = 2.0 / 3.0


def size_ratio(
    h_slave: np.ndarray,
    h_master: np.ndarray,
    x_slave: np.ndarray,
    x_master: np.ndarray,
    active: np.ndarray,
) -> float:
    r"""Median over the active slave nodes j of :math:`h_s(j) / h_m(k(j))`.

    ``h_slave`` (n_s,), ``h_master`` (n_m,): the local mesh size at each node (mean length
    of the segments, or mean edge length of the facets, that meet there); ``x_slave``
    (n_s, dim), ``x_master`` (n_m, dim): nodal coordinates in the current configuration;
    ``active`` (n_s,) bool. :math:`k(j)` is the master node nearest to slave node j.
    Below 1 the slave is finer than the master where the surfaces touch. ``nan`` when no
    slave node is active.
    """
    active = np.asarray(active, dtype=bool)
    if not active.any() or x_master.shape[0] == 0:
        return float("nan")
    from scipy.spatial import cKDTree

    _, nearest = cKDTree(x_master).query(x_slave[active])
    return float(np.median(h_slave[active] / h_master[nearest]))
