"""Solvers, one module each, registered by name."""

import dataclasses
from typing import Any

from clothsim.solvers.base import Solver
from clothsim.solvers.implicit_euler import SolverImplicitEuler
from clothsim.solvers.relaxation import SolverRelaxation
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler
from clothsim.solvers.vbd import SolverVBD
from clothsim.solvers.xpbd import SolverXPBD

SOLVERS: dict[str, type] = {
    cls.name: cls for cls in (SolverRelaxation, SolverSymplecticEuler, SolverXPBD, SolverImplicitEuler, SolverVBD)
}
DEFAULT_SOLVER = "implicit_euler"


def make_solver(name: str, **params: Any) -> Solver:
    """Return the solver registered as ``name``, taking from ``params`` the fields it declares."""
    if name not in SOLVERS:
        raise ValueError(f"unknown solver {name!r}; available: {', '.join(sorted(SOLVERS))}")
    cls = SOLVERS[name]
    own = {field.name for field in dataclasses.fields(cls)}
    return cls(**{key: value for key, value in params.items() if key in own})


__all__ = ["DEFAULT_SOLVER", "SOLVERS", "Solver", "make_solver"]
