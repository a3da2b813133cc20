"""`clothsim run` in a subprocess: its command line, its progress and its one-line error. No bpy here."""

import os
import re
import shutil
import signal
import subprocess
import threading
from pathlib import Path

_PROGRESS = re.compile(r"^frame (\d+)/(\d+)$")
EXIT_INTERRUPTED = 130


class SetupError(Exception):
    """clothsim cannot be started: the message says what to set."""


def clothsim_command(python: str, executable: str) -> list[str]:
    """The command that starts clothsim: a Python environment's interpreter, an executable, or PATH's."""
    if python:
        if not Path(python).is_file():
            raise SetupError(f"the Python environment {python!r} in the add-on's preferences does not exist")
        return [python, "-m", "clothsim"]
    if executable:
        if not Path(executable).is_file():
            raise SetupError(f"the clothsim executable {executable!r} in the add-on's preferences does not exist")
        return [executable]
    found = shutil.which("clothsim")
    if found is None:
        raise SetupError(
            "the clothsim command is not on PATH: name it, or a Python with clothsim, in the add-on's preferences"
        )
    return [found]


class Job:
    """One `clothsim run SCENE --out OUT`, read line by line on two threads so neither pipe fills."""

    def __init__(self, command: list[str], scene: Path, out: Path):
        arguments = [*command, "run", str(scene), "--out", str(out), "--progress", "lines"]
        # Blender's own Python settings must not leak into another interpreter
        environment = {key: value for key, value in os.environ.items() if key not in ("PYTHONHOME", "PYTHONPATH")}
        group = {"start_new_session": True} if os.name == "posix" else {}
        shutil.rmtree(out, ignore_errors=True)  # no earlier run's trajectory may pass for this one's
        try:
            self.process = subprocess.Popen(
                arguments, cwd=scene.parent, env=environment, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                text=True, bufsize=1, **group,
            )  # fmt: skip
        except OSError as error:
            raise SetupError(f"cannot start {command[0]}: {error.strerror or error}") from None
        self.done, self.total = 0, 0
        self.errors: list[str] = []
        self._readers = [
            threading.Thread(target=self._read_progress, daemon=True),
            threading.Thread(target=self._read_errors, daemon=True),
        ]
        for reader in self._readers:
            reader.start()

    def _read_progress(self) -> None:
        for line in self.process.stdout:
            match = _PROGRESS.match(line.strip())
            if match:
                self.done, self.total = int(match.group(1)), int(match.group(2))

    def _read_errors(self) -> None:
        for line in self.process.stderr:
            if line.strip():
                self.errors.append(line.strip())

    def poll(self) -> int | None:
        """The exit code once clothsim has ended and its output has been read, else None."""
        code = self.process.poll()
        if code is None:
            return None
        for reader in self._readers:
            reader.join()
        return code

    def wait(self) -> int:
        self.process.wait()
        return self.poll()

    def cancel(self) -> None:
        """Stop clothsim as Ctrl-C would: it keeps every frame it finished. Killed if it does not end."""
        if self.process.poll() is not None:
            return
        if os.name == "posix":
            os.killpg(self.process.pid, signal.SIGINT)
        else:
            self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()

    @property
    def fraction(self) -> float:
        return self.done / self.total if self.total else 0.0

    def message(self) -> str:
        """clothsim's own error line (exit 2 or 3), or the last thing it printed."""
        mine = [line for line in self.errors if line.startswith("clothsim:")]
        if mine:
            return mine[-1]
        return self.errors[-1] if self.errors else f"clothsim ended with exit code {self.process.returncode}"

    def warnings(self) -> list[str]:
        return [line for line in self.errors if line.startswith("warning:")]

