# BC: MLP on the last 20 states.
method_rules("bc", sources=["methods/bc.py"])
