"""Benchmark of the coupled vertical solver (issue 3 §10). Not a test; run by hand::

    .venv/bin/python benchmarks/bench_coupled.py            # R1, scaling, Manchester
    .venv/bin/python benchmarks/bench_coupled.py r1         # one of r1 | scaling | ballasted |
                                                            # manchester

R1: 8-car high-speed train (ice3_8car), 10 x 32 m simply supported box girders (box32_chn with 10
spans), CRTS II slab track, 350 km/h, German low-interference irregularity, dt = 1e-4 s.
Targets: <= 15 s wall on one core after warm-up (numba compiled and cached), fitted exponent of
wall time vs route length (the distance the front axle runs: approach + bridge + exit + train;
medians of three runs) <= 1.1 over 2, 5, 10, 20 spans; Manchester-like coach on one 50 m span
(xia2003_50m) at 120 km/h <= 0.5 s. Ballasted: ICE3 on 3 x 32 m with the ballasted track at
300 km/h (about 6 200 DOFs; a case whose set-up -- stiffness, static equilibrium, stability
estimate -- is a large part of the run).

Reported per case: wall time of the whole ``run_case``, of its time loop, and "setup" = wall -
loop (build, static equilibrium, stability estimate, indices), steps, DOFs and ns per DOF-step of
the time loop.
"""

from __future__ import annotations

import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from ttb.case import build_case  # noqa: E402


def _case(bridge, train, speed, track="slab_crts2", irr="german_low", n_spans=None,
          options=None):
    from ttb import library

    b = library.load("bridge", bridge)
    if n_spans is not None:
        b = b.with_n_spans(n_spans)
    return build_case({"model": "coupled_vertical", "speed_kmh": speed,
                       "bridge": b.model_dump(mode="json", exclude_none=True), "train": train,
                       "track": track, "irregularity": irr, "seed": 1,
                       "options": {"dt_s": 1e-4, **(options or {})}})


def run(case, label):
    from ttb import solver

    t0 = time.perf_counter()
    out = solver.run_case(case)
    wall = time.perf_counter() - t0
    ex = out.extra
    dof_steps = ex["n_dof"] * ex["n_steps"]
    ns = ex["kernel_wall_s"] / dof_steps * 1e9
    print(f"{label:28s} wall {wall:7.2f} s  loop {ex['kernel_wall_s']:7.2f} s  setup "
          f"{wall - ex['kernel_wall_s']:6.2f} s  steps "
          f"{ex['n_steps']:6d}  DOFs {ex['n_dof']:6d}  rail {ex['rail_length_m']:7.1f} m  "
          f"route {ex['route_length_m']:7.1f} m  "
          f"{ns:6.1f} ns/DOF-step", flush=True)
    return wall, ex


def main(which):
    # warm-up (compilation / cache load)
    run(_case("box32_chn", "ice3_8car", 350, n_spans=1), "warm-up")
    if which in ("all", "r1"):
        run(_case("box32_chn", "ice3_8car", 350, n_spans=10), "R1 10x32 m, ICE3, 350 km/h")
    if which in ("all", "scaling"):
        rows = []
        for n in (2, 5, 10, 20):
            reps = [run(_case("box32_chn", "ice3_8car", 350, n_spans=n), f"R1 {n} spans run {r}")
                    for r in range(1, 4)]
            w = float(np.median([r[0] for r in reps]))
            loop = float(np.median([r[1]["kernel_wall_s"] for r in reps]))
            ex = reps[0][1]
            print(f"R1 {n} spans (median of 3)      wall {w:7.2f} s  loop {loop:7.2f} s  route "
                  f"{ex['route_length_m']:7.1f} m", flush=True)
            rows.append((ex["route_length_m"], w, loop))
        L = np.log([r[0] for r in rows])
        for j, name in ((1, "wall"), (2, "loop")):
            p = np.polyfit(L, np.log([r[j] for r in rows]), 1)
            print(f"fitted exponent of {name} time vs route length: {p[0]:.3f}")
    if which in ("all", "ballasted"):
        run(_case("box32_chn", "ice3_8car", 300, track="ballasted_zhai", n_spans=3),
            "ICE3 3x32 m ballasted, 300")
    if which in ("all", "manchester"):
        single = {"name": "manchester_single", "description": "one Manchester benchmark coach",
                  "kind": "formation", "vehicles": [{"vehicle": "manchester_benchmark_coach"}]}
        run(_case("xia2003_50m", single, 120, track="slab_crts2"),
            "Manchester coach, 50 m, 120")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "all"))
