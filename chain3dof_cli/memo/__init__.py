"""AI Memo 478's printed equations, transcribed once as data, and the errata that amend them.
"""
