"""Cloth self-collision: layers kept ``thickness`` apart, with friction, and a step bound that forbids tunnelling.

After a solver's step from ``x_in`` to ``x_out`` (``resolve_self_collisions``):

0. Common motion: distances between features do not change when the whole cloth translates, so every
   move below is taken relative to the cloth's mean move u over the step (``_mean_move``; u = 0 when a
   particle is pinned, which cannot follow it). A falling or thrown cloth costs what a resting one does.
   A clamp (step 5) pulls a particle towards ``x_in + u``; if that puts one held by a collider deeper into
   it, the pass is made again with u = 0, where a clamp pulls back along the particle's own step.
1. Reach: each particle may move its step (relative to u) plus ``REPULSION_REACH * thickness`` (room for
   the push below), at most ``SAFE_FRACTION * SEARCH_CAP`` mean edge lengths (a speed cap; a run that
   hits it is diagnosed as a runaway).
2. Broad phase: every vertex-triangle and edge-edge pair that shares no vertex (stitched particles count as one
   vertex: ``clothsim.sim.stitches``) and is closer than
   ``thickness + margin_A + margin_B`` at ``x_in``: the triangles' bounding boxes grown by
   ``thickness / 2 + margin`` are matched in a spatial hash (Teschner et al. 2003, "Optimized spatial
   hashing for collision detection of deformable objects"), then each pair's distance is checked exactly.
   A feature's margin is the largest of its vertices', ``LIST_MARGIN * reach + thickness`` when the list is
   made, so a resting part of the cloth lists few pairs however fast another part moves. Each vertex and
   edge is owned by one of its triangles, so each pair is found once. The list is kept while no feature
   has drifted so far (relative to the cloth's mean drift) from where it was made that a pair outside it
   could come within reach: ``drift + reach <= margin`` for every vertex, edge and triangle.
   Flat tiles (``clothsim.sim.flat_tiles``, grid cloths): a pair whose features lie in one tile that is flat over
   the step is not listed at all. Nothing in such a tile can touch during the step (that module's proof), so it
   needs neither the bound nor the repulsion: it is one layer. A fine cloth's own neighbours within the list's
   reach, dozens a particle, cost nothing while they stay flat. A tile is relied on only if it is flat to
   ``LIST_LIMIT`` at the list, and it must stay flat to ``FLAT_LIMIT`` over every later step: checked at the
   step's start and end before the pass (else the list is made again) and at its end after the pass's own moves
   (else the pass is made again, listing the pairs of every tile that failed; at the third try, of every tile).
3. Step bound: each listed pair whose distance d at ``x_in`` its features' reaches could close
   (``d <= reach_A + reach_B``, a feature's reach the largest of its vertices') bounds each of its vertices'
   displacement relative to u over the step to ``SAFE_FRACTION * d``; every other displacement is bounded by
   its reach, so the other pairs cannot close their distance. A point of a feature is a
   fixed convex combination of its vertices and the gap between two points is ``sum_k c_k x_k`` with
   ``sum_k c_k = 0`` and ``sum_k |c_k| = 2`` (step 4), so u cancels and two features d apart approach
   by at most ``2 SAFE_FRACTION d < d`` during the (linear) step: no vertex passes through a triangle
   and no edge through an edge, hence no two triangles that share no vertex come to intersect,
   whatever the speed (Wu, Kavan and Yuksel 2020, "A safe and fast repulsion method for GPU-based
   cloth self collisions"). A state without intersections stays without them.
   The same sum holds with any common move w in place of u: a pair whose vertices' moves stay within
   ``SAFE_FRACTION * d`` of their own mean (``_spread``) approaches by less than ``2 SAFE_FRACTION d`` too,
   so such a pair bounds nothing. A sheet swinging
   as one, or a fine cloth's own neighbours, are left their motion. Which moves stay so is only known once
   the bound has shortened some (step 5), so the pairs are checked again after it, up to ``SETTLE_ROUNDS``
   times; a pass still unsettled then bounds every pair the reaches could close, as above.
4. Repulsion: pairs closer than ``thickness`` at ``x_out`` are pushed apart along the line between
   their closest points to ``thickness`` (Gauss-Seidel, ``SELF_ITERATIONS`` sweeps; in slabs across the cloth whose
   pairs share no particle with those two slabs away, so the even slabs are swept side by side, then the odd ones,
   and the result is the same whatever the threads: ``_slab_pairs``), with weights
   ``c_k`` (1 and minus the barycentric weights, or the edges' ``1 - s, s, -(1 - t), -t``) that sum
   to zero, so linear momentum is kept; Coulomb friction removes up to ``friction`` times the push
   from the pair's relative tangential motion over the step. Pairs of one layer are not pushed: their
   in-plane compression is the membrane's business. A pair is of one layer when its features are closer
   than ``REST_SEPARATION`` thicknesses at rest and also along the cloth: some vertex of one lies within
   that distance plus the longest rest edge of some vertex of the other, on a path of rest edges
   (``layer_neighbours``, found once per cloth). Two sheets close at rest but apart along the cloth
   (a garment's front and back) are layers; a cloth much finer than its thickness repels none of its
   own neighbours.
5. The bound is applied last (displacements relative to u longer than it are shortened; then step 3's
   check again), then the velocities of a dynamic solver change by ``dx / dt``, less, for a particle the bound
   left alone, its share of the pushes that undid an overlap its pair began the step with (a push beyond what the
   step closed: post-stabilisation, Cline and Pai 2003, "Post-stabilization for rigid body simulation with contact
   and constraints"). Layers pressed together stay in contact instead of bouncing apart at ``push / dt``.

Kinematic particles (a handle's, ``clothsim.sim.handles``) are bounded like the others, so the guarantee holds
for them too: where the bound holds one back, its handle's next step brings it back to its path.

Next to another layer d away a vertex's step is held to ``SAFE_FRACTION * d`` once the two sides' reaches
could close d; steps that could not are left alone.
"""

import numba
import numpy as np
from numba import get_thread_id, njit, prange

from clothsim.geometry.motion import to_local
from clothsim.geometry.proximity import point_triangle_closest, segment_segment_closest
from clothsim.geometry.sdf import shape_sdf
from clothsim.sim.contacts import friction_limited_push
from clothsim.sim.flat_tiles import (
    FLAT_LIMIT,
    LIST_LIMIT,
    FlatTiles,
    common_flat_tile,
    flat_tile_around,
    grid_tiles,
    tile_frames,
    tiles_flat,
)

SAFE_FRACTION = 0.4  # < 1/2: the share of a pair's distance each of its vertices may move in a step
SEARCH_CAP = 2.0  # the speed cap: at most SAFE_FRACTION * SEARCH_CAP mean rest edge lengths per step
SELF_ITERATIONS = 4  # Gauss-Seidel sweeps of the repulsion
REPULSION_REACH = 0.1  # how far the repulsion may move a resting particle in one step, in thicknesses
LIST_MARGIN = 2.5  # the pair list looks this many times the step's reach ahead, so it lasts several steps
REPULSION_SPAN = 1.5  # pairs closer than this many thicknesses at a step's end are swept by the repulsion
REST_SEPARATION = 2.0  # joined pairs closer than this many thicknesses at rest are one layer: not repelled
SETTLE_ROUNDS = 4  # re-checks after a clamp before every pair the reaches could close is bounded
CHUNK_PAIRS = 2048  # pairs per chunk of the list: a chunk far from mattering is settled by its vertices alone
REPULSION_SLABS = 4096  # the most slabs the repulsion's pairs are sorted into (``_slab_pairs``)
PARALLEL_REPULSION = 512  # repelled pairs from which slabs are swept side by side (fewer: a launch costs more)
PAIR_VERTEX_TRIANGLE = 0
PAIR_EDGE_EDGE = 1


class SelfCollisionWorkspace:
    """The arrays one cloth's self-collision reuses from step to step (grown, never shrunk).

    Attributes:
        contacts: Pairs closer than the thickness at the last step's end, before the repulsion.
        pairs_found: Feature pairs within the search radius at the last step.
        capped: Particles that tried to move more than the speed cap in the last step.
        held: Particles whose step the bound shortened in the last step.
        lists: How many times the pair list was rebuilt.
    """

    def __init__(self, particle_count: int, triangle_count: int) -> None:
        self.lo = np.zeros((triangle_count, 3))
        self.hi = np.zeros((triangle_count, 3))
        self.table_size = max(64, 4 * triangle_count)
        self.bucket_offset = np.zeros(self.table_size + 1, dtype=np.int64)
        self.bucket_entry = np.zeros(triangle_count, dtype=np.int32)
        self.triangle_cell = np.zeros((triangle_count, 3), dtype=np.int64)
        self.found = np.zeros((triangle_count, 16, 3), dtype=np.int32)
        self.found_distance = np.zeros((triangle_count, 16))
        self.count = np.zeros(triangle_count, dtype=np.int64)
        self.pair_offset = np.zeros(triangle_count + 1, dtype=np.int64)
        self.pairs = np.zeros((4 * triangle_count, 3), dtype=np.int32)
        self.distance = np.zeros(4 * triangle_count)
        self.active = np.zeros(4 * triangle_count, dtype=np.int64)
        self.slab_of = np.zeros(4 * triangle_count, dtype=np.int64)
        self.slab_pair = np.zeros(4 * triangle_count, dtype=np.int64)
        self.slab_offset = np.zeros(REPULSION_SLABS + 1, dtype=np.int64)
        self.bound = np.zeros(particle_count)
        self.partial_bound = np.zeros((numba.config.NUMBA_NUM_THREADS, particle_count))  # a row per thread
        self.reach = np.zeros(particle_count)
        self.margin = np.zeros(particle_count)
        self.x_listed = np.zeros((particle_count, 3))
        self.one_layer = np.zeros(4 * triangle_count, dtype=np.bool_)
        self.list_distance = np.zeros(4 * triangle_count)
        self.near = np.zeros(4 * triangle_count, dtype=np.int64)
        self.flag = np.zeros(4 * triangle_count, dtype=np.uint8)
        # the list in chunks of CHUNK_PAIRS: each chunk's distinct vertices (CSR) and its smallest slack
        self.chunk_start = np.zeros(2, dtype=np.int64)
        self.chunk_slack = np.zeros(1)
        self.chunk_vertex_offset = np.zeros(2, dtype=np.int64)
        self.chunk_vertex = np.zeros(0, dtype=np.int32)
        self.stamp = np.zeros((numba.config.NUMBA_NUM_THREADS, particle_count), dtype=np.int64)  # a row per thread
        self.listed, self.lists = False, 0
        self.tiles: FlatTiles | None = None  # the cloth's flat tiles, found at the first step
        self.tiles_used = False  # whether the list left some pair to a flat tile
        self.layer_offset, self.layer = None, None  # layer_neighbours of the cloth, found at the first list
        self.x_before = np.zeros((particle_count, 3))
        self.settle = np.zeros((particle_count, 3))  # the pass's moves that do not become velocity
        self.clamped = np.zeros(particle_count, dtype=np.bool_)
        self.move, self.drift_move = np.zeros(3), np.zeros(3)
        self.drift = np.zeros(particle_count)
        self.sides = np.zeros(triangle_count)
        self.contacts = 0
        self.pairs_found = 0
        self.capped = self.held = 0

    def use_tiles(self, tiles: FlatTiles) -> None:
        self.tiles = tiles
        self.tile_flat = np.zeros(tiles.count, dtype=np.bool_)  # flat over the step (and at the list)
        self.tile_used = np.zeros(tiles.count, dtype=np.bool_)  # the list left some pair to it
        self.tile_every = np.ones(tiles.count, dtype=np.bool_)
        self.tile_frame = np.zeros((tiles.count, 8))  # its frame at the step's start (flat_tiles.tile_frames)

    def reserve(self, pair_count: int) -> None:
        if pair_count > len(self.pairs):
            size = int(1.5 * pair_count) + 1
            self.pairs = np.zeros((size, 3), dtype=np.int32)
            self.distance = np.zeros(size)
            self.one_layer = np.zeros(size, dtype=np.bool_)
            self.list_distance = np.zeros(size)
            self.near = np.zeros(size, dtype=np.int64)
            self.flag = np.zeros(size, dtype=np.uint8)
            self.active = np.zeros(size, dtype=np.int64)
            self.slab_of = np.zeros(size, dtype=np.int64)
            self.slab_pair = np.zeros(size, dtype=np.int64)


def resolve_self_collisions(
    model, x_in, x_out, v_out, dt: float, work: SelfCollisionWorkspace, *, dynamic: bool, collider_pose=None
) -> None:
    """Apply the self-collision pass (module docstring) to the step ``x_in -> x_out`` [m], in place.

    ``v_out`` [m/s] gains ``dx / dt`` for every change dx when ``dynamic``, less the moves that are not velocity
    (module docstring, step 5). ``collider_pose``: the colliders' poses at the step's end
    (``State.collider_pose``), needed when the model has colliders.
    """
    clamped = _bounded_pass(model, x_in, x_out, v_out, dt, work, dynamic, common=True)
    # a clamp pulls a particle towards x_in + u, which for a particle held by a collider may lie inside it:
    # then the pass is made again in the fixed frame, where a clamp pulls back along the particle's own step
    if clamped and work.move.any() and model.collider_kind.shape[0]:
        if _sank(x_out, work.x_before, work.clamped, model.collider_kind, model.collider_params, model.collider_data,
                 collider_pose, model.collider_thickness):  # fmt: skip
            if dynamic:  # undo the pass's velocity change
                v_out -= (x_out - work.x_before - work.settle) / dt
            x_out[:] = work.x_before
            work.move[:] = 0.0
            _bounded_pass(model, x_in, x_out, v_out, dt, work, dynamic, common=False)


def _bounded_pass(model, x_in, x_out, v_out, dt: float, work: SelfCollisionWorkspace, dynamic: bool,
                  common: bool) -> int:  # fmt: skip
    """Steps 1-5 of the module docstring relative to ``work.move`` (the common move u, found here when ``common``,
    else kept); return how many particles the bound clamped."""
    if work.tiles is None:
        work.use_tiles(grid_tiles(model))
    chunks = -(-work.pairs_found // CHUNK_PAIRS)
    work.capped, expired, visits = _screen(
        x_in, x_out, work.x_listed, model.inv_mass, model.edges, work.listed, REPULSION_REACH * model.thickness,
        SAFE_FRACTION * SEARCH_CAP * model.mean_edge_length, work.margin, work.chunk_vertex_offset, work.chunk_vertex,
        work.chunk_slack[:chunks], common, work.move, work.drift_move, work.reach, work.drift,
    )  # fmt: skip
    if not expired and work.tiles_used:  # the pairs the list left to flat tiles must be safe in this step too
        expired = not _tiles_hold(model, work, work.tile_used, x_in, x_out, FLAT_LIMIT)
    if expired:  # a pair outside the list may have come within reach: list again
        _list_margins(work.reach, LIST_MARGIN, model.thickness, work.margin)
        _tiles_hold(model, work, work.tile_every, x_in, x_out, LIST_LIMIT)
        _list_pairs(model, x_in, work)
        chunks = visits = -(-work.pairs_found // CHUNK_PAIRS)
    work.contacts = work.held = 0
    for attempt in range(3):
        moved = _bound_and_repel(model, x_in, x_out, work, chunks, visits)
        if not (moved and work.tiles_used) or not tiles_flat(x_out, model.triangles, *work.tiles.members,
                                                             work.tile_used, work.tile_frame, work.tile_flat,
                                                             FLAT_LIMIT):  # fmt: skip
            break
        # the pass's own moves bent a tile the list relied on: list again relying only on the tiles it relied on
        # that stayed flat (checked in this step's frames), at the last try on none, and make the pass again
        x_out[:] = work.x_before
        np.logical_and(work.tile_flat, work.tile_used, out=work.tile_flat)
        if attempt == 1:
            work.tile_flat[:] = False
        _list_pairs(model, x_in, work)
        chunks = visits = -(-work.pairs_found // CHUNK_PAIRS)
    if not moved:
        return 0
    if dynamic:
        _add_velocity_change(x_out, work.x_before, work.settle, dt, v_out)
    work.held = int(np.count_nonzero(work.clamped))
    return work.held


def _tiles_hold(model, work: SelfCollisionWorkspace, which, x_in, x_out, limit: float) -> bool:
    """Give the tiles in ``which`` their frames at x_in and clear those not flat to ``limit`` over the step
    ``x_in -> x_out`` (``clothsim.sim.flat_tiles``); return whether none was cleared. Every tile, from
    ``work.tile_every``, starts flat."""
    if work.tiles.count == 0:
        return True
    if which is work.tile_every:
        work.tile_flat[:] = True
    members = work.tiles.members
    tile_frames(x_in, model.triangles, *members, work.tiles.rest_area, which, work.tile_frame)
    cleared = tiles_flat(x_in, model.triangles, *members, which, work.tile_frame, work.tile_flat, limit)
    cleared += tiles_flat(x_out, model.triangles, *members, which, work.tile_frame, work.tile_flat, limit)
    return cleared == 0


def _bound_and_repel(model, x_in, x_out, work: SelfCollisionWorkspace, chunks: int, visits: int) -> bool:
    """Steps 3-5 of the module docstring, but for the velocity change: return whether x_out was changed (its
    state before is kept in ``work.x_before``)."""
    work.contacts = 0
    if visits == 0 and work.capped == 0:
        return False  # the common case: no chunk of the list can matter, and no step outran the cap
    pairs = work.pairs[: work.pairs_found]
    near = _near_pairs(pairs, model.triangles, model.edges, x_in, work.list_distance, work.one_layer, work.drift,
                       work.reach, REPULSION_SPAN * model.thickness, work.chunk_vertex_offset, work.chunk_vertex,
                       work.chunk_slack[:chunks], work.distance, work.flag, work.chunk_start, work.near)  # fmt: skip
    if near == 0 and work.capped == 0:
        return False  # no pair could close or be repelled, and no step outran the cap: nothing to move
    work.x_before[:] = x_out
    work.settle[:] = 0.0
    move = work.move
    bounds = (pairs, work.near[:near], model.triangles, model.edges, x_in, x_out, work.distance, work.reach,
              SAFE_FRACTION, work.bound, work.partial_bound)  # fmt: skip
    work.bound[:] = work.reach
    _vertex_bounds(*bounds, True)
    work.contacts = _repel(pairs, work.near[:near], model.triangles, model.edges, x_in, x_out, model.inv_mass,
                           model.thickness, model.self_friction, work.one_layer, work.flag, work.active, work.slab_of,
                           work.slab_offset, work.slab_pair, work.settle)  # fmt: skip
    work.clamped[:] = False
    _apply_bound(x_in, x_out, move, work.bound, work.clamped, work.settle)
    # a clamp changes its vertex's move, so pairs that moved as one may not any more: check them again
    for _ in range(SETTLE_ROUNDS):
        if not _vertex_bounds(*bounds, True):
            break
        _apply_bound(x_in, x_out, move, work.bound, work.clamped, work.settle)
    else:
        _vertex_bounds(*bounds, False)  # unsettled: bound every pair the reaches could close
        _apply_bound(x_in, x_out, move, work.bound, work.clamped, work.settle)
    return True


@njit(cache=True)
def _sank(x, x_before, clamped, kind, params, data, pose, thickness):
    """Whether a clamped particle ended deeper inside a collider's offset surface than the solver left it."""
    for p in range(x.shape[0]):
        if not clamped[p]:
            continue
        for c in range(kind.shape[0]):
            lx, ly, lz = to_local(pose[c], x[p, 0], x[p, 1], x[p, 2])
            phi = shape_sdf(kind[c], params[c], data, lx, ly, lz)[0]
            if phi >= thickness[c]:
                continue
            bx, by, bz = to_local(pose[c], x_before[p, 0], x_before[p, 1], x_before[p, 2])
            if phi < min(shape_sdf(kind[c], params[c], data, bx, by, bz)[0], thickness[c]) - 1e-9:
                return True
    return False


def _list_pairs(model, x_in, work: SelfCollisionWorkspace) -> None:
    """List every feature pair within thickness plus both margins (``work.margin``) at ``x_in``, its distance and
    whether it is of one layer, and chunk the list."""
    cell = _triangle_boxes(x_in, model.triangles, work.margin, model.thickness, work.lo, work.hi,
                           work.sides)  # fmt: skip
    _bin_triangles(work.lo, work.hi, work.lo.min(axis=0), cell, work.table_size, work.triangle_cell,
                   work.bucket_offset, work.bucket_entry)  # fmt: skip
    tiles = (work.tiles.grid, work.tiles.vertex_ij, work.tiles.triangle_ij, work.tile_flat, work.tile_used)
    while True:
        work.tile_used[:] = False
        largest = _find_pairs(model.triangles, model.triangle_edges, model.edges, model.vertex_owner, model.edge_owner,
                              model.vertex_class, x_in, work.lo, work.hi, work.triangle_cell, work.table_size,
                              work.bucket_offset, work.bucket_entry, work.margin, model.thickness, tiles, work.found,
                              work.found_distance, work.count)  # fmt: skip
        if largest <= work.found.shape[1]:
            break
        work.found = np.zeros((model.triangle_count, int(1.5 * largest), 3), dtype=np.int32)
        work.found_distance = np.zeros((model.triangle_count, int(1.5 * largest)))
    total = int(work.count.sum())
    work.reserve(total)
    _compact(work.found, work.found_distance, work.count, work.pair_offset, work.pairs, work.list_distance)
    work.drift[:] = 0.0
    separation = REST_SEPARATION * model.thickness
    if work.layer is None:
        work.layer_offset, work.layer = layer_neighbours(model, separation)
    _mark_one_layer(work.pairs[:total], model.triangles, model.edges, work.layer_offset, work.layer, model.x_rest,
                    separation, work.one_layer)  # fmt: skip
    _chunk_the_list(work, model, total)
    work.pairs_found, work.listed = total, True
    work.tiles_used = bool(work.tile_used.any())
    work.x_listed[:] = x_in
    work.lists += 1


def _chunk_the_list(work: SelfCollisionWorkspace, model, total: int) -> None:
    """Split the list into chunks of CHUNK_PAIRS pairs and record each one's vertices and smallest slack."""
    chunks = -(-total // CHUNK_PAIRS)
    if len(work.chunk_slack) < chunks:
        work.chunk_start = np.zeros(chunks + 1, dtype=np.int64)
        work.chunk_slack = np.zeros(chunks)
        work.chunk_vertex_offset = np.zeros(chunks + 1, dtype=np.int64)
    pairs, span = work.pairs[:total], REPULSION_SPAN * model.thickness
    offset, slack = work.chunk_vertex_offset[: chunks + 1], work.chunk_slack[:chunks]
    _chunk_vertices(pairs, model.triangles, model.edges, work.list_distance, work.one_layer, span, work.stamp,
                    offset, slack, work.chunk_vertex, False)  # fmt: skip
    if offset[chunks] > len(work.chunk_vertex):
        work.chunk_vertex = np.zeros(int(1.5 * offset[chunks]), dtype=np.int32)
    _chunk_vertices(pairs, model.triangles, model.edges, work.list_distance, work.one_layer, span, work.stamp,
                    offset, slack, work.chunk_vertex, True)  # fmt: skip


@njit(cache=True, parallel=True)
def _chunk_vertices(pairs, triangles, edges, list_distance, one_layer, span, stamp, offset, slack, vertex, fill):
    """Per chunk of CHUNK_PAIRS pairs: count its distinct vertices into ``offset`` (``fill`` False, which then
    holds the running sums), or write them into ``vertex`` from there (``fill`` True); and its slack, the
    least distance [m] a pair of it must close before it matters (``_near_pairs``): the listed distance, less
    ``span`` unless the pair is of one layer. ``stamp`` (threads x particles) is scratch."""
    chunks = offset.shape[0] - 1
    stamp[:] = -1
    if not fill:
        offset[0] = 0
    for chunk in prange(chunks):
        row = get_thread_id()
        at = offset[chunk] if fill else 0
        least = np.inf
        for k in range(chunk * CHUNK_PAIRS, min(pairs.shape[0], (chunk + 1) * CHUNK_PAIRS)):
            least = min(least, list_distance[k] - (0.0 if one_layer[k] else span))
            for i in _pair_vertices(pairs[k], triangles, edges):
                if stamp[row, i] != chunk:
                    stamp[row, i] = chunk
                    if fill:
                        vertex[at] = i
                    at += 1
        slack[chunk] = least
        if not fill:
            offset[chunk + 1] = at
    if not fill:
        for chunk in range(chunks):
            offset[chunk + 1] += offset[chunk]


def layer_neighbours(model, separation: float) -> tuple[np.ndarray, np.ndarray]:
    """Return the CSR (offset, vertices, each row ascending) of the vertices within ``separation`` plus the longest
    rest edge [m] of each vertex along a path of the cloth's rest edges, the vertex itself included."""
    lengths = np.linalg.norm(model.x_rest[model.edges[:, 1]] - model.x_rest[model.edges[:, 0]], axis=1)
    reach = separation + float(lengths.max(initial=0.0))
    count = model.particle_count
    threads = numba.config.NUMBA_NUM_THREADS
    distance, queue = np.full((threads, count), np.inf), np.zeros((threads, count), dtype=np.int32)
    sizes, offset = np.zeros(count, dtype=np.int64), np.zeros(count + 1, dtype=np.int64)
    args = (model.edge_neighbour_offset, model.edge_neighbour, model.x_rest, reach, distance, queue)
    _paths_within(*args, sizes, offset, np.zeros(0, dtype=np.int32), False)
    np.cumsum(sizes, out=offset[1:])
    vertices = np.zeros(offset[-1], dtype=np.int32)
    _paths_within(*args, sizes, offset, vertices, True)
    return offset, vertices


@njit(cache=True, parallel=True)
def _paths_within(offset, neighbour, x, reach, distance, queue, sizes, row_offset, rows, fill):
    """Count (``fill`` False: into ``sizes``) or write (into ``rows`` at ``row_offset``, ascending) the vertices
    within path length ``reach`` [m] of each vertex (shortest paths over the rest edges)."""
    for source in prange(x.shape[0]):
        thread = get_thread_id()
        dist, seen = distance[thread], queue[thread]
        dist[source], seen[0], found = 0.0, source, 1
        changed = True
        while changed:  # Bellman-Ford over the vertices reached so far, each of which is listed once
            changed, i = False, 0
            while i < found:
                p = seen[i]
                i += 1
                for k in range(offset[p], offset[p + 1]):
                    q = neighbour[k]
                    dx, dy, dz = x[q, 0] - x[p, 0], x[q, 1] - x[p, 1], x[q, 2] - x[p, 2]
                    d = dist[p] + np.sqrt(dx * dx + dy * dy + dz * dz)
                    if d <= reach and d < dist[q]:
                        if dist[q] == np.inf:
                            seen[found] = q
                            found += 1
                        dist[q], changed = d, True
        if fill:
            rows[row_offset[source] : row_offset[source] + found] = np.sort(seen[:found])
        else:
            sizes[source] = found
        for i in range(found):
            dist[seen[i]] = np.inf


@njit(cache=True)
def _within(offset, vertices, p, q):
    """Whether q is in p's row of the ascending CSR (offset, vertices)."""
    row = vertices[offset[p] : offset[p + 1]]
    i = np.searchsorted(row, q)
    return i < row.shape[0] and row[i] == q


@njit(cache=True, parallel=True)
def _mark_one_layer(pairs, triangles, edges, layer_offset, layer, x_rest, separation, one_layer):
    """one_layer[k] = whether pair k is of one layer: closer than ``separation`` [m] at rest, and near along the
    cloth (a vertex of each in the other's row of ``layer_neighbours``)."""
    for k in prange(pairs.shape[0]):
        one_layer[k] = False
        if _stencil(pairs[k], triangles, edges, x_rest)[8] >= separation * separation:
            continue
        if pairs[k, 0] == PAIR_VERTEX_TRIANGLE:
            first = (pairs[k, 1], pairs[k, 1])
            second = (triangles[pairs[k, 2], 0], triangles[pairs[k, 2], 1], triangles[pairs[k, 2], 2])
        else:
            first = (edges[pairs[k, 1], 0], edges[pairs[k, 1], 1])
            second = (edges[pairs[k, 2], 0], edges[pairs[k, 2], 1], edges[pairs[k, 2], 1])
        near = False
        for p in first:
            for q in second:
                near |= _within(layer_offset, layer, p, q)
        one_layer[k] = near


@njit(cache=True, inline="always")
def _mean_move(x_from, x_to, inv_mass, move):
    """move = the mean displacement [m] of the free particles from x_from to x_to, or zero if a particle is pinned."""
    sx, sy, sz, free = 0.0, 0.0, 0.0, 0
    for p in range(x_from.shape[0]):
        if inv_mass[p] > 0.0:
            sx += x_to[p, 0] - x_from[p, 0]
            sy += x_to[p, 1] - x_from[p, 1]
            sz += x_to[p, 2] - x_from[p, 2]
            free += 1
    move[:] = 0.0
    if free == x_from.shape[0] and free > 0:
        move[0], move[1], move[2] = sx / free, sy / free, sz / free


@njit(cache=True, parallel=True)
def _list_margins(reach, list_margin, thickness, margin):
    """margin[p] = ``list_margin * reach[p] + thickness`` [m], how far p may drift before the list is made again."""
    for p in prange(reach.shape[0]):
        margin[p] = list_margin * reach[p] + thickness


@njit(cache=True, inline="always")
def _feature_holds(margin, drift, reach, a, b, c):
    """Whether a feature of vertices a, b, c (repeated for a vertex or an edge) keeps its listed pairs valid:
    its largest margin covers its largest drift plus its largest reach."""
    room = max(margin[a], margin[b], margin[c])
    need = max(drift[a], drift[b], drift[c]) + max(reach[a], reach[b], reach[c])
    return room >= need


@njit(cache=True)
def _screen(x_in, x_out, x_listed, inv_mass, edges, listed, slack, cap, margin, chunk_vertex_offset, chunk_vertex,
            chunk_slack, common, move, drift_move, reach, drift):  # fmt: skip
    """The per-step screening, in one serial sweep (a parallel launch costs more than this at most sizes): return
    ``(capped, expired, visits)``.

    Finds ``move`` (the common move u over the step, only when ``common``); ``reach[p]``, how far [m] particle p
    may move relative to u unless a pair bounds it (that move plus ``slack``, at most ``cap``; ``capped`` counts
    the particles the cap held back); ``drift[p]``, its drift since the list was made relative to the common
    drift ``drift_move``. ``expired``: the list was never made, or a pair outside it may have come within reach,
    because a feature's drift plus its reach outgrew its margin. ``visits``: how many chunks of the list
    ``_near_pairs`` must look into.

    Two features A, B not listed were farther apart than ``thickness + margin_A + margin_B`` (their pads); their
    distance shrank by at most ``drift_A + drift_B`` (weights summing to 1 on each side), and they matter this
    step only when closer than ``thickness + reach_A + reach_B``: then they could touch or cross (``_near_pairs``).
    Vertices are checked, then edges (unless the least margin covers the largest drift plus the largest reach);
    a triangle holds when its edges do (its largest drift and largest reach sit on one of its edges, whose
    margin is at most the triangle's).
    """
    if common:
        _mean_move(x_in, x_out, inv_mass, move)
    capped = 0
    for p in range(x_in.shape[0]):
        dx = x_out[p, 0] - x_in[p, 0] - move[0]
        dy = x_out[p, 1] - x_in[p, 1] - move[1]
        dz = x_out[p, 2] - x_in[p, 2] - move[2]
        relative = np.sqrt(dx * dx + dy * dy + dz * dz)
        reach[p] = 0.0
        if inv_mass[p] > 0.0 or relative > 0.0:  # a pin stays (u = 0 with one), a handle's particle moves
            reach[p] = min(relative + slack, cap)
            capped += relative > cap
    if not listed:
        return capped, True, 0
    _mean_move(x_listed, x_in, inv_mass, drift_move)
    largest_drift = largest_reach = 0.0
    least_margin = np.inf
    for p in range(x_in.shape[0]):
        dx = x_in[p, 0] - x_listed[p, 0] - drift_move[0]
        dy = x_in[p, 1] - x_listed[p, 1] - drift_move[1]
        dz = x_in[p, 2] - x_listed[p, 2] - drift_move[2]
        drift[p] = np.sqrt(dx * dx + dy * dy + dz * dz)
        if not _feature_holds(margin, drift, reach, p, p, p):
            return capped, True, 0
        largest_drift, largest_reach = max(largest_drift, drift[p]), max(largest_reach, reach[p])
        least_margin = min(least_margin, margin[p])
    if largest_drift + largest_reach > least_margin:  # else every edge holds
        for e in range(edges.shape[0]):
            if not _feature_holds(margin, drift, reach, edges[e, 0], edges[e, 1], edges[e, 1]):
                return capped, True, 0
    visits = 0
    for chunk in range(chunk_slack.shape[0]):
        largest_drift = largest_reach = 0.0
        for entry in range(chunk_vertex_offset[chunk], chunk_vertex_offset[chunk + 1]):
            largest_drift = max(largest_drift, drift[chunk_vertex[entry]])
            largest_reach = max(largest_reach, reach[chunk_vertex[entry]])
        visits += chunk_slack[chunk] < 2.0 * (largest_drift + largest_reach)
    return capped, False, visits


@njit(cache=True, inline="always")
def _pad(margin, thickness, p):
    """How far [m] beyond a feature with particle p pairs are looked for: thickness / 2 + its margin."""
    return 0.5 * thickness + margin[p]


@njit(cache=True, parallel=True)
def _triangle_boxes(x, triangles, margin, thickness, lo, hi, sides):
    """Bounding boxes of the triangles grown by their pads; return the hash cell size, the largest box side [m]."""
    for t in prange(triangles.shape[0]):
        a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        pad = max(_pad(margin, thickness, a), _pad(margin, thickness, b), _pad(margin, thickness, c))
        side = 0.0
        for k in range(3):
            lo[t, k] = min(x[a, k], x[b, k], x[c, k]) - pad
            hi[t, k] = max(x[a, k], x[b, k], x[c, k]) + pad
            side = max(side, hi[t, k] - lo[t, k])
        sides[t] = side
    return max(sides.max(), 1e-9) if sides.size else 1.0


@njit(cache=True, inline="always")
def _bucket(i, j, k, table_size):
    return ((i * 73856093) ^ (j * 19349663) ^ (k * 83492791)) % table_size


@njit(cache=True, inline="always")
def _cell_of(value, origin, cell):
    return np.int64(np.floor((value - origin) / cell))


@njit(cache=True)
def _bin_triangles(lo, hi, origin, cell, table_size, triangle_cell, bucket_offset, bucket_entry):
    """Counting sort of the triangles into the hash buckets of the cells holding their boxes' centres."""
    bucket_offset[:] = 0
    for t in range(lo.shape[0]):
        for k in range(3):
            triangle_cell[t, k] = _cell_of(0.5 * (lo[t, k] + hi[t, k]), origin[k], cell)
        bucket_offset[_bucket(triangle_cell[t, 0], triangle_cell[t, 1], triangle_cell[t, 2], table_size) + 1] += 1
    for b in range(table_size):
        bucket_offset[b + 1] += bucket_offset[b]
    for t in range(lo.shape[0]):
        b = _bucket(triangle_cell[t, 0], triangle_cell[t, 1], triangle_cell[t, 2], table_size)
        bucket_entry[bucket_offset[b]] = t
        bucket_offset[b] += 1
    for b in range(table_size, 0, -1):  # the fill advanced every start by its bucket's size: shift back
        bucket_offset[b] = bucket_offset[b - 1]
    bucket_offset[0] = 0


@njit(cache=True, inline="always")
def _boxes_overlap(lo, hi, t, u):
    return (lo[t, 0] <= hi[u, 0] and lo[u, 0] <= hi[t, 0] and lo[t, 1] <= hi[u, 1] and lo[u, 1] <= hi[t, 1]
            and lo[t, 2] <= hi[u, 2] and lo[u, 2] <= hi[t, 2])  # fmt: skip


@njit(cache=True, inline="always")
def _point_near_box(x, v, lo, hi, u, pad):
    return (lo[u, 0] - pad <= x[v, 0] <= hi[u, 0] + pad and lo[u, 1] - pad <= x[v, 1] <= hi[u, 1] + pad
            and lo[u, 2] - pad <= x[v, 2] <= hi[u, 2] + pad)  # fmt: skip


@njit(cache=True, inline="always")
def _edge_pad(edges, e, margin, thickness):
    return max(_pad(margin, thickness, edges[e, 0]), _pad(margin, thickness, edges[e, 1]))


@njit(cache=True, inline="always")
def _edges_near(x, edges, e, f, reach):
    """Whether the boxes of edges e and f, one grown by ``reach`` [m], overlap."""
    for k in range(3):
        a0, a1 = x[edges[e, 0], k], x[edges[e, 1], k]
        b0, b1 = x[edges[f, 0], k], x[edges[f, 1], k]
        if min(a0, a1) - reach > max(b0, b1) or min(b0, b1) - reach > max(a0, a1):
            return False
    return True


@njit(cache=True, inline="always")
def _in_flat_tile(tiles, t, u):
    """Whether triangles t and u lie in one flat tile (``tiles``: the grid, vertices' and triangles' grid
    coordinates, flat and used tiles, as ``clothsim.sim.flat_tiles`` has them)."""
    grid, _, ij, flat, used = tiles
    if ij.shape[0] == 0:
        return False
    return flat_tile_around(grid, flat, used, min(ij[t, 0], ij[u, 0]), max(ij[t, 1], ij[u, 1]),
                            min(ij[t, 2], ij[u, 2]), max(ij[t, 3], ij[u, 3]))  # fmt: skip


@njit(cache=True, inline="always")
def _feature_pairs(t, u, triangles, triangle_edges, edges, vertex_owner, edge_owner, same, x, lo, hi, margin,
                   thickness, tiles, out, out_distance, start, capacity):  # fmt: skip
    """Count the feature pairs of triangles t and u that share no vertex (``same``: a stitched particle's class is
    its vertex), lie in no common flat tile (``tiles``: ``_in_flat_tile``'s) and are within
    ``thickness`` plus both features' margins; store them and their distances [m] from row ``start`` of out and
    out_distance."""
    grid, vertex_ij, _, flat, used = tiles
    found = 0
    for side in range(2):
        first, second = (t, u) if side == 0 else (u, t)
        # vertices owned by first against triangle second
        for a in range(3):
            v = triangles[first, a]
            if vertex_owner[v] != first or same[v] == same[triangles[second, 0]] or (
                    same[v] == same[triangles[second, 1]] or same[v] == same[triangles[second, 2]]):  # fmt: skip
                continue
            if not _point_near_box(x, v, lo, hi, second, _pad(margin, thickness, v)):
                continue
            i1, i2, i3 = triangles[second, 0], triangles[second, 1], triangles[second, 2]
            if common_flat_tile(grid, vertex_ij, flat, used, v, v, v, i1, i2, i3):
                continue
            reach = thickness + margin[v] + max(margin[i1], margin[i2], margin[i3])
            d2 = point_triangle_closest(x[v, 0], x[v, 1], x[v, 2], x[i1, 0], x[i1, 1], x[i1, 2], x[i2, 0], x[i2, 1],
                                        x[i2, 2], x[i3, 0], x[i3, 1], x[i3, 2])[0]  # fmt: skip
            if d2 > reach * reach:
                continue
            if start + found < capacity:
                out[start + found, 0], out[start + found, 1], out[start + found, 2] = PAIR_VERTEX_TRIANGLE, v, second
                out_distance[start + found] = np.sqrt(d2)
            found += 1
    # edges owned by t against edges owned by u
    for a in range(3):
        e = triangle_edges[t, a]
        if edge_owner[e] != t:
            continue
        for b in range(3):
            f = triangle_edges[u, b]
            if edge_owner[f] != u:
                continue
            e0, e1, f0, f1 = same[edges[e, 0]], same[edges[e, 1]], same[edges[f, 0]], same[edges[f, 1]]
            if e0 == f0 or e0 == f1 or e1 == f0 or e1 == f1:
                continue
            pad = _edge_pad(edges, e, margin, thickness) + _edge_pad(edges, f, margin, thickness)
            if not _edges_near(x, edges, e, f, pad):
                continue
            i0, i1, i2, i3 = edges[e, 0], edges[e, 1], edges[f, 0], edges[f, 1]
            if common_flat_tile(grid, vertex_ij, flat, used, i0, i1, i1, i2, i3, i3):
                continue
            reach = thickness + max(margin[i0], margin[i1]) + max(margin[i2], margin[i3])
            d2 = segment_segment_closest(x[i0, 0], x[i0, 1], x[i0, 2], x[i1, 0], x[i1, 1], x[i1, 2], x[i2, 0],
                                         x[i2, 1], x[i2, 2], x[i3, 0], x[i3, 1], x[i3, 2])[0]  # fmt: skip
            if d2 > reach * reach:
                continue
            if start + found < capacity:
                out[start + found, 0], out[start + found, 1], out[start + found, 2] = PAIR_EDGE_EDGE, e, f
                out_distance[start + found] = np.sqrt(d2)
            found += 1
    return found


@njit(cache=True, parallel=True)
def _find_pairs(triangles, triangle_edges, edges, vertex_owner, edge_owner, same, x, lo, hi, triangle_cell,
                table_size, bucket_offset, bucket_entry, margin, thickness, tiles, found, found_distance,
                count):  # fmt: skip
    """Write the feature pairs of triangle t with the triangles after it whose boxes overlap into ``found[t]``.

    A box is no wider than a cell, so overlapping boxes have their centres in neighbouring cells.
    ``count[t]`` is the number of pairs, also where it exceeds ``found``'s capacity (nothing is
    written past it). Returns the largest count.
    """
    capacity = found.shape[1]
    for t in prange(triangles.shape[0]):
        t = np.int64(t)
        total = 0
        # the cell itself (u > t) and the 13 neighbours after it in lexicographic order: each pair once
        for neighbour in range(13, 27):
            di, dj, dk = neighbour // 9 - 1, (neighbour // 3) % 3 - 1, neighbour % 3 - 1
            i, j, k = triangle_cell[t, 0] + di, triangle_cell[t, 1] + dj, triangle_cell[t, 2] + dk
            b = _bucket(i, j, k, table_size)
            for entry in range(bucket_offset[b], bucket_offset[b + 1]):
                u = np.int64(bucket_entry[entry])
                if (neighbour == 13 and u <= t) or triangle_cell[u, 0] != i or triangle_cell[u, 1] != j or (
                        triangle_cell[u, 2] != k):  # fmt: skip
                    continue
                if _boxes_overlap(lo, hi, t, u) and not _in_flat_tile(tiles, t, u):
                    total += _feature_pairs(t, u, triangles, triangle_edges, edges, vertex_owner, edge_owner, same,
                                            x, lo, hi, margin, thickness, tiles, found[t], found_distance[t], total,
                                            capacity)  # fmt: skip
        count[t] = total
    return count.max() if count.size else 0


@njit(cache=True, parallel=True)
def _compact(found, found_distance, count, offset, pairs, distance):
    """Concatenate the rows ``found[t, :count[t]]`` into ``pairs`` and their distances into ``distance``;
    ``offset`` gets the running sums."""
    offset[0] = 0
    for t in range(count.shape[0]):
        offset[t + 1] = offset[t] + count[t]
    for t in prange(count.shape[0]):
        for k in range(count[t]):
            for c in range(3):
                pairs[offset[t] + k, c] = found[t, k, c]
            distance[offset[t] + k] = found_distance[t, k]


@njit(cache=True, inline="always")
def _stencil(pair, triangles, edges, x):
    """The pair's four particles, weights c_k (sum 0) with ``sum c_k x_k`` = the gap vector, and its squared length."""
    if pair[0] == PAIR_VERTEX_TRIANGLE:
        v, tri = pair[1], pair[2]
        i0, i1, i2, i3 = v, triangles[tri, 0], triangles[tri, 1], triangles[tri, 2]
        d2, wa, wb, wc = point_triangle_closest(x[i0, 0], x[i0, 1], x[i0, 2], x[i1, 0], x[i1, 1], x[i1, 2],
                                                x[i2, 0], x[i2, 1], x[i2, 2], x[i3, 0], x[i3, 1], x[i3, 2])  # fmt: skip
        return i0, i1, i2, i3, 1.0, -wa, -wb, -wc, d2
    e, f = pair[1], pair[2]
    i0, i1, i2, i3 = edges[e, 0], edges[e, 1], edges[f, 0], edges[f, 1]
    d2, s, t = segment_segment_closest(x[i0, 0], x[i0, 1], x[i0, 2], x[i1, 0], x[i1, 1], x[i1, 2],
                                       x[i2, 0], x[i2, 1], x[i2, 2], x[i3, 0], x[i3, 1], x[i3, 2])  # fmt: skip
    return i0, i1, i2, i3, 1.0 - s, s, t - 1.0, -t, d2


@njit(cache=True, inline="always")
def _pair_vertices(pair, triangles, edges):
    """The pair's particles: (i0, i0) and (i1, i2, i3) for a vertex and a triangle, (i0, i1) and (i2, i3) for edges."""
    if pair[0] == PAIR_VERTEX_TRIANGLE:
        tri = pair[2]
        return pair[1], pair[1], triangles[tri, 0], triangles[tri, 1], triangles[tri, 2]
    e, f = pair[1], pair[2]
    return edges[e, 0], edges[e, 1], edges[f, 0], edges[f, 1], edges[f, 1]


@njit(cache=True, inline="always")
def _closing(reach, a0, a1, b0, b1, b2):
    """How far [m] a pair's features can approach over the step: the largest reach on each side, summed."""
    return max(reach[a0], reach[a1]) + max(reach[b0], reach[b1], reach[b2])


@njit(cache=True, parallel=True)
def _near_pairs(pairs, triangles, edges, x, list_distance, one_layer, drift, reach, span, chunk_vertex_offset,
                chunk_vertex, chunk_slack, distance, flag, chunk_start, near):  # fmt: skip
    """Write the indices of the pairs that may bound a vertex or be repelled this step into ``near`` (in list
    order), their distances at x [m] into ``distance``; return how many. ``flag`` and ``chunk_start`` are scratch.

    Its features move at most their reach, so a pair at distance d can close it (and must bound its vertices)
    only while ``d < reach_A + reach_B``, and end closer than ``span`` (to be repelled) only while
    ``d < span + reach_A + reach_B``, which pairs of one layer (``one_layer``) never are. d is at least
    the listed distance less ``drift_A + drift_B``, which settles most pairs without geometry, and a whole
    chunk of the list (``_chunk_vertices``) at once when its slack is at least twice its vertices' largest drift
    plus their largest reach: a resting or slowly moving sheet's own pairs, however fine the mesh, are not even visited.
    """
    chunks = chunk_slack.shape[0]
    # flag each chunk's pairs and count them, then write each chunk's indices from its running start
    chunk_start[0] = 0
    for chunk in prange(chunks):
        largest_drift = largest_reach = 0.0
        for entry in range(chunk_vertex_offset[chunk], chunk_vertex_offset[chunk + 1]):
            largest_drift = max(largest_drift, drift[chunk_vertex[entry]])
            largest_reach = max(largest_reach, reach[chunk_vertex[entry]])
        found = 0
        if chunk_slack[chunk] < 2.0 * (largest_drift + largest_reach):
            for k in range(chunk * CHUNK_PAIRS, min(pairs.shape[0], (chunk + 1) * CHUNK_PAIRS)):
                a0, a1, b0, b1, b2 = _pair_vertices(pairs[k], triangles, edges)
                lower = list_distance[k] - max(drift[a0], drift[a1]) - max(drift[b0], drift[b1], drift[b2])
                closing = _closing(reach, a0, a1, b0, b1, b2)
                flag[k] = lower < closing + (0.0 if one_layer[k] else span)
                found += flag[k]
        chunk_start[chunk + 1] = found
    for chunk in range(chunks):
        chunk_start[chunk + 1] += chunk_start[chunk]
    for chunk in prange(chunks):
        at = chunk_start[chunk]
        if chunk_start[chunk + 1] == at:
            continue  # nothing flagged (or not visited)
        for k in range(chunk * CHUNK_PAIRS, min(pairs.shape[0], (chunk + 1) * CHUNK_PAIRS)):
            if flag[k]:
                near[at] = k
                at += 1
    total = chunk_start[chunks]
    _near_distances(pairs, near[:total], triangles, edges, x, distance)
    return total


@njit(cache=True, parallel=True)
def _near_distances(pairs, near, triangles, edges, x, distance):
    for a in prange(near.shape[0]):
        k = near[a]
        distance[k] = np.sqrt(_stencil(pairs[k], triangles, edges, x)[8])


@njit(cache=True, inline="always")
def _spread(x_in, x_out, a0, a1, b0, b1, b2):
    """The largest distance [m] of a pair's vertex moves from their mean: over the linear step the features can
    approach by at most twice this, whatever they move in common (the module docstring's step 3, with the pair's
    own mean move for u)."""
    wx = wy = wz = 0.0
    for i in (a0, a1, b0, b1, b2):
        wx += x_out[i, 0] - x_in[i, 0]
        wy += x_out[i, 1] - x_in[i, 1]
        wz += x_out[i, 2] - x_in[i, 2]
    wx, wy, wz = wx / 5.0, wy / 5.0, wz / 5.0
    largest = 0.0
    for i in (a0, a1, b0, b1, b2):
        dx = x_out[i, 0] - x_in[i, 0] - wx
        dy = x_out[i, 1] - x_in[i, 1] - wy
        dz = x_out[i, 2] - x_in[i, 2] - wz
        largest = max(largest, dx * dx + dy * dy + dz * dz)
    return np.sqrt(largest)


@njit(cache=True, parallel=True)
def _vertex_bounds(pairs, near, triangles, edges, x_in, x_out, distance, reach, fraction, bound, partial, relative):
    """Lower bound[i] to ``fraction`` times the distance [m] of each near pair involving vertex i that could close
    it: whose vertices' reaches could, and (``relative``) whose vertices' moves x_in -> x_out spread more than
    ``fraction`` of it (``_spread``: a sheet moving as one does not close its own pairs, however fast). Return how
    many bounds fell.

    Each thread takes the minimum into its own row of ``partial`` (threads x particles, scratch), then the rows
    are merged: a scatter without atomics.
    """
    for row in prange(partial.shape[0]):
        partial[row, :] = bound
    for a in prange(near.shape[0]):
        k = near[a]
        a0, a1, b0, b1, b2 = _pair_vertices(pairs[k], triangles, edges)
        if distance[k] > _closing(reach, a0, a1, b0, b1, b2):
            continue
        if relative and _spread(x_in, x_out, a0, a1, b0, b1, b2) < fraction * distance[k]:
            continue
        row = get_thread_id()
        d = fraction * distance[k]
        for i in (a0, a1, b0, b1, b2):
            partial[row, i] = min(partial[row, i], d)
    fell = 0
    for i in prange(bound.shape[0]):
        least = bound[i]
        for row in range(partial.shape[0]):
            least = min(least, partial[row, i])
        if least < bound[i]:
            bound[i] = least
            fell += 1
    return fell


@njit(cache=True, parallel=True)
def _repel(pairs, near, triangles, edges, x_in, x, inv_mass, thickness, friction, one_layer, flag, active, slab_of,
           slab_offset, slab_pair, settle):  # fmt: skip
    """Push near pairs closer than ``thickness`` apart, with friction (module docstring); return how many were.

    Pairs of one layer (``one_layer``, ``_mark_one_layer``) are skipped. The Gauss-Seidel sweeps run slab by slab
    (``_slab_pairs``): the even slabs side by side, then the odd ones, so the result does not depend on the threads.
    ``flag``, ``active`` and ``slab_of`` are scratch.
    """
    span2 = (REPULSION_SPAN * thickness) ** 2
    for a in prange(near.shape[0]):  # 1: nearer than the span at x and not of one layer, 3: a contact too
        k = near[a]
        flag[k] = 0
        if not one_layer[k]:
            d2 = _stencil(pairs[k], triangles, edges, x)[8]
            flag[k] = (1 if d2 < span2 else 0) + (2 if d2 < thickness * thickness else 0)
    count, contacts, slabs = _slab_pairs(pairs, near, triangles, edges, x, flag, active, slab_of, slab_offset,
                                         slab_pair)  # fmt: skip
    for _ in range(SELF_ITERATIONS):
        for parity in range(2):
            if count >= PARALLEL_REPULSION:
                for j in prange((slabs - parity + 1) // 2):
                    _sweep_slab(pairs, slab_pair, slab_offset, parity + 2 * j, triangles, edges, x_in, x, inv_mass,
                                thickness, friction, settle)  # fmt: skip
            else:  # the same sweep in one thread: a parallel launch costs more than a few hundred pairs
                for s in range(parity, slabs, 2):
                    _sweep_slab(pairs, slab_pair, slab_offset, s, triangles, edges, x_in, x, inv_mass, thickness,
                                friction, settle)  # fmt: skip
    return contacts


@njit(cache=True, inline="always")
def _slab_pairs(pairs, near, triangles, edges, x, flag, active, slab_of, slab_offset, slab_pair):
    """Sort the flagged near pairs (in list order) into slabs across the axis along which they spread most; return
    how many pairs were flagged, how many of them are contacts (flag 3), and how many slabs.

    Slab s holds the pairs whose least coordinate along the axis lies in ``[s w, (s + 1) w)`` from the least one,
    ``w`` at least the widest pair's extent: a pair of slab s has its particles in ``[s w, (s + 2) w)``, so the
    pairs of slabs two apart share no particle (each has one position).
    ``slab_pair[slab_offset[s]:slab_offset[s + 1]]`` are slab s's pairs, in list order."""
    count = contacts = 0
    for k in near:
        if flag[k] != 0:
            active[count] = k
            count += 1
            contacts += flag[k] == 3
    if count == 0:
        return 0, 0, 0
    most = slab_offset.shape[0] - 1
    axis, slabs, width, origin = 0, 0, 0.0, 0.0
    for a in range(3):
        lowest, highest, widest = np.inf, -np.inf, 0.0
        for entry in range(count):
            low, high = _pair_extent(pairs[active[entry]], triangles, edges, x, a)
            lowest, highest, widest = min(lowest, low), max(highest, high), max(widest, high - low)
        # as many slabs as the spread holds pair widths, at most ``most`` (then wider slabs)
        w = max(widest * (1.0 + 1e-9) + 1e-12, (highest - lowest) / (most - 1))
        n = int((highest - lowest) / w) + 1
        if n > slabs:
            axis, slabs, width, origin = a, n, w, lowest
    slab_offset[: slabs + 1] = 0
    for entry in range(count):
        low = _pair_extent(pairs[active[entry]], triangles, edges, x, axis)[0]
        slab_of[entry] = min(int((low - origin) / width), slabs - 1)
        slab_offset[slab_of[entry] + 1] += 1
    for s in range(slabs):
        slab_offset[s + 1] += slab_offset[s]
    for entry in range(count):  # a stable counting sort: slab_offset[s] runs from slab s's start to its end
        s = slab_of[entry]
        slab_pair[slab_offset[s]] = active[entry]
        slab_offset[s] += 1
    for s in range(slabs, 0, -1):
        slab_offset[s] = slab_offset[s - 1]
    slab_offset[0] = 0
    return count, contacts, slabs


@njit(cache=True, inline="always")
def _pair_extent(pair, triangles, edges, x, axis):
    """The least and largest coordinate [m] of the pair's particles along ``axis``."""
    low, high = np.inf, -np.inf
    for i in _pair_vertices(pair, triangles, edges):
        low, high = min(low, x[i, axis]), max(high, x[i, axis])
    return low, high


@njit(cache=True, inline="always")
def _sweep_slab(pairs, slab_pair, slab_offset, s, triangles, edges, x_in, x, inv_mass, thickness, friction, settle):
    """Push slab s's pairs (``_slab_pairs``) in list order."""
    for entry in range(slab_offset[s], slab_offset[s + 1]):
        _push(pairs[slab_pair[entry]], triangles, edges, x_in, x, inv_mass, thickness, friction, settle)


@njit(cache=True, inline="always")
def _push(pair, triangles, edges, x_in, x, inv_mass, thickness, friction, settle):
    """Push one pair closer than ``thickness`` apart along the line between its closest points, with friction."""
    i0, i1, i2, i3, c0, c1, c2, c3, d2 = _stencil(pair, triangles, edges, x)
    if d2 >= thickness * thickness or d2 == 0.0:
        return
    w0, w1, w2, w3 = inv_mass[i0], inv_mass[i1], inv_mass[i2], inv_mass[i3]
    weight = c0 * c0 * w0 + c1 * c1 * w1 + c2 * c2 * w2 + c3 * c3 * w3
    if weight == 0.0:
        return
    d = np.sqrt(d2)
    gx = c0 * x[i0, 0] + c1 * x[i1, 0] + c2 * x[i2, 0] + c3 * x[i3, 0]
    gy = c0 * x[i0, 1] + c1 * x[i1, 1] + c2 * x[i2, 1] + c3 * x[i3, 1]
    gz = c0 * x[i0, 2] + c1 * x[i1, 2] + c2 * x[i2, 2] + c3 * x[i3, 2]
    nx, ny, nz = gx / d, gy / d, gz / d
    push = thickness - d
    # relative motion of the two closest points over the step: friction takes from its tangential part
    ux = uy = uz = 0.0
    for i, c in ((i0, c0), (i1, c1), (i2, c2), (i3, c3)):
        ux += c * (x[i, 0] - x_in[i, 0])
        uy += c * (x[i, 1] - x_in[i, 1])
        uz += c * (x[i, 2] - x_in[i, 2])
    sx, sy, sz = friction_limited_push(push, nx, ny, nz, ux, uy, uz, friction, weight)
    # the push beyond this step's approach undoes an overlap the pair already had: a move, not a velocity
    overlap = (push - min(push, max(0.0, -(ux * nx + uy * ny + uz * nz)))) / weight
    for i, c, w in ((i0, c0, w0), (i1, c1, w1), (i2, c2, w2), (i3, c3, w3)):
        x[i, 0] += c * w * sx
        x[i, 1] += c * w * sy
        x[i, 2] += c * w * sz
        settle[i, 0] += c * w * overlap * nx
        settle[i, 1] += c * w * overlap * ny
        settle[i, 2] += c * w * overlap * nz


@njit(cache=True, parallel=True)
def _apply_bound(x_in, x_out, move, bound, clamped, settle):
    """Shorten every displacement relative to ``move`` to ``bound`` [m]; mark the particles shortened in ``clamped``.

    A shortened move may no longer hold the pushes that undid an old overlap, so all of it becomes velocity: its
    ``settle`` is dropped."""
    for p in prange(x_in.shape[0]):
        dx = x_out[p, 0] - x_in[p, 0] - move[0]
        dy = x_out[p, 1] - x_in[p, 1] - move[1]
        dz = x_out[p, 2] - x_in[p, 2] - move[2]
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        if length > bound[p]:
            scale = bound[p] / length
            x_out[p, 0] = x_in[p, 0] + move[0] + scale * dx
            x_out[p, 1] = x_in[p, 1] + move[1] + scale * dy
            x_out[p, 2] = x_in[p, 2] + move[2] + scale * dz
            clamped[p] = True
            settle[p, 0] = settle[p, 1] = settle[p, 2] = 0.0


@njit(cache=True, parallel=True)
def _add_velocity_change(x_out, x_before, settle, dt, v_out):
    """v_out += (x_out - x_before - settle) / dt: the pass's moves become velocity, but for ``settle``."""
    for p in prange(x_out.shape[0]):
        for k in range(3):
            v_out[p, k] += (x_out[p, k] - x_before[p, k] - settle[p, k]) / dt
