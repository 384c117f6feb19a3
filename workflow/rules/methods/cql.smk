# CQL: conservative Q-learning on the state, reward w . r with the trajectory's w.
method_rules("cql", sources=["methods/cql.py"])
