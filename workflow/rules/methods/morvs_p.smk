# MORvS(P): RvS MLP on [state, preference] and the average vector RTG.
method_rules("morvs_p", sources=["methods/rvs.py"])
