# BC(P): MLP on the last 20 states with the preference appended.
method_rules("bc_p", sources=["methods/bc.py"])
