"""Motion of the arm: the motion model (``model``: joint profiles and Motion, the minimum-jerk
move written once), sampled trajectories and their files (``trajectory``), the registry of
named motions (``demos``), the forward-dynamics simulation under a controller
(``simulation``), and the pymunk cross-check (``pymunk_check``).
"""
