"""One module per engine, each run by ``worker.py`` in its own process.

An engine module defines:

- ``METHOD``: one line, the integrator and what it solves (``"symplectic Euler, hand-written spring kernel"``).
- ``SAME_MATH``: True when it runs ``scene.reference_step``'s math (its motion must match the reference);
  False for another method (XPBD, VBD, PBD), compared on the drape.
- ``THREADS``: how many CPU threads it computes on (a string: ``"1"``, ``"2 (numba)"``).
- ``substeps(n) -> int``: substeps per 1/60 s frame it needs to stay stable on the n x n scene.
- ``make(scene, dt) -> simulation`` with ``simulation.step()`` (one substep of dt) and
  ``simulation.positions() -> (P, 3) float64 ndarray`` in the scene's particle order, z up.
- ``versions() -> dict``: package versions it ran on.

Importing the module may fail (package missing, no wheel for this machine): the driver reports why.
"""
