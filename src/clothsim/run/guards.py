"""What keeps a run from harming the machine or losing work: the memory check before it starts, and signals
turned into a request to stop after the current frame."""

import contextlib
import os
import signal
import threading

from clothsim.core.errors import SceneError
from clothsim.io.schema import Scene

SPRINGS_PER_PARTICLE = {4: 2, 8: 4, 24: 12}


def check_memory(scene: Scene, *, force: bool = False) -> None:
    """Refuse, before anything is allocated, a run that would not fit in the free memory (unless forced).

    The estimate counts the recorded frames (float32 positions, and their copy while writing), the
    model (particle and spring arrays, both CSR directions) and the solver's two state buffers.
    """
    cloth = scene.cloth
    if cloth.mesh is not None:
        return  # a mesh file's cloth is as large as the file, which has been read by then anyway
    if cloth.shape == "disc":
        particles = 1 + 3 * cloth.disc_rings * (cloth.disc_rings + 1)
    else:
        particles = cloth.grid_resolution[0] * cloth.grid_resolution[1]
    frames = scene.output.frames + 1
    springs = particles * SPRINGS_PER_PARTICLE[cloth.neighbourhood]  # or, for a continuum, its elements
    needed = (
        frames * particles * 3 * 4 * 2
        + frames * len(scene.colliders) * 7 * 8
        + particles * (3 * 8 * 10 + 2 * 8 + 2 * 4 * 3)
        + springs * (8 * 3 + 4 * 2 + 4 * 4)
    )
    available = _available_memory()
    if available is not None and needed > available and not force:
        raise SceneError(
            f"this run needs about {_size(needed)} of memory ({particles} particles x {frames} frames) "
            f"but {_size(available)} are available: lower output.frames or cloth.resolution, or pass --force"
        )


def _size(count: int) -> str:
    """Return a byte count for people: '25.5 MB', '3.2 GB'."""
    return f"{count / 1e9:.3g} GB" if count >= 1e9 else f"{count / 1e6:.3g} MB"


def _available_memory() -> int | None:
    """Return the memory available to a new allocation [bytes], or None where unknown."""
    try:
        with open("/proc/meminfo") as info:
            for line in info:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


class StopRequest:
    signal_number: int | None = None


@contextlib.contextmanager
def stop_signals():
    """While running, turn the first SIGINT or SIGTERM into a request to stop after the current frame.

    A second signal acts as usual (KeyboardInterrupt, or termination).
    """
    request = StopRequest()
    if threading.current_thread() is not threading.main_thread():
        yield request
        return
    previous = {number: signal.getsignal(number) for number in (signal.SIGINT, signal.SIGTERM)}

    def handle(number, _frame):
        request.signal_number = number
        signal.signal(number, previous[number])

    for number in previous:
        signal.signal(number, handle)
    try:
        yield request
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
