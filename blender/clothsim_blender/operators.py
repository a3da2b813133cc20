"""`clothsim.bake` and `clothsim.clear`.

From a script, ``bpy.ops.clothsim.bake()`` runs to the end and returns; from the panel's button it runs in the
background, shows its progress in the status bar, and Esc cancels it.
"""

import time

import bpy

from . import cache
from .job import EXIT_INTERRUPTED, Job, SetupError, clothsim_command
from .scene_export import ExportError, write_scene

RUN_FOLDER = "run"


def _start(context) -> tuple:
    """Write the scene and start clothsim on it: (plan, job)."""
    preferences = context.preferences.addons[__package__].preferences
    command = clothsim_command(bpy.path.abspath(preferences.python), bpy.path.abspath(preferences.executable))
    plan = write_scene(context, context.active_object)
    return plan, Job(command, plan.scene, plan.folder / RUN_FOLDER)


class CLOTHSIM_OT_bake(bpy.types.Operator):
    """Simulate the active mesh as cloth with clothsim and play the result back"""

    bl_idname = "clothsim.bake"
    bl_label = "Bake"

    _timer = None

    def execute(self, context):
        try:
            plan, job = _start(context)
        except (ExportError, SetupError) as error:
            self.report({"ERROR"}, f"clothsim: {error}")
            return {"CANCELLED"}
        window_manager = context.window_manager
        window_manager.progress_begin(0, 1)
        try:
            while job.poll() is None:
                window_manager.progress_update(job.fraction)
                time.sleep(0.05)
        finally:
            window_manager.progress_end()
        return self._finish(context, plan, job)

    def invoke(self, context, event):
        try:
            self._plan, self._job = _start(context)
        except (ExportError, SetupError) as error:
            self.report({"ERROR"}, f"clothsim: {error}")
            return {"CANCELLED"}
        window_manager = context.window_manager
        self._timer = window_manager.event_timer_add(0.1, window=context.window)
        window_manager.progress_begin(0, 1)
        window_manager.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type == "ESC":
            self._job.cancel()
        if event.type != "TIMER" and event.type != "ESC":
            return {"PASS_THROUGH"}
        if self._job.poll() is None:
            context.window_manager.progress_update(self._job.fraction)
            progress = f"{self._job.done}/{self._job.total or '?'}"
            context.workspace.status_text_set(f"clothsim: frame {progress} (Esc cancels)")
            return {"RUNNING_MODAL"}
        context.window_manager.event_timer_remove(self._timer)
        context.window_manager.progress_end()
        context.workspace.status_text_set(None)
        return self._finish(context, self._plan, self._job)

    def _finish(self, context, plan, job) -> set:
        code = job.poll()
        for line in plan.warnings:
            self.report({"WARNING"}, f"clothsim: {line}")
        for line in job.warnings():
            self.report({"WARNING"}, f"clothsim: {line}")
        if code not in (0, EXIT_INTERRUPTED):
            self.report({"ERROR"}, job.message())
            return {"CANCELLED"}
        if code == EXIT_INTERRUPTED and not (plan.folder / RUN_FOLDER / "trajectory.npz").is_file():
            self.report({"WARNING"}, "clothsim: cancelled before the first frame")
            return {"CANCELLED"}
        cache.clear(plan.cloth)  # the last bake's cache and keyframes make way
        try:
            cache.load_result(context, plan, plan.folder / RUN_FOLDER)
        except (ExportError, OSError, KeyError, ValueError) as error:
            self.report({"ERROR"}, f"clothsim: cannot load {plan.folder / RUN_FOLDER}: {error}")
            return {"CANCELLED"}
        if code == EXIT_INTERRUPTED:
            self.report({"WARNING"}, f"clothsim: cancelled after frame {job.done}; the frames up to it are loaded")
            return {"CANCELLED"}
        self.report({"INFO"}, f"clothsim: baked {job.total} frames into {plan.folder}")
        return {"FINISHED"}


class CLOTHSIM_OT_clear(bpy.types.Operator):
    """Remove the active cloth's baked cache and the rigid bodies' baked keyframes"""

    bl_idname = "clothsim.clear"
    bl_label = "Clear"

    def execute(self, context):
        cache.clear(context.active_object)
        return {"FINISHED"}


CLASSES = (CLOTHSIM_OT_bake, CLOTHSIM_OT_clear)
