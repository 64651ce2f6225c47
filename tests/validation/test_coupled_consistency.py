"""Consistency of the coupled model with the moving-load solution.

Reference: the moving constant force on a simply supported Euler-Bernoulli beam, modal closed
form ([fryba1999] ch. 1): w(x,t) = sum_j 2PL^3/(pi^4 EI j^4) / (1 - a^2/j^2)
[sin(j W t) - (a/j) sin(w_j t)] sin(j pi x/L), W = pi v/L, a = W/w_1 (evaluated here with 50
modes; undamped beam).

The coupled model reduces to a moving constant force when the vehicle transmits its weight
unchanged: a sprung mass on a very soft suspension (f_v = 0.05 Hz << f_1 = 4.1 Hz, so the
force fluctuation is of order (f_v/f_1)^2 ~ 1e-4) with negligible unsprung mass (12 kg of
5750 kg) and a very stiff contact/track chain (rail bolted to the deck on stiff fasteners, rail
of low bending stiffness, as in test_vbi2d.py). Rigid suspensions would instead add the
vehicle's inertia to the beam (a moving mass), which the moving-load model does not contain.
Tolerance: 0.5 % on the mid-span deflection history (relative to its peak) -- modal truncation
of the FE bridge (400 Hz), the 12 kg of unsprung mass (0.2 %) and the load spread by the rail
(a few cm) are below that.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from coupled_cases import beam, direct_track, vehicle

from ttb import deck, metrics
from ttb.solver import SolverOptions, build_system, history_frame, run_system

L, EI, MB, V = 25.0, 4.86535e10, 18358.0, 25.0
MV = 5750.0


def fryba_midspan(P, t, n_modes=50):
    w1 = (math.pi / L) ** 2 * math.sqrt(EI / MB)
    Om = math.pi * V / L
    a = Om / w1
    out = np.zeros_like(t)
    for j in range(1, n_modes + 1):
        wj = j * j * w1
        amp = 2 * P * L**3 / (math.pi**4 * EI * j**4) / (1 - a * a / (j * j))
        out += amp * (np.sin(j * Om * t) - (a / j) * np.sin(wj * t)) * math.sin(j * math.pi / 2)
    return out


def fryba_midspan_moment(P, t, n_modes=199):
    """-EI w'' of :func:`fryba_midspan` at mid-span (each term times EI (j pi/L)^2)."""
    w1 = (math.pi / L) ** 2 * math.sqrt(EI / MB)
    Om = math.pi * V / L
    a = Om / w1
    out = np.zeros_like(t)
    for j in range(1, n_modes + 1, 2):
        out += (math.sin(j * math.pi / 2) / (j * j - a * a)
                * (np.sin(j * Om * t) - (a / j) * np.sin(j * j * w1 * t)))
    return 2 * P * L / math.pi**2 * out


@pytest.mark.parametrize("track_window", [True, False])
def test_soft_sprung_mass_tends_to_moving_force(track_window):
    """Whole-route rails ride on the deck as explicit beams, so the deck takes MB minus the two
    rails (2 x 60 kg/m); with the track window the rails only model the motion relative to the
    window's base line and the rails' deck-following mass is the bridge's own (superimposed dead
    load, ttb.solver "Track window"), so the deck takes MB."""
    mu = 2.0
    kv = MV * (2 * math.pi * 0.05) ** 2
    veh = vehicle(Mc=MV - 6 * mu, Mt=mu, Mw=mu, Kpz=2e8, Cpz=0.0, Ksz=kv / 4, Csz=0.0,
                  Lc=1e-3, Lt=1e-3, Icy=10.0, Icx=10.0, Ity=0.01, Itx=2 * mu, Iwx=2 * mu)
    br = beam(L, 3.5e10, EI / 3.5e10, MB if track_window else MB - 120.0)
    tr = direct_track(1e5, 60.0, 1e9, 0.0, 0.125)
    opt = SolverOptions(rail_margin_m=5.0, approach_m=0.0, exit_m=0.0, irregularity_ramp_m=0.0,
                        bridge_f_max_hz=400.0, bridge_elements_per_span=40,
                        bridge_mode_kinds=["vertical"], contact_G=1e-7, dt_s=2e-5,
                        track_window=track_window)
    sys_ = build_system(br, [(veh, 2e-3)], tr, V, opt)
    assert sys_.geo.track_window == track_window
    res = run_system(sys_, opt, duration_s=0.98)
    h = history_frame(res, ["w_mid_span1"])
    t = h["t_s"].to_numpy()
    w = h["w_mid_span1"].to_numpy()
    ref = fryba_midspan(MV * 9.81, t)
    err = np.abs(w - ref).max() / ref.max()
    print(f"peak {w.max():.6e} vs {ref.max():.6e}; max history error {100 * err:.3f} % of peak")
    assert err < 0.005
    assert abs(w.max() / ref.max() - 1) < 0.005
    # mid-span bending moment (ttb.deck.coupled_moments: modal + static correction for the
    # static axle loads) vs the moment series of the same closed form (-EI w''), 0.5 %: the
    # curvature of the higher modes on 40 elements and the rail's load spread add to the
    # deflection's error sources
    modes, q, _qdd = deck.modal_records(res)
    tt = np.concatenate([[0.0], res.t])
    x_front = sys_.geo.x_front0 + V * tt - sys_.geo.x_bridge0
    behind, loads = metrics.static_axle_loads(res)
    m_dyn, m_stat = deck.coupled_moments(sys_.bridge, modes, q, x_front, behind, loads,
                                         sys_.y_track)
    P = MV * 9.81
    assert m_stat[0] == pytest.approx(P * L / 4, rel=2e-3)
    m_ref = fryba_midspan_moment(P, t).max()
    print(f"moment {m_dyn[0]:.6e} vs {m_ref:.6e}")
    assert m_dyn[0] == pytest.approx(m_ref, rel=5e-3)  # measured 0.05 %


# ----------------------------------------------------------------------------------------------
# symmetry, energy, convergence


def _smooth_case(ecc=0.0, components=("vertical",), speed=300 / 3.6, **kw):
    from ttb import library

    br = library.load("bridge", "box32_chn")
    br = br.model_copy(update={"track_eccentricity": br.track_eccentricity.model_copy(
        update={"value": ecc})})
    tr = library.load("track", "slab_crts2")
    veh = library.load("vehicle", "zhai_high_speed_car")
    irr = library.load("irregularity", "german_low").model_copy(
        update={"components": list(components)})
    opt = SolverOptions(rail_margin_m=10.0, approach_m=10.0, exit_m=5.0, **kw)
    return build_system(br, [(veh, 10.2)], tr, speed, opt, irregularity=irr, seed=3), opt


def test_symmetric_case_gives_identical_left_and_right():
    """Reference: mirror symmetry. Track on the girder's centre line (no torsion coupling) and a
    vertical-profile-only irregularity (identical rails): left and right wheel forces must be
    equal to rounding (1e-9 of the static load) over the whole run."""
    sys_, opt = _smooth_case()
    res = run_system(sys_, opt, record_wheels=True)
    PL = res.rec_P[:, 0::2]
    PR = res.rec_P[:, 1::2]
    d = np.abs(PL - PR).max() / res.P_static.max()
    print(f"max |P_L - P_R| / P_static = {d:.2e}; wheel force range "
          f"{res.rec_P.min():.0f}..{res.rec_P.max():.0f} N")
    assert res.rec_P.max() > 1.02 * res.P_static.max()  # the run is not trivial
    assert d <= 1e-9


def test_energy_balance_undamped_free_vibration():
    """Reference: conservation of energy. Undamped vehicle, track and bridge, vehicle at rest
    (speed ~ 0) in static equilibrium, released with initial velocities of car body and wheelsets;
    kinetic + elastic (linear part + Hertz, U_H = 2/5 G^-3/2 dz^5/2) + gravity potential must stay
    constant. Zhai's method is not exactly conservative (error O(dt^2)); tolerance 1 % of the
    initial kinetic energy after 0.3 s (thousands of steps, several car-body periods)."""
    from ttb.solver import contact_rows, linear_stiffness

    veh = vehicle(Mc=30000.0, Mt=2500.0, Mw=1500.0, Kpz=1.0e6, Cpz=0.0, Ksz=4.0e5, Csz=0.0,
                  Lc=8.0, Lt=1.2)
    br = beam(20.0, 3.5e10, 2.0, 1.5e4, zeta=0.0)
    tr = direct_track(6.4e6, 60.0, 6e7, 0.0, 0.6, k_sub=1e8, c_sub=0.0, bed=300.0)
    opt = SolverOptions(rail_margin_m=5.0, approach_m=-14.0, exit_m=0.0, bridge_mode_kinds=[
        "vertical"], contact_G=4.2e-8)
    sys_ = build_system(br, [(veh, 9.2)], tr, 1e-7, opt)
    v0 = np.zeros(sys_.n_exp)
    v0[1] = 0.05          # car body bounce
    v0[4] = 0.01          # car body pitch
    for j in range(4):
        v0[16 + 5 * j] = -0.03  # wheelsets bounce
    res = run_system(sys_, opt, duration_s=0.3, initial_velocity=v0)
    K = linear_stiffness(sys_)
    Gr = contact_rows(sys_)
    act = np.flatnonzero(sys_.active)
    Gw = np.array([w["G"] for w in sys_.wheel_info])
    grav = sys_.data.gravity[act]

    def energy(u, v, qb, qbd):
        X = np.concatenate([u[act], qb])
        dz = np.maximum(Gr @ X, 0.0)
        kin = 0.5 * np.sum(sys_.mass[act] * v[act] ** 2) + 0.5 * np.sum(qbd**2)
        pot = 0.5 * X @ K @ X - grav @ u[act] + np.sum(0.4 * dz**2.5 / Gw**1.5)
        return kin, pot

    k0, p0 = energy(res.u0, v0, res.qb0, np.zeros_like(res.qb0))
    k1, p1 = energy(res.u_end, res.v_end, res.qb_end, res.qbd_end)
    drift = abs((k1 + p1) - (k0 + p0)) / k0
    print(f"E0 kin {k0:.3f} J; change of total energy {100 * drift:.3f} % of it "
          f"(kinetic now {k1:.3f} J, dt {res.dt:.2e})")
    assert abs(k1 - k0) > 0.05 * k0  # energy did move between kinetic and potential
    assert drift <= 0.01


def test_convergence_in_time_step_and_rail_modes():
    """Reference: convergence under refinement. A realistic case (Zhai car, 32 m box girder, CRTS
    II slab, German low-interference irregularity, 300 km/h): halving dt and raising the rail mode
    count by 50 % change the peak deck deflection by < 0.5 % and the peak wheel force and car-body
    acceleration by < 3 % (their high-frequency content converges more slowly). The refined-mode
    run uses the whole-route rail instead of the track window."""
    from ttb import metrics

    def run(**kw):
        sys_, opt = _smooth_case(ecc=2.5, components=("vertical", "cross_level"), **kw)
        res = run_system(sys_, opt)
        ind, _ = metrics.indices(res)
        return ind, sys_

    base, s0 = run(dt_s=1e-4)
    half, _ = run(dt_s=5e-5)
    # more modes than supports needs the whole-route rail (the track window keeps at most one
    # mode per support), so this run also checks the window against the whole route
    modes, _ = run(dt_s=5e-5, track_window=False,
                   rail_modes=int(1.5 * s0.geo.n_supports_route))
    for other, what in ((half, "dt/2"), (modes, "1.5 x rail modes")):
        for key, tol in (("deflection_max_m", 0.005), ("wheel_rail_force_max_N", 0.03),
                         ("carbody_acc_vertical_max_ms2", 0.03)):
            rel = abs(other[key] / base[key] - 1)
            print(f"{what}: {key} {base[key]:.5g} -> {other[key]:.5g} ({100 * rel:.3f} %)")
            assert rel <= tol
