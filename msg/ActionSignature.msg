# One action of a PDDL domain as ff reads it (names lower case).
string name
string[] parameters        # names without '?', in order
string[] parameter_types   # per parameter: its type ("object" when untyped; "(either a b)" for a union)
