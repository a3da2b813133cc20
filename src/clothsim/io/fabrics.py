"""Measured fabric presets: ten real fabrics, and plain-word aliases for them.

``data/fabrics.csv`` (packaged) holds areal density, membrane coefficients and bending rigidity measured
by Wang, O'Brien, Ramamoorthi 2011, "Data-driven elastic models for cloth: modeling and measurement",
ACM TOG 30(4):71 (the small-strain rows of the material files distributed with ARCSim 0.3.1). Each row
becomes a ``Material`` through ``Material.from_measured``, whose docstring states the stiffness
convention. ``FABRICS`` is the same mapping as ``measured_fabrics()``, read on first use.
"""

import csv
import difflib
import functools
import io
import math
from dataclasses import dataclass
from importlib import resources

from clothsim.sim.material import Material

COUPLING_LIMIT = 0.9  # |c12| is clamped to this fraction of sqrt(c11 c22) [-]


@dataclass(frozen=True)
class FabricAlias:
    """A plain word for a measured fabric.

    Attributes:
        name: The word accepted by ``preset``.
        fabric: The measured fabric it stands for.
        reason: Why that fabric, in one line.
    """

    name: str
    fabric: str
    reason: str


FABRIC_ALIASES = (
    FabricAlias("denim", "11oz-black-denim", "the one denim measured: 11 oz cotton twill for jeans"),
    FabricAlias("jersey", "gray-interlock", "60/40 cotton-polyester interlock knit, the t-shirt fabric"),
    FabricAlias("tablecloth", "white-dots-on-blk", "the polyester woven measured for tablecloths"),
    FabricAlias("silk-like", "tango-red-jet-set", "lightest (0.113 kg/m^2) and most flexible measured polyester"),
    FabricAlias("cotton", "royal-target", "65/35 cotton-polyester twill for pants, the stiffest woven in-plane"),
    FabricAlias("knit", "camel-ponte-roma", "ponte roma, a firm polyester-rayon double knit for jackets"),
    FabricAlias("rib-knit", "ivory-rib-knit", "95/5 cotton-spandex rib knit for underwear"),
    FabricAlias("sweatshirt", "navy-sparkle-sweat", "96/4 polyester-spandex sweater knit"),
    FabricAlias("blanket", "pink-ribbon-brown", "100 % polyester blanket fabric, the stiffest polyester in bending"),
    FabricAlias("swimwear", "white-swim-solid", "87/13 nylon-spandex swimsuit fabric"),
)
ALIASES: dict[str, str] = {alias.name: alias.fabric for alias in FABRIC_ALIASES}


def clamped_coupling(c11: float, c22: float, c12: float) -> float:
    """Return c12 with ``|c12|`` clamped to ``COUPLING_LIMIT sqrt(c11 c22)`` [N/m].

    The small-strain row of navy-sparkle-sweat has ``c12^2 > c11 c22``: its membrane is not positive
    definite (it would gain energy under some stretch). It is the only row the clamp changes.
    """
    limit = COUPLING_LIMIT * math.sqrt(c11 * c22)
    return math.copysign(min(abs(c12), limit), c12)


@functools.cache
def _load() -> dict[str, Material]:
    text = (resources.files("clothsim") / "data" / "fabrics.csv").read_text(encoding="utf-8")
    fabrics = {}
    for row in csv.DictReader(io.StringIO(text)):
        c11, c22 = float(row["c11_N_m"]), float(row["c22_N_m"])
        fabrics[row["name"]] = Material.from_measured(
            density=float(row["areal_density_kg_m2"]),
            c11=c11,
            c22=c22,
            c12=clamped_coupling(c11, c22, float(row["c12_N_m"])),
            c33=float(row["c33_N_m"]),
            bend_warp=float(row["bend_warp_N_m"]),
            bend_diag=float(row["bend_diag_N_m"]),
            bend_weft=float(row["bend_weft_N_m"]),
        )
    return fabrics


def measured_fabrics() -> dict[str, Material]:
    """Return ``{name: Material}`` for the ten measured fabrics, |c12| clamped (``clamped_coupling``)."""
    return dict(_load())


def preset_names() -> list[str]:
    """Return every name ``preset`` accepts: the measured fabrics, then the aliases, each sorted."""
    return sorted(_load()) + sorted(ALIASES)


def preset(name: str) -> Material:
    """Return the material of a measured fabric, by its name or a plain-word alias.

    Raises:
        ValueError: The name is neither; the message lists the names and suggests the closest.
    """
    key = name.strip().lower()
    fabrics = _load()
    if key in fabrics:
        return fabrics[key]
    if key in ALIASES:
        return fabrics[ALIASES[key]]
    names = preset_names()
    close = difflib.get_close_matches(key, names, n=1)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    raise ValueError(f"unknown preset '{name}'; one of: {', '.join(names)}{hint}")


def __getattr__(name: str):
    # FABRICS is read from the package on first use, not at import
    if name == "FABRICS":
        return measured_fabrics()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
