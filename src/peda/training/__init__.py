"""The trainer's parts besides its loop (:mod:`peda.train`), one concern a module:

* :mod:`peda.training.inputs`: the device, the torch threads, and the dataset and RTG
  regressor a run trains on, checked against each other;
* :mod:`peda.training.checkpoint`: the resume state of a run and of a seed-stacked run;
* :mod:`peda.training.export`: the loss log and the policy artifact (docs/methods.md
  "Policy artifact");
* :mod:`peda.training.seeds`: several seeds in one process, seed-stacked where the method
  allows;
* :mod:`peda.training.cli`: ``peda train``.
"""
