"""peda: D4MORL regenerated and the PEDA family of offline multi-objective RL agents.

Zhu et al., "Scaling Pareto-Efficient Decision Making via Offline Multi-Objective RL",
ICLR 2023. See README.md for the workflow and docs/ for each stage.
"""

__version__ = "0.1.0"
