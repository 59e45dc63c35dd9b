"""Lattice paths in a frame: collision models, path classes, the sampler, encodings, the exact
dynamic programme and the objective f(alpha)."""
