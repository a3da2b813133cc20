"""The axis change of Y-up formats (glTF, Alembic)."""

import numpy as np

AXES_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
"""Z-up world to Y-up formats: (x, y, z) -> (x, z, -y), a proper rotation."""
