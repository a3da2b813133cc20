"""Errors a user can act on; the CLI turns each into one line and an exit code."""


class ClothsimError(Exception):
    """Base class of every error clothsim raises on purpose."""


class SceneError(ClothsimError):
    """A scene, argument or input file is wrong; the message names what and where (exit code 2)."""


class SimulationError(ClothsimError):
    """The simulation failed while running, e.g. it diverged (exit code 3)."""
