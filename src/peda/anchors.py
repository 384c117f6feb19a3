"""The paper's published numbers, for comparison (Zhu et al. 2023, Tables 1-2, High-H).

Our behaviour policies are our own, so absolute hypervolumes differ from the paper's; what
carries over is a method's hypervolume as a share of its own behaviour policy's (B), and B
itself as a share of the paper's B (same environments, reference point 0).
"""

from __future__ import annotations

#: Row scales the paper prints its hypervolumes with.
HV_SCALE = {"MO-Ant-v2": 1e6, "MO-HalfCheetah-v2": 1e6, "MO-Walker2d-v2": 1e6,
            "MO-Hopper-v2": 1e7, "MO-Hopper-v3": 1e10, "MO-Swimmer-v2": 1e4}
#: Row scales of the paper's sparsity tables (lower is better).
SPARSITY_SCALE = {"MO-Ant-v2": 1e4, "MO-HalfCheetah-v2": 1e4, "MO-Walker2d-v2": 1e4,
                  "MO-Hopper-v2": 1e5, "MO-Hopper-v3": 1e5, "MO-Swimmer-v2": 1.0}

_COLUMNS = ("B", "MODT(P)", "MORvS(P)", "BC(P)", "CQL(P)", "MODT", "MORvS", "BC", "CQL")
_EXPERT = {
    "MO-Ant-v2": (6.32, 6.21, 6.41, 4.88, 5.76, 5.52, 5.52, 0.84, 3.52),
    "MO-HalfCheetah-v2": (5.79, 5.73, 5.78, 5.54, 5.63, 5.59, 4.19, 1.53, 3.78),
    "MO-Hopper-v2": (2.09, 2.00, 2.02, 1.23, 0.33, 1.68, 1.73, 0.28, 0.02),
    "MO-Hopper-v3": (3.73, 3.38, 3.42, 2.29, 0.78, 1.05, 2.53, 0.06, 0.00),
    "MO-Swimmer-v2": (3.25, 3.15, 3.24, 3.21, 3.22, 2.49, 3.19, 1.68, 2.08),
    "MO-Walker2d-v2": (5.21, 4.89, 5.14, 3.74, 3.21, 0.65, 5.10, 0.07, 0.82),
}
_AMATEUR = {
    "MO-Ant-v2": (5.61, 5.92, 6.07, 4.37, 5.62, 4.88, 4.37, 2.34, 2.80),
    "MO-HalfCheetah-v2": (5.68, 5.69, 5.77, 5.46, 5.54, 5.51, 4.66, 2.92, 4.41),
    "MO-Hopper-v2": (1.97, 1.81, 1.76, 1.35, 1.64, 1.54, 1.57, 0.01, 0.00),
    "MO-Hopper-v3": (3.09, 1.04, 2.77, 2.42, 0.59, 1.64, 1.30, 0.03, 0.10),
    "MO-Swimmer-v2": (2.11, 1.67, 2.79, 2.82, 1.69, 0.96, 2.93, 0.46, 0.74),
    "MO-Walker2d-v2": (4.99, 3.10, 4.98, 3.42, 1.78, 3.76, 4.32, 0.91, 0.76),
}


def paper_hypervolume(env_id: str, quality: str = "expert", column: str = "B") -> float:
    """The paper's mean hypervolume (unscaled) for an environment, quality and column."""
    table = {"expert": _EXPERT, "amateur": _AMATEUR}[quality]
    return table[env_id][_COLUMNS.index(column)] * HV_SCALE[env_id]
