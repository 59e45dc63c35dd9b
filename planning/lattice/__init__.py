"""The lattice layer of :mod:`planning`: frames, collision models, the samplers, the exact DP.

Modules are moved here by the architecture issue; :mod:`planning.lattice.reachable` holds the
reachable table and the feasibility-preserving sampler.
"""
