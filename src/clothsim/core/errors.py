"""Errors a user can act on; the CLI turns each into one line and an exit code."""


class ClothsimError(Exception):
    """Base class of every error clothsim raises on purpose."""


class SceneError(ClothsimError):
    """A scene, argument or input file is wrong; the message names what and where (exit code 2)."""


class SimulationError(ClothsimError):
    """The simulation failed while running, e.g. it diverged (exit code 3)."""


class Interrupted(ClothsimError):
    """A signal (Ctrl-C, SIGTERM) stopped the run after a complete frame; everything so far is written.

    Attributes:
        signal_number: The signal that stopped the run.
    """

    def __init__(self, message: str, signal_number: int) -> None:
        super().__init__(message)
        self.signal_number = signal_number
