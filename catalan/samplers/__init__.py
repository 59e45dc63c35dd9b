"""Random objects: the exactly uniform sampler of every family, and Parque's biased sampler.

- :mod:`~catalan.samplers.uniform`: :func:`~catalan.sample` and :func:`~catalan.sample_array`,
  exactly uniform by the cycle lemma.
- :mod:`~catalan.samplers.biased`: :func:`~catalan.sample_lukasiewicz`, the paper's biased
  sampler of Lukasiewicz words (ordered trees), step by step (:class:`~catalan.LukasiewiczState`)
  or in numpy batches.

>>> from catalan.samplers import sample
>>> sample("dyck_path", 4, rng=1).size
4
"""

from catalan.samplers.biased import LukasiewiczState, sample_lukasiewicz
from catalan.samplers.uniform import sample, sample_array

__all__ = ["LukasiewiczState", "sample", "sample_array", "sample_lukasiewicz"]
