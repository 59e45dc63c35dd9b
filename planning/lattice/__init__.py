"""Lattice paths in a frame: collision models, path classes, the sampler, encodings, the exact
dynamic programme, the objective f(alpha), and the reachable set with its feasibility-preserving
sampler (:mod:`planning.lattice.reachable`) and the uniform feasible sampler
(:mod:`planning.lattice.uniform`)."""
