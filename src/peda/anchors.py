"""The paper's published numbers, for comparison (Zhu et al. 2023, Tables 1-2, High-H).

Our behaviour policies are our own, so absolute hypervolumes differ from the paper's; what
carries over is a method's hypervolume as a share of its own behaviour policy's (B), and B
itself as a share of the paper's B (same environments, reference point 0). Each
environment's module declares its numbers and scales (:func:`peda.envs.registry.register_env`);
this module reads them.
"""

from __future__ import annotations

from peda.envs.registry import ENVS, PAPER_COLUMNS, discover, get_spec

discover()
#: Row scales the paper prints its hypervolumes with.
HV_SCALE = {env_id: spec.hv_scale for env_id, spec in ENVS.items()}
#: Row scales of the paper's sparsity tables (lower is better).
SPARSITY_SCALE = {env_id: spec.sparsity_scale for env_id, spec in ENVS.items()}


def has_paper_numbers(env_id: str, quality: str = "expert") -> bool:
    """Whether the paper reports ``env_id`` on ``quality`` data."""
    return quality in get_spec(env_id).paper_hypervolume


def paper_hypervolume(env_id: str, quality: str = "expert", column: str = "B") -> float:
    """The paper's mean hypervolume (unscaled) for an environment, quality and column."""
    spec = get_spec(env_id)
    if quality not in spec.paper_hypervolume:
        raise ValueError(f"the paper reports no {quality} hypervolume for {env_id}")
    return spec.paper_hypervolume[quality][PAPER_COLUMNS.index(column)] * spec.hv_scale
