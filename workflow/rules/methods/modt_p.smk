# MODT(P): Decision Transformer with the preference in every token (the GPU method).
method_rules("modt_p", sources=["methods/dt.py"], gpu=True)
