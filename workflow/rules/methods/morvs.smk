# MORvS: RvS MLP on the state and the average vector RTG, no preference input.
method_rules("morvs", sources=["methods/rvs.py"])
