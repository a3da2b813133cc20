"""Array type aliases with the shapes and dtypes fixed at the library boundary."""

import numpy as np
import numpy.typing as npt

Vec3Array = npt.NDArray[np.float64]
"""Vectors, shape (N, 3), C-contiguous float64."""

FloatArray = npt.NDArray[np.float64]
"""Scalars per element, shape (N,), float64."""

IndexArray = npt.NDArray[np.int32]
"""Indices, shape (N,) or (N, k), int32."""


def frozen(array: npt.ArrayLike, dtype: type) -> np.ndarray:
    """Return a C-contiguous copy of ``array`` with ``dtype`` that cannot be written to."""
    out = np.array(array, dtype=dtype, order="C", copy=True)
    out.flags.writeable = False
    return out
