"""Motion of the arm: trajectories (files and smooth profiles), the named demo motions, the
forward-dynamics simulation under a controller, and the pymunk cross-check.
"""
