# MODT: Decision Transformer on the preference-weighted RTG only, no preference input.
method_rules("modt", sources=["methods/dt.py"], gpu=True)
