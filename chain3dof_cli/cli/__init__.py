"""``chain3dof``: the command-line front ends.  Each command parses, calls the library, and
formats; no physics lives here.
"""
