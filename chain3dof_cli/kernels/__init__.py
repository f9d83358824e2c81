"""Straight-line numeric code generated from the derivation (``make generate``): the
pure-Python kernel of the single-state query, and the same arithmetic in C for batches.
"""
