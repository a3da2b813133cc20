"""The contacts every solver resolves after its own step: rigid bodies, cloth against bodies, cloth triangles
against collider edges, cloth against deforming meshes, cloth against itself."""

import time

import numpy as np

from clothsim.geometry.sdf import KIND_DEFORMING
from clothsim.sim.bodies import (
    CONTACT_WIDTH,
    advance_bodies,
    body_poses,
    collide_bodies,
    couple_cloth,
    find_contacts,
    find_mesh_contacts,
    yield_bodies,
)
from clothsim.sim.feature_contact import FeatureContactWorkspace, resolve_feature_contacts
from clothsim.sim.model import Model
from clothsim.sim.moving_mesh_contact import MovingMeshWorkspace, place_moving_meshes, resolve_moving_mesh_contacts
from clothsim.sim.moving_mesh_edges import resolve_moving_mesh_edges
from clothsim.sim.self_collision import SAFE_FRACTION, SEARCH_CAP, SelfCollisionWorkspace, resolve_self_collisions
from clothsim.sim.state import State
from clothsim.sim.stitches import pull_stitches


class CollisionPass:
    """Moves the bodies and resolves the contacts between bodies, colliders and cloth, after a solver's step.

    Order within a step: the cloth's stitches are pulled to their allowed gaps (``clothsim.sim.stitches``); the
    bodies move freely and are resolved against the colliders, the deforming meshes' triangles and each other
    (``clothsim.sim.bodies``); the cloth's step is then resolved against the bodies, both ways (a particle a body
    pressed into a collider goes back to the collider's side, and the body gives way at the end); then its
    triangles against the colliders' edges (``clothsim.sim.feature_contact``); then its particles against
    deforming meshes' moving triangles and its triangles against their convex edges
    (``clothsim.sim.moving_mesh_contact``, ``clothsim.sim.moving_mesh_edges``), and the stitches pulled again,
    for a seam the body pushed open would spring shut in the next solve, then the edges cleared again (a sewn
    pair moving as one); then the cloth against itself
    (``clothsim.sim.self_collision``), whose step bound must see every other move, and once more the stitches
    and the deforming meshes (a body wins over the cloth's own layers); last, a body gives way to the
    particles it left closer than half the thickness: those a collider held or the bound kept from following
    (``yield_bodies``).

    Attributes:
        self_contacts: Pairs of cloth features closer than the thickness in the last step.
        self_pairs: Feature pairs in the self-collision list at the last step.
        self_rebuilds: Times the list was made since the last ``take_self_counts``.
        self_held: Most particles whose step the self-collision bound shortened in one step, since then.
        feature_contacts: Cloth triangles pushed off a collider's edge in the last step.
        moving_contacts: Particles pushed off a deforming mesh's triangles in the last step.
        body_contacts: Contact points of bodies with colliders and each other in the last step.
        cloth_body_contacts: Cloth particles touching a body in the last step.
        capped: Most particles the self-collision speed cap held back in one step since the last ``runaway``.
        seconds: Wall time spent here [s] since the last ``take_seconds``.
        steps: Steps since the last ``take_seconds``.
    """

    def __init__(self) -> None:
        self._model: Model | None = None
        self._self_work: SelfCollisionWorkspace | None = None
        self._feature_work: FeatureContactWorkspace | None = None
        self._moving_work: list | None = None
        self._body_contacts = np.empty((0, CONTACT_WIDTH))
        self.moving_contacts = 0
        self.self_contacts = self.body_contacts = self.cloth_body_contacts = self.feature_contacts = 0
        self.self_pairs = self.self_rebuilds = self.self_held = 0
        self.seconds, self.steps = 0.0, 0
        self.capped = 0

    def apply(self, model: Model, state_in: State, state_out: State, dt: float, *, dynamic: bool = True) -> None:
        """Advance the bodies of ``state_in`` by dt [s] into ``state_out`` and resolve every contact there."""
        start = time.perf_counter()
        if len(model.stitches):
            self._pull_stitches(model, state_out, dt, dynamic)
        meshes = self.moving_meshes(model, state_in, state_out)
        if model.body_count:
            advance_bodies(state_in.bodies_x, state_in.bodies_q, state_in.bodies_v, state_in.bodies_w,
                           state_out.bodies_x, state_out.bodies_q, state_out.bodies_v, state_out.bodies_w,
                           model.body_inertia, model.gravity, dt, state_out.body_pose)  # fmt: skip
            self.body_contacts = self._collide_bodies(model, state_out, meshes, dt)
            self.cloth_body_contacts = couple_cloth(
                state_in.x, state_out.x, state_out.v, model.inv_mass, model.thickness, state_out.bodies_x,
                state_out.bodies_v, state_out.bodies_w, state_in.body_pose, state_out.body_pose, model.body_kind,
                model.body_params, model.collider_data, model.body_mass, model.body_inertia, model.body_friction, dt,
                model.collider_kind, model.collider_params, state_out.collider_pose, model.collider_thickness,
            )  # fmt: skip
        if len(model.collider_features):
            if self._feature_work is None:
                self._feature_work = FeatureContactWorkspace(model)
            resolve_feature_contacts(model, state_in.x, state_out.x, state_out.v, state_in.collider_pose,
                                     state_out.collider_pose, self._feature_work, dynamic=dynamic)  # fmt: skip
            self.feature_contacts = self._feature_work.contacts
        if meshes:
            self.moving_contacts = resolve_moving_mesh_contacts(model, state_in.x, state_out.x, state_out.v,
                                                                state_out.collider_pose, dt,
                                                                self._moving_work)  # fmt: skip
            if len(model.stitches):  # close the seams the body pushed open, then clear its edges again
                self._pull_stitches(model, state_out, dt, dynamic)
                resolve_moving_mesh_edges(model, state_in.x, state_out.x, state_out.v, state_out.collider_pose, dt,
                                          self._moving_work)  # fmt: skip
        if model.self_collision:
            if self._self_work is None:
                self._self_work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
            work, lists = self._self_work, self._self_work.lists
            resolve_self_collisions(model, state_in.x, state_out.x, state_out.v, dt, work, dynamic=dynamic,
                                    collider_pose=state_out.collider_pose)  # fmt: skip
            self.self_contacts, self.self_pairs = work.contacts, work.pairs_found
            self.self_rebuilds += work.lists - lists
            self.self_held = max(self.self_held, work.held)
            self.capped = max(self.capped, self._self_work.capped)
            if self._moving_work:  # the bound may hold a particle back where the mesh has since moved
                if len(model.stitches):  # and the layers' pushes open seams beside a fold
                    self._pull_stitches(model, state_out, dt, dynamic)
                resolve_moving_mesh_contacts(model, state_in.x, state_out.x, state_out.v, state_out.collider_pose, dt,
                                             self._moving_work)  # fmt: skip
        if model.body_count:
            yield_bodies(state_out.x, model.inv_mass, model.thickness, state_out.bodies_x, state_out.body_pose,
                         model.body_kind, model.body_params, model.collider_data)  # fmt: skip
            body_poses(state_out.bodies_x, state_out.bodies_q, state_out.bodies_v, state_out.bodies_w,
                       state_out.body_pose)  # fmt: skip
        self.seconds += time.perf_counter() - start
        self.steps += 1

    def moving_meshes(self, model: Model, state_in: State, state_out: State) -> list:
        """Return the deforming meshes' workspaces (``(collider index, MovingMeshWorkspace)``), their vertices placed
        at the times of ``state_in`` and ``state_out`` and hashed."""
        self._workspaces(model)
        if self._moving_work is None:
            deforming = [c for c, collider in enumerate(model.colliders) if collider.kind == KIND_DEFORMING]
            self._moving_work = [(c, MovingMeshWorkspace(model.colliders[c], model)) for c in deforming]
        place_moving_meshes(model, state_in.t, state_out.t, state_in.collider_pose, state_out.collider_pose,
                            self._moving_work)  # fmt: skip
        return self._moving_work

    def _workspaces(self, model: Model) -> None:
        """Drop the workspaces made for another model."""
        if self._model is not model:
            self._model, self._self_work, self._feature_work, self._moving_work = model, None, None, None
            self._body_contacts = np.empty((26 * model.body_count * (len(model.collider_kind) + model.body_count),
                                            CONTACT_WIDTH))  # fmt: skip

    def _collide_bodies(self, model: Model, state_out: State, meshes: list, dt: float) -> int:
        """Resolve the bodies against the colliders, the deforming meshes and each other; return the contacts."""
        x, pose, contacts = state_out.bodies_x, state_out.body_pose, self._body_contacts
        found = find_contacts(x, pose, model.body_kind, model.body_params, model.body_friction, model.body_restitution,
                              model.collider_kind, model.collider_params, model.collider_data, state_out.collider_pose,
                              model.collider_thickness, model.collider_friction, contacts)  # fmt: skip
        for c, work in meshes:
            found = find_mesh_contacts(x, pose, model.body_kind, model.body_params, model.body_friction,
                                       model.body_restitution, work.start, work.end, work.triangles, work.closed,
                                       work.cell, work.bucket_start, work.entries, model.collider_thickness[c],
                                       model.collider_friction[c, 1], c, dt, contacts, found)  # fmt: skip
        return collide_bodies(x, state_out.bodies_v, state_out.bodies_w, pose, model.body_mass, model.body_inertia,
                              contacts, found, model.gravity, dt)  # fmt: skip

    @staticmethod
    def _pull_stitches(model: Model, state_out: State, dt: float, dynamic: bool) -> None:
        pull_stitches(state_out.x, state_out.v, model.inv_mass, model.stitches, model.stitch_gap, model.stitch_sewing,
                      state_out.t, dt, dynamic, model.collider_kind, model.collider_params, model.collider_data,
                      state_out.collider_pose, model.collider_thickness)  # fmt: skip

    def runaway(self) -> str | None:
        """Say whether particles outran the self-collision speed cap since the last call (a runaway step)."""
        capped, self.capped = self.capped, 0
        if not capped:
            return None
        return (f"{capped} particles tried to move more than {SAFE_FRACTION * SEARCH_CAP:g} mean edge lengths in "
                "one step and were held back by the self-collision step bound")  # fmt: skip

    def take_self_counts(self) -> dict:
        """Return ``self_pairs``, ``self_rebuilds`` and ``self_held``, and start counting the last two again."""
        counts = {"self_pairs": self.self_pairs, "self_rebuilds": self.self_rebuilds, "self_held": self.self_held}
        self.self_rebuilds = self.self_held = 0
        return counts

    def take_seconds(self) -> tuple[float, int]:
        """Return ``(seconds, steps)`` since the last call, and start counting again."""
        taken = self.seconds, self.steps
        self.seconds, self.steps = 0.0, 0
        return taken
