# The basic agent: world model, abilities, blackboard, and the SWI-Prolog foreign library.
