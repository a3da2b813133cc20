"""The machine's floor for the explicit spring step: what the hardware allows, against what clothsim takes.

Measures, in one run: memory bandwidth (a STREAM-like triad over arrays far larger than the caches, and the
same at the size of an N x N cloth's spring arrays), floating-point throughput (independent fused
multiply-adds, vectorised, and the square roots and divisions a spring needs), all in numba on every thread. Then it
counts what one spring costs in clothsim's symplectic Euler kernel (``clothsim.sim.springs.spring_force``,
visited from both ends): bytes streamed and flops, and prints the floor ``max(bytes / bandwidth, flops /
throughput)`` next to the measured ns per spring. Run: ``.venv/bin/python benchmarks/floor.py``.
"""

import argparse
import sys
from pathlib import Path

import numba
import numpy as np
from numba import njit, prange

sys.path.insert(0, str(Path(__file__).parent))
from clothsim.sim.state import initial_state  # noqa: E402
from clothsim.solvers import make_solver  # noqa: E402

from step import best_of, sphere_scene, time_steps  # noqa: E402

# One visit of one spring from particle p (a spring is visited twice, from p and from q):
# streamed: the neighbour index (int32), rest length and stiffness (float64) = 20 bytes; x_q is gathered from
# a 24-byte row that neighbouring visits share (cached), x_p is held in registers.
BYTES_PER_VISIT = 4 + 8 + 8
# flops: d = x_q - x_p (3), |d|^2 (5), L - L0 (1), k (L - L0) (1), f += scale d (6): 16, plus a sqrt and a divide
FLOPS_PER_VISIT = 16
ROOTS_PER_VISIT = 2  # one sqrt, one division


@njit(cache=True, parallel=True)
def triad(a, b, c, s):
    for i in prange(a.shape[0]):
        a[i] = b[i] + s * c[i]


@njit(cache=True, parallel=True, fastmath={"contract"})
def fma_throughput(repeats, lanes):
    """``repeats`` rounds of 128 independent multiply-adds on each of ``lanes`` lanes, which LLVM vectorises
    (the spring gather is vectorised too: ``clothsim.sim.springs``); returns a checksum."""
    total = 0.0
    for lane in prange(lanes):
        acc = np.ones(128)
        m = 0.999999 + lane * 1e-12
        for _ in range(repeats):
            for k in range(128):
                acc[k] = acc[k] * m + 1e-7
        total += acc.sum()
    return total


@njit(cache=True, parallel=True)
def root_throughput(x, out):
    """out = k (sqrt(x) - 1) / sqrt(x): a sqrt and a division per element, vectorisable as in a spring."""
    for i in prange(x.shape[0]):
        r = np.sqrt(x[i])
        out[i] = 2.0 * (r - 1.0) / r


def bandwidth(elements: int) -> float:
    """Triad bandwidth [bytes/s] over three float64 arrays of ``elements`` (24 bytes moved per element), repeated
    to move at least 800 MB so that the threads' start-up does not count."""
    a, b, c = np.zeros(elements), np.ones(elements), np.ones(elements)
    repeats = max(1, 2**25 // elements)

    def run():
        for _ in range(repeats):
            triad(a, b, c, 3.0)

    return 24 * elements * repeats / best_of(run)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[64, 128, 256])
    args = parser.parse_args()
    threads = numba.get_num_threads()
    dram = bandwidth(2**25)  # 3 x 256 MiB
    lanes = 64 * threads
    fma_seconds = best_of(lambda: fma_throughput(20_000, lanes))
    flops = 2 * 128 * 20_000 * lanes / fma_seconds
    x, out = np.random.default_rng(0).uniform(0.5, 2.0, 2**22), np.zeros(2**22)
    roots = x.size / best_of(lambda: root_throughput(x, out))
    print(f"# {threads} numba threads: DRAM triad {dram / 1e9:.1f} GB/s, SIMD FMA {flops / 1e9:.1f} GFLOP/s, "
          f"sqrt + divide {roots / 1e6:.0f} M/s")  # fmt: skip
    print(f"# one spring (two visits): {2 * BYTES_PER_VISIT} bytes, {2 * FLOPS_PER_VISIT} flops, "
          f"{ROOTS_PER_VISIT} sqrt + divide")  # fmt: skip
    print(f"{'N':>5} {'springs':>8} {'cache GB/s':>10} {'floor ns':>9} {'bound':>7} {'measured ns':>12} {'/ floor':>8}")
    solver = make_solver("symplectic_euler")
    for n in args.sizes:
        model = sphere_scene(n)
        springs = model.spring_count
        # the spring arrays' own size decides which level of the memory hierarchy feeds them
        in_cache = bandwidth(max(1, 2 * springs * BYTES_PER_VISIT // 24))
        memory = 2 * BYTES_PER_VISIT / in_cache
        compute = 2 * FLOPS_PER_VISIT / flops + 2 / roots
        floor = max(memory, compute)
        a, b = initial_state(model), initial_state(model)
        dt = 1.0 / 60.0 / (40 * n / 32)
        rate = time_steps(lambda: solver.step(model, a, b, dt), 1.0)
        measured = 1.0 / (rate * springs)
        bound = "memory" if memory >= compute else "compute"
        print(f"{n:>5} {springs:>8} {in_cache / 1e9:>10.1f} {floor * 1e9:>9.2f} {bound:>7} {measured * 1e9:>12.2f} "
              f"{measured / floor:>7.1f}x")  # fmt: skip


if __name__ == "__main__":
    main()
