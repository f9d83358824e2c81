"""The symbolic derivation, following the memo's plan of action: kinematics (where each
particle is), energy (v^2, kinetic energy by integration, potential energy), Euler-Lagrange
per body, and the whole arm with every step kept; with the memo's notation for showing it.
"""
