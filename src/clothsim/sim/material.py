"""Cloth materials in SI units, and their mapping onto the spring network of a grid.

A ``Material`` holds what a textile lab measures: areal density, the orthotropic plane-stress membrane
stiffness (warp, weft, shear, Poisson ratio) and the bending rigidity along warp, diagonal and weft.
The warp is the first material axis (grid index i, x before rotation), the weft the second.

Membrane convention (Voigt, on Green strain ``e = (G11, G22, gamma = 2 G12)``): the energy per unit rest
area is ``W = e^T C e / 2`` [J/m^2] with the plane-stress orthotropic matrix

    nu_21 = nu_12 E2 / E1,   D = 1 - nu_12 nu_21 > 0,
    C = [[E1 / D, nu_12 E2 / D, 0], [nu_12 E2 / D, E2 / D, 0], [0, 0, G]]   [N/m]

where ``E1 = stretch[0]``, ``E2 = stretch[1]`` (uniaxial tensile stiffness E h [N/m]), ``G = shear``
(G h [N/m]) and ``nu_12 = poisson`` (weft contraction under a warp load).

Measured data (Wang, O'Brien, Ramamoorthi 2011, "Data-driven elastic models for cloth", ACM TOG 30(4))
give the stress law ``s11 = 2 c11 G11 + 2 c12 G22``, ``s22 = 2 c12 G11 + 2 c22 G22``, ``s12 = c33 G12``,
i.e. ``W = c11 G11^2 + 2 c12 G11 G22 + c22 G22^2 + c33 G12^2``, hence
``C = [[2 c11, 2 c12, 0], [2 c12, 2 c22, 0], [0, 0, c33 / 2]]``; ``Material.from_measured`` converts it
to the keys above exactly (the round trip reproduces C to round-off).

Bending: ``B(phi) = a + b cos(2 phi) + c cos(4 phi)`` [N*m] for a bend whose curvature direction makes
angle phi with the warp (phi = 0: a warp strip bends, the fold line runs along the weft), through
``B(0) = bend[0]`` (warp), ``B(45 deg) = bend[1]`` (diagonal) and ``B(90 deg) = bend[2]`` (weft).
"""

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from clothsim.core.types import FloatArray
from clothsim.geometry.stencil import SpringClass

STANDARD_GRAVITY = 9.81  # g of the ASTM D1388 bending length [m/s^2]
BEND_REFERENCE_ANGLE = 0.1  # theta_ref: turn per cell at which bend springs match the continuum [rad]
BENDING_DIRECTIONS = ("warp", "diagonal", "weft")


def _pair(value, name: str, unit: str) -> tuple[float, float]:
    """Expand one value to (v, v), or pass a (warp, weft) pair through, as floats."""
    values = np.atleast_1d(np.asarray(value, dtype=np.float64)).ravel()
    if len(values) == 1:
        values = np.repeat(values, 2)
    if len(values) != 2:
        raise ValueError(f"{name} must be one value or (warp, weft) [{unit}], got {value!r}")
    return float(values[0]), float(values[1])


def _triple(value, name: str, unit: str) -> tuple[float, float, float]:
    """Expand B to (B, B, B) and (warp, weft) to (warp, (warp + weft) / 2, weft), as floats."""
    values = np.atleast_1d(np.asarray(value, dtype=np.float64)).ravel()
    if len(values) == 1:
        values = np.repeat(values, 3)
    elif len(values) == 2:
        values = np.array([values[0], 0.5 * (values[0] + values[1]), values[1]])
    if len(values) != 3:
        raise ValueError(f"{name} must be one value, (warp, weft) or (warp, diagonal, weft) [{unit}], got {value!r}")
    return float(values[0]), float(values[1]), float(values[2])


def _bend_coefficients(bend: tuple[float, float, float]) -> tuple[float, float, float]:
    """Return (a, b, c) of ``B(phi) = a + b cos 2phi + c cos 4phi`` through warp, diagonal, weft [N*m]."""
    warp, diagonal, weft = bend
    return (warp + 2.0 * diagonal + weft) / 4.0, (warp - weft) / 2.0, (warp - 2.0 * diagonal + weft) / 4.0


@dataclass(frozen=True)
class Material:
    """An orthotropic cloth: membrane, bending and air damping, in SI units.

    ``stretch`` may be given as one value (isotropic) and ``bend`` as one value B (all three are B) or
    as (warp, weft) (diagonal = (warp + weft) / 2); both are stored as full tuples of floats.

    Attributes:
        density: Areal density rho_A [kg/m^2].
        stretch: Uniaxial tensile stiffness (E_warp h, E_weft h) [N/m].
        shear: In-plane shear stiffness G h [N/m].
        poisson: nu_12, contraction of the weft under a warp load [-]; needs
            ``D = 1 - poisson^2 stretch[1] / stretch[0] > 0``.
        bend: Bending rigidity (warp, diagonal, weft) [N*m].
        damping: Mass-proportional air damping, force ``-damping * m * v`` [1/s].
    """

    density: float
    stretch: tuple[float, float]
    shear: float
    poisson: float
    bend: tuple[float, float, float]
    damping: float = 0.5

    def __post_init__(self):
        # normalise the shorthands, then validate once
        object.__setattr__(self, "stretch", _pair(self.stretch, "stretch", "N/m"))
        object.__setattr__(self, "bend", _triple(self.bend, "bend", "N*m"))
        for name in ("density", "shear", "poisson", "damping"):
            object.__setattr__(self, name, float(getattr(self, name)))
        fields = {
            "density": ("kg/m^2", (self.density,)),
            "stretch": ("N/m", self.stretch),
            "shear": ("N/m", (self.shear,)),
            "poisson": ("-", (self.poisson,)),
            "bend": ("N*m", self.bend),
            "damping": ("1/s", (self.damping,)),
        }
        for name, (unit, values) in fields.items():
            if not all(math.isfinite(v) for v in values):
                raise ValueError(f"{name} must be finite [{unit}], got {values}")
        if self.density <= 0.0:
            raise ValueError(f"density must be > 0 [kg/m^2], got {self.density}")
        for name in ("stretch", "shear", "bend", "damping"):
            unit, values = fields[name]
            if min(values) < 0.0:
                raise ValueError(f"{name} must be >= 0 [{unit}], got {values}")
        warp, weft = self.stretch
        if self.poisson != 0.0 and not (warp > 0.0 and self.poisson**2 * weft < warp):
            raise ValueError(
                "poisson [-] needs D = 1 - poisson^2 stretch_weft / stretch_warp > 0 "
                f"(got poisson = {self.poisson}, stretch = {self.stretch} [N/m])"
            )
        # the interpolant a + b cos 2phi + c cos 4phi = (a - c) + b x + 2 c x^2 on x = cos 2phi in [-1, 1]
        a, b, c = _bend_coefficients(self.bend)
        if c > 0.0 and abs(b) < 4.0 * c and a - c - b * b / (8.0 * c) < -1e-12 * max(self.bend):
            raise ValueError(
                f"bend {self.bend} [N*m]: B(phi) = a + b cos 2phi + c cos 4phi turns negative between warp and weft; "
                "raise the diagonal rigidity"
            )

    @classmethod
    def from_measured(
        cls,
        density: float,
        c11: float,
        c22: float,
        c12: float,
        c33: float,
        bend_warp: float,
        bend_diag: float,
        bend_weft: float,
        *,
        damping: float = 0.5,
    ) -> "Material":
        """Build a material from the coefficients of Wang, O'Brien, Ramamoorthi 2011.

        With ``C11 = 2 c11``, ``C22 = 2 c22``, ``C12 = 2 c12``, ``C33 = c33 / 2`` (module docstring):
        ``stretch = (C11 - C12^2 / C22, C22 - C12^2 / C11)``, ``poisson = C12 / C22``, ``shear = C33``,
        which ``membrane_matrix`` maps back to C exactly.

        Args:
            density: Areal density [kg/m^2].
            c11: Warp coefficient of the source's stress law [N/m], > 0.
            c22: Weft coefficient [N/m], > 0.
            c12: Coupling coefficient [N/m], ``c12^2 < c11 c22``.
            c33: Shear coefficient [N/m].
            bend_warp: Bending rigidity of a warp strip [N*m].
            bend_diag: Bending rigidity at 45 degrees [N*m].
            bend_weft: Bending rigidity of a weft strip [N*m].
            damping: Air damping [1/s].

        Raises:
            ValueError: The membrane coefficients are not positive definite, or a field is invalid.
        """
        if not (c11 > 0.0 and c22 > 0.0 and c12 * c12 < c11 * c22):
            raise ValueError(
                f"measured membrane needs c11 > 0, c22 > 0 and c12^2 < c11 c22 [N/m], got c11 = {c11}, "
                f"c22 = {c22}, c12 = {c12}"
            )
        big11, big22, big12 = 2.0 * c11, 2.0 * c22, 2.0 * c12
        return cls(
            density=density,
            stretch=(big11 - big12 * big12 / big22, big22 - big12 * big12 / big11),
            shear=0.5 * c33,
            poisson=big12 / big22,
            bend=(bend_warp, bend_diag, bend_weft),
            damping=damping,
        )

    def membrane_matrix(self) -> np.ndarray:
        """Return the Voigt plane-stress matrix C on ``(G11, G22, 2 G12)`` [N/m], shape (3, 3)."""
        warp, weft = self.stretch
        if self.poisson == 0.0:
            return np.diag([warp, weft, self.shear])
        d = 1.0 - self.poisson**2 * weft / warp
        coupling = self.poisson * weft / d
        return np.array([[warp / d, coupling, 0.0], [coupling, weft / d, 0.0], [0.0, 0.0, self.shear]])

    def bending_rigidity(self, phi: npt.ArrayLike) -> FloatArray:
        """Return ``B(phi) = a + b cos(2 phi) + c cos(4 phi)`` [N*m], phi from the warp [rad], shape of phi."""
        a, b, c = _bend_coefficients(self.bend)
        phi = np.asarray(phi, dtype=np.float64)
        return a + b * np.cos(2.0 * phi) + c * np.cos(4.0 * phi)

    def bending_length(self, direction: str = "warp") -> float:
        """Return the bending length ``c = (B / (rho_A g))^(1/3)`` [m], g = 9.81 m/s^2.

        This is the ASTM D1388 (Peirce cantilever) bending length: a strip of length 2c clamped
        horizontally droops to a chord angle of 41.5 degrees.

        Args:
            direction: "warp", "diagonal" or "weft": which strip bends.
        """
        if direction not in BENDING_DIRECTIONS:
            raise ValueError(f"direction must be one of {BENDING_DIRECTIONS}, got {direction!r}")
        rigidity = self.bend[BENDING_DIRECTIONS.index(direction)]
        return (rigidity / (self.density * STANDARD_GRAVITY)) ** (1.0 / 3.0)


def spring_stiffness(
    material: Material,
    offsets: npt.ArrayLike,
    spring_class: npt.ArrayLike,
    spacing: tuple[float, float],
) -> FloatArray:
    """Return the spring constants [N/m] that give a rectangular grid the material's stiffness.

    The grid has spacing (hx, hy) [m], i along the warp, and one spring of each offset per cell of
    area ``A = hx hy``. A spring of rest vector ``(di hx, dj hy)``, length l and direction n stores
    ``k (l n.E.n)^2 / 2`` under a small strain E, so it adds ``k l^2 n_a n_b n_c n_d / A`` to the
    membrane tensor C_abcd (Voigt: C1111 = C11, C2222 = C22, C1122 = C12, C1212 = C33).

    SHEAR (both diagonals of every cell, ``l^2 = hx^2 + hy^2``): together they give
    ``C1212 = C1122 = 2 k hx^2 hy^2 / (l^2 A)``, so ``C1212 = shear`` needs

        k_shear = shear (hx^2 + hy^2) / (2 hx hy)

    and they also add ``C1111 = shear hx^2 / hy^2``, ``C2222 = shear hy^2 / hx^2``.

    STRUCTURAL: a spring along i adds ``k hx / hy`` to C1111, one along j adds ``k hy / hx`` to C2222;
    they make up ``C1111 = stretch[0]``, ``C2222 = stretch[1]``:

        k_warp = max(0, stretch[0] - shear hx^2 / hy^2) hy / hx
        k_weft = max(0, stretch[1] - shear hy^2 / hx^2) hx / hy

    (the shear terms only when SHEAR springs are among those given). A network of central springs
    obeys the Cauchy relation C1122 = C1212: its Poisson coupling is fixed by the shear stiffness, not
    by ``material.poisson``, and where the clamp acts C1111 exceeds the target.

    BEND (every spring two cells apart, at angle ``phi = atan2(dj hy, di hx)`` to the warp): calibrated,
    not exact. On a surface bent to normal curvature kappa along the spring, its chord shortens by
    ``kappa^2 l^3 / 24`` and it stores ``k (kappa^2 l^3 / 24)^2 / 2``; equating this to the continuum
    ``B(phi) kappa^2 A / 2`` at ``kappa_ref = theta_ref / min(hx, hy)``, theta_ref = 0.1 rad per cell:

        k_bend = 576 B(phi) A / (kappa_ref^2 l^6)

    The spring energy grows as kappa^4, not kappa^2, so it matches only at kappa_ref (softer below,
    stiffer above); every bend spring that the curvature shortens adds energy, so a full 24-neighbour
    stencil is stiffer than B (sum of ``cos^8`` of each spring's angle to the bend: 1.95 for a warp
    bend at kappa_ref with isotropic B on a square grid, of which 0.82 from (+-2, 1) and 0.125 from
    (+-2, 2)); and bend springs also stiffen the membrane, which the structural springs do not offset.

    Args:
        material: The cloth.
        offsets: Lattice offsets (di, dj) of each spring, shape (S, 2), int.
        spring_class: ``SpringClass`` of each spring, shape (S,).
        spacing: Rest grid spacing (hx, hy) [m], both > 0.

    Returns:
        Spring constants [N/m], shape (S,), float64.
    """
    offsets = np.asarray(offsets, dtype=np.int64).reshape(-1, 2)
    kind = np.asarray(spring_class).ravel()
    if len(kind) != len(offsets):
        raise ValueError(f"got {len(offsets)} offsets but {len(kind)} spring classes")
    hx, hy = (float(h) for h in spacing)
    if not (hx > 0.0 and hy > 0.0 and math.isfinite(hx) and math.isfinite(hy)):
        raise ValueError(f"spacing must be finite and > 0 [m], got {spacing}")
    di, dj = np.abs(offsets[:, 0]), np.abs(offsets[:, 1])
    structural, shear, bend = (kind == SpringClass.STRUCTURAL), (kind == SpringClass.SHEAR), (kind == SpringClass.BEND)
    if not (
        np.all(di[structural] + dj[structural] == 1)
        and np.all((di[shear] == 1) & (dj[shear] == 1))
        and np.all(np.maximum(di[bend], dj[bend]) == 2)
        and np.all(structural | shear | bend)
    ):
        raise ValueError("each offset must match its spring class (structural (1, 0), shear (1, 1), bend two cells)")
    area = hx * hy
    stiffness = np.zeros(len(kind))

    # shear: both diagonals together carry C1212
    g = material.shear
    stiffness[shear] = g * (hx * hx + hy * hy) / (2.0 * hx * hy)

    # structural: the axis springs make up C1111 and C2222 left by the diagonals
    has_shear = bool(np.any(shear))
    warp_left = material.stretch[0] - (g * hx * hx / (hy * hy) if has_shear else 0.0)
    weft_left = material.stretch[1] - (g * hy * hy / (hx * hx) if has_shear else 0.0)
    stiffness[structural & (dj == 0)] = max(warp_left, 0.0) * hy / hx
    stiffness[structural & (di == 0)] = max(weft_left, 0.0) * hx / hy

    # bend: match B(phi) kappa_ref^2 A / 2 per spring at the reference curvature
    dx, dy = offsets[bend, 0] * hx, offsets[bend, 1] * hy
    length_squared = dx * dx + dy * dy
    kappa_ref = BEND_REFERENCE_ANGLE / min(hx, hy)
    rigidity = material.bending_rigidity(np.arctan2(dy, dx))
    stiffness[bend] = 576.0 * rigidity * area / (kappa_ref**2 * length_squared**3)
    return stiffness
