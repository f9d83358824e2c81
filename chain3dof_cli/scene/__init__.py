"""Pictures of the arm in motion: the meshcat 3-D scene recorded without a server, and the
torque chart drawn in step with it.
"""
