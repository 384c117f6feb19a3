"""The six D4MORL environments (``docs/environments.md``), one module each.

Each module declares its environment's task, model edits, behaviour-training settings and
the paper's numbers, and registers it (:func:`peda.envs.registry.register_env`);
:func:`peda.envs.registry.discover` imports them by module name, which is the paper's table
order.
"""
