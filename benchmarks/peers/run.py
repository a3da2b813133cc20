"""clothsim against the engines a user would pick instead, in one run on the same scene; writes benchmarks/RESULTS.md.

Makes the peers' own environment first (``benchmarks/peers/.venv`` from ``requirements.txt``; they are not
clothsim's dependencies), then runs every engine in a process of its own (``worker.py``): clothsim's in the
project's environment, the peers in theirs. Per engine: a motion check at N = 32 (60 frames against the NumPy
reference, ``compare.py``), then the timing at each N. Run: ``make peers`` (about 10 minutes).
"""

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
PEERS_PYTHON = HERE / ".venv" / "bin" / "python"
PROJECT_PYTHON = ROOT / ".venv" / "bin" / "python"
RESULTS = ROOT / "benchmarks" / "RESULTS.md"

sys.path.insert(0, str(HERE))
from compare import MATCH_FRAME, MATCH_TOLERANCE, MEAN_TOLERANCE, TOP_TOLERANCE, compare  # noqa: E402

# (module, label); clothsim's first, the reference last
ENGINES = [
    ("clothsim_symplectic", "clothsim symplectic Euler"),
    ("clothsim_xpbd", "clothsim XPBD"),
    ("clothsim_default", "clothsim default (implicit Euler)"),
    ("warp", "Warp (CPU), spring kernel"),
    ("taichi", "Taichi (CPU), spring kernel"),
    ("newton_xpbd", "Newton XPBD (CPU)"),
    ("newton_vbd", "Newton VBD (CPU)"),
    ("pypbd", "pypbd cloth"),
    ("numpy_reference", "NumPy"),
]
CLOTHSIM = ("clothsim_symplectic", "clothsim_xpbd", "clothsim_default")
CHECK_N, CHECK_FRAMES = 32, 60


def ensure_environment() -> None:
    """Create the peers' virtual environment once, with the pinned packages."""
    stamp = HERE / ".venv" / "requirements.txt"
    wanted = (HERE / "requirements.txt").read_text()
    if stamp.exists() and stamp.read_text() == wanted:
        return
    print("making the peers' environment in benchmarks/peers/.venv ...", flush=True)
    subprocess.run([sys.executable, "-m", "venv", str(HERE / ".venv")], check=True)
    subprocess.run([str(PEERS_PYTHON), "-m", "pip", "install", "--quiet", "-r", str(HERE / "requirements.txt")],
                   check=True)  # fmt: skip
    stamp.write_text(wanted)


def run_worker(engine: str, n: int, out: Path, mode: list[str], timeout: float) -> dict:
    """Run worker.py for one engine; return its JSON, or ``{"error": why}``."""
    python = PROJECT_PYTHON if engine.startswith("clothsim") else PEERS_PYTHON
    command = [str(python), str(HERE / "worker.py"), engine, str(n), str(out), *mode]
    try:
        done = subprocess.run(command, cwd=HERE, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"error": f"no result within {timeout:.0f} s"}
    if done.returncode != 0:
        lines = [line for line in done.stderr.strip().splitlines() if line.strip()]
        return {"error": lines[-1] if lines else f"exit code {done.returncode}"}
    return json.loads(out.read_text())


def machine() -> str:
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor())  # fmt: skip
    memory = next((int(line.split()[1]) / 2**20 for line in Path("/proc/meminfo").read_text().splitlines()
                   if line.startswith("MemTotal")), 0.0)  # fmt: skip
    return f"{cpu}, {os.cpu_count()} cores, {memory:.0f} GiB, {platform.system()} {platform.release()}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[32, 64, 128, 256])
    parser.add_argument("--budget", type=float, default=3.0, help="wall seconds of timed steps per engine and N")
    parser.add_argument("--engines", nargs="+", default=[name for name, _ in ENGINES])
    args = parser.parse_args()
    ensure_environment()
    labels = dict(ENGINES)
    unknown = sorted(set(args.engines) - set(labels))
    if unknown:
        parser.error(f"unknown engine {', '.join(unknown)}; the engines: {', '.join(labels)}")
    # the NumPy reference always runs: every engine's motion is checked against it
    engines = [name for name, _ in ENGINES if name in args.engines or name == "numpy_reference"]
    checks, timings = {}, {}
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        runs = {}
        for engine in engines:
            out = scratch / f"{engine}-check.json"
            runs[engine] = run_worker(engine, CHECK_N, out, ["--frames", str(CHECK_FRAMES)], timeout=900)
            print(f"check  {engine:<20s} {runs[engine].get('error', 'ok')}", flush=True)
        reference = np.load(scratch / "numpy_reference-check.npz")
        for engine in engines:
            if "error" in runs[engine]:
                checks[engine] = {"error": runs[engine]["error"]}
                continue
            snapshots = np.load(scratch / f"{engine}-check.npz")
            checks[engine] = compare(snapshots["positions"], reference["positions"], int(reference["every"]),
                                     runs[engine]["same_math"])  # fmt: skip
        for n in args.sizes:
            for engine in engines:
                if "error" in runs[engine]:
                    continue
                result = run_worker(engine, n, scratch / f"{engine}-{n}.json", ["--budget", str(args.budget)],
                                    timeout=600)  # fmt: skip
                timings[(engine, n)] = result
                rate = result.get("steps_per_second")
                print(f"N={n:<4d} {engine:<20s} " + (f"{rate:,.0f} steps/s" if rate else result["error"]), flush=True)
    (HERE / "results.json").write_text(json.dumps(
        {"machine": machine(), "checks": checks, "runs": runs,
         "timings": [{"engine": e, "n": n, **r} for (e, n), r in timings.items()]}, indent=1))  # fmt: skip
    RESULTS.write_text(report(engines, labels, runs, checks, timings, args.sizes))
    print(f"wrote {RESULTS.relative_to(ROOT)}")


def report(engines, labels, runs, checks, timings, sizes) -> str:
    """The markdown of RESULTS.md."""
    lines = [
        "# clothsim and its peers on one scene",
        "",
        f"Written by `benchmarks/peers/run.py` on {time.strftime('%Y-%m-%d')}. Machine: {machine()}.",
        "",
        "Scene (`benchmarks/peers/scene.py`): an N x N cloth, 1 m square, 24-neighbour springs (200 / 50 / 20 N/m),",
        "0.2 kg/m^2, air damping 0.5 1/s, dropped from 0.9 m over a sphere (r = 0.35 m) on a floor, frictionless",
        "contact 2 mm off both, 1/60 s frames. Explicit engines run `40 N / 32` substeps a frame (0.7 of the",
        "stability limit); the others the substeps named. Self-collision off (no peer has it).",
        "`sim s/s` is simulated seconds per wall second (steps/s x dt); `first step` is the first step's wall time,",
        "compiling or loading kernels, not in the timing; `x clothsim` is clothsim's best sim s/s at that N over the",
        "engine's (above 1: clothsim is faster); `x same method` is the same with clothsim's engine of the engine's",
        "kind (explicit: clothsim symplectic Euler at the same dt, so also the steps/s ratio; the others: clothsim",
        "XPBD).",
        "",
        "## Engines",
        "",
        "| engine | method | threads | versions |",
        "|---|---|---|---|",
    ]
    for e in engines:
        run = runs[e]
        if "error" in run:
            lines.append(f"| {labels[e]} | not run: {run['error']} | | |")
            continue
        versions = ", ".join(f"{k} {v}" for k, v in run["versions"].items())
        lines.append(f"| {labels[e]} | {run['method']} | {run['threads']} | {versions} |")
    for n in sizes:
        best = max((timings[(c, n)].get("sim_seconds_per_second", 0.0) for c in CLOTHSIM if (c, n) in timings),
                   default=0.0)  # fmt: skip
        lines += ["", f"## N = {n} ({n * n:,} particles)", "",
                  "| engine | substeps | steps/s | sim s/s | x clothsim | x same method | first step [s] |",
                  "|---|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
        for e in engines:
            r = timings.get((e, n))
            if r is None:
                continue
            if "error" in r:
                lines.append(f"| {labels[e]} | | {r['error']} | | | | |")
                continue
            ratio = best / r["sim_seconds_per_second"]
            twin = timings.get((CLOTHSIM[0] if r["same_math"] else CLOTHSIM[1], n), {})
            same = twin.get("sim_seconds_per_second", 0.0) / r["sim_seconds_per_second"]
            lines.append(f"| {labels[e]} | {r['substeps']} | {r['steps_per_second']:,.0f} | "
                         f"{r['sim_seconds_per_second']:.3g} | {ratio:.2f} | {same:.2f} | "
                         f"{r['first_step_seconds']:.2f} |")  # fmt: skip
    lines += ["", f"## Same motion? (N = {CHECK_N}, {CHECK_FRAMES} frames, against NumPy)", "",
              f"Same math: the largest particle distance at frame {MATCH_FRAME} must stay below {MATCH_TOLERANCE:g} m.",
              f"Every engine: at frame {CHECK_FRAMES} the mean height within {MEAN_TOLERANCE:g} m and the top within",
              f"{TOP_TOLERANCE:g} m of the reference's (the cloth draped, not exploded or fallen through).", "",
              "| engine | same math | gap at frame 20 [m] | gap at frame 60 [m] | mean z [m] | top z [m] | verdict |",
              "|---|---|---:|---:|---:|---:|---|"]  # fmt: skip
    for e in engines:
        c = checks[e]
        if "error" in c:
            lines.append(f"| {labels[e]} | | | | | | not run |")
            continue
        same = runs[e]["same_math"]
        match = f"{c['match_gap']:.2g}" if same else "-"
        verdict = ("matches" if c["matches"] else "DIFFERS") if same else ("drapes alike" if c["drape_agrees"]
                                                                           else "DRAPES DIFFERENTLY")  # fmt: skip
        if same and c["matches"] and not c["drape_agrees"]:
            verdict += ", drape differs"
        lines.append(f"| {labels[e]} | {'yes' if same else 'no'} | {match} | {c['largest_gap'][-1]:.2g} | "
                     f"{c['mean_z']:.3f} | {c['top_z']:.3f} | {verdict} |")  # fmt: skip
    ref = checks.get("numpy_reference", {})
    if "mean_z_reference" in ref:
        lines.append(f"\nReference at frame {CHECK_FRAMES}: mean z {ref['mean_z_reference']:.3f} m, "
                     f"top z {ref['top_z_reference']:.3f} m.")  # fmt: skip
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
