"""Static equilibrium start of the whole system (vehicles on track on bridge).

References (independent of the implementation):

* statics of the vehicle: a car body symmetric about its centre on two bogies, each on two
  wheelsets, left/right symmetric, is statically determinate in bounce/pitch/roll, so every
  wheel carries half its axle load, (Mc + 2 Mt + 4 Mw) g / 8, whatever the track and bridge
  deflection under it (issue 3 §9: <= 0.1 %);
* no start-up transient: started from the equilibrium, the first explicit accelerations vanish
  (residual / weight <= 1e-9) and on smooth rail at low speed (5 m/s: quasi-static) the car
  states coincide: a run started 0.1 m further on the same track (double-block on subgrade,
  homogeneous but for the discrete supports) matches the first run from its first step, at 1 m/s
  (quasi-static); a start from a wrong state would differ by a fraction of the suspension's
  static deflection (~0.05-0.1 m); tolerance 1e-6 m. (On rigid 6.5 m slabs the static state
  itself varies with position, and any zero-velocity start then has a small velocity mismatch.)
"""

from __future__ import annotations

import numpy as np

from ttb import library
from ttb.solver import SolverOptions, _eval_forces, build_system, run_system, static_equilibrium
from ttb.trains import vehicles


def _system(approach=-12.0, speed=5.0, shift=0.0, track="slab_crts2"):
    br = library.load("bridge", "box32_chn")
    tr = library.load("track", track)
    vehs = vehicles(library.load("train", "ice3_8car"))[:2]
    # shift > 0 starts the train that much further on the *same* track (same rail, supports)
    opt = SolverOptions(rail_margin_m=10.0 + shift, approach_m=approach - shift,
                        exit_m=5.0 - shift)
    return build_system(br, vehs, tr, speed, opt), opt


def test_each_wheel_carries_half_its_axle_load():
    sys_, _ = _system()
    u, qb, P, K, G = static_equilibrium(sys_)
    want = np.array([sys_.vehicles[w["vehicle"]].wheel_load_N() for w in sys_.wheel_info])
    err = np.abs(P / want - 1).max()
    print(f"max relative wheel-load error {err:.2e}; bridge modal q max {np.abs(qb).max():.3e}")
    assert err <= 1e-3
    # the train is partly on the bridge: the deck is deflected in the equilibrium state
    assert np.abs(qb).max() > 0
    # residual: explicit accelerations at the equilibrium vanish
    f, fb = _eval_forces(sys_, u, np.zeros_like(u), qb, np.zeros_like(qb), True)
    weight = np.abs(sys_.data.gravity).max()
    assert np.abs(f[sys_.active]).max() <= 1e-9 * weight
    assert np.abs(fb - sys_.bridge_omega**2 * qb).max() <= 1e-9 * weight


def test_no_startup_transient():
    """Run A starts at x0, run B 0.1 m further (both from their static equilibrium); at 1 m/s
    (quasi-static) B must coincide with A once A reaches B's start, from B's first step on."""
    v = 1.0
    sys_a, opt_a = _system(approach=30.0, speed=v, track="double_block")
    sys_b, opt_b = _system(approach=30.0, speed=v, shift=0.1, track="double_block")
    assert sys_b.geo.rail_length_m == sys_a.geo.rail_length_m
    assert abs(sys_b.geo.x_bridge0 - sys_a.geo.x_bridge0) < 1e-12
    dofs = [1, 36, 1 + 5, 1 + 15]  # car bodies 1-2, bogie 1 and wheelset 1 of vehicle 1
    ra = run_system(sys_a, opt_a, duration_s=0.3, z_dofs=dofs)
    rb = run_system(sys_b, opt_b, duration_s=0.2, z_dofs=dofs)
    assert ra.dt == rb.dt
    shift = int(round(0.1 / v / ra.dt))
    za = ra.rec_z[shift:shift + rb.rec_z.shape[0]]
    dz = np.abs(za - rb.rec_z).max()
    move = np.abs(ra.rec_z - ra.rec_z[0]).max()
    print(f"start-up difference {dz:.2e} m (quasi-static motion over the run {move:.2e} m)")
    assert dz <= 1e-6
