# CQL(P): conservative Q-learning, state with the preference, reward w . r.
method_rules("cql_p", sources=["methods/cql.py"])
