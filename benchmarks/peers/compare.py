"""Do the engines compute the same motion? Positions every 10 frames against the NumPy reference.

Engines running the reference math (``SAME_MATH``) must match it particle by particle while the motion is
still deterministic in practice: through the fall and the first 8 frames of contact (frame 20). Later the
cloth buckles over the sphere and round-off (or clothsim's swept contact, which puts a particle on the
tangent plane where it hit rather than on the nearest surface point) grows into visibly different folds,
so from then on, and for engines of another method (XPBD, VBD, PBD), the drape is compared instead:
the mean and top height of the cloth at the last frame.
"""

import numpy as np

MATCH_FRAME = 20
MATCH_TOLERANCE = 1e-4  # m, largest particle distance at MATCH_FRAME
MEAN_TOLERANCE = 0.02  # m, mean height at the last frame
TOP_TOLERANCE = 0.01  # m, top height at the last frame (the cloth resting on the sphere's top)


def compare(positions: np.ndarray, reference: np.ndarray, every: int, same_math: bool) -> dict:
    """Compare (K, P, 3) snapshots with the reference's; return the measures and whether each check passed."""
    k = min(len(positions), len(reference))
    gaps = np.linalg.norm(positions[:k] - reference[:k], axis=2).max(axis=1)
    last, ref = positions[k - 1], reference[k - 1]
    result = {
        "frames": [i * every for i in range(k)],
        "largest_gap": gaps.tolist(),
        "mean_z": float(last[:, 2].mean()),
        "mean_z_reference": float(ref[:, 2].mean()),
        "top_z": float(last[:, 2].max()),
        "top_z_reference": float(ref[:, 2].max()),
    }
    drape = (abs(result["mean_z"] - result["mean_z_reference"]) < MEAN_TOLERANCE
             and abs(result["top_z"] - result["top_z_reference"]) < TOP_TOLERANCE)  # fmt: skip
    result["drape_agrees"] = bool(drape and np.isfinite(last).all())
    if same_math:
        result["match_gap"] = float(gaps[MATCH_FRAME // every])
        result["matches"] = result["match_gap"] < MATCH_TOLERANCE
    return result
