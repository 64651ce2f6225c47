"""Rail on discrete supports: pinned-pinned frequency and static deflection.

References (closed forms of [grassie1982] and [knothe1993], evaluated by hand):

* pinned-pinned frequency of an Euler-Bernoulli rail on supports at spacing d:
  f_pp = pi/(2 d^2) sqrt(EI/m); UIC60 (E 210 GPa, I 3055 cm^4, m 60.21 kg/m) at 0.60 m:
  1424 Hz. The mid-bay point receptance of the Ritz rail (2N+1 sine modes, i.e. at least
  2 x rail length / d half-waves) must peak there and the receptance above a support must stay
  small (anti-resonance region). Tolerance 0.5 % (once the modes cover 2 x rail length / d
  half-waves).
* static deflection vs the Winkler beam w(x) = P beta/(2k) e^(-beta x)(cos beta x + sin beta x),
  beta = (k/(4EI))^(1/4), k = k_pad/d: with k_pad = 100 MN/m at 0.6 m, P = 100 kN,
  w0 = 0.4789 mm. The discretely supported rail under the four wheels of a vehicle (superposed
  Winkler solutions) must agree within 3 % (an estimated sanity band for d beta ~ 1, not a sharp
  test).

The rail, its sine modes, the DST-I support coupling and the fastener forces are exercised through
the solver's own force routine (the stiffness is assembled from it).
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg
from coupled_cases import beam, direct_track

from ttb import library
from ttb.solver import SolverOptions, build_system, linear_stiffness, static_equilibrium
from ttb.track import pinned_pinned_hz

E, I, M = 2.1e11, 3.055e-5, 60.21
D = 0.6
KPAD = 1e8


def _track():
    return direct_track(E * I, M, KPAD, 0.0, D, k_sub=1e13, bed=50.0)


def _system(rail_modes=None, margin=15.0, track_window=True):
    tr = _track()
    br = beam(4.0, 3.5e10, 0.5, 5000.0)
    veh = library.load("vehicle", "zhai_high_speed_car")
    opt = SolverOptions(rail_margin_m=margin, approach_m=20.0, exit_m=0.0,
                        rail_modes=rail_modes, track_window=track_window)
    # short bridge 20 m ahead: the vehicle sits on the approach (bed blocks on stiff subgrade)
    return build_system(br, [(veh, 10.2)], tr, 50.0, opt)


def winkler(P, x):
    k = KPAD / D
    beta = (k / (4 * E * I)) ** 0.25
    ax = np.abs(x) * beta
    return P * beta / (2 * k) * np.exp(-ax) * (np.cos(ax) + np.sin(ax))


def test_winkler_reference_value():
    assert abs(winkler(100e3, 0.0) - 0.4789e-3) / 0.4789e-3 < 1e-3


def test_static_deflection_vs_winkler():
    sys_ = _system()
    u, qb, P, K, G = static_equilibrium(sys_)
    zr = sys_.work.wheel_zr.copy()
    x0 = np.array([w["x0"] for w in sys_.wheel_info])
    left = [i for i, w in enumerate(sys_.wheel_info) if w["side"] == 0]
    for i in left:
        want = sum(winkler(P[j], x0[i] - x0[j]) for j in left)
        err = zr[i] / want - 1
        print(f"wheel {i}: rail deflection {zr[i] * 1e3:.4f} mm, Winkler {want * 1e3:.4f} mm, "
              f"{100 * err:+.2f} %")
        assert abs(err) <= 0.03


def test_pinned_pinned_frequency():
    # 2N + 1 modes (the aliased ones resolve the mid-bay motion): more modes than supports,
    # so the whole-route rail (the track window keeps at most N)
    sys0 = _system(margin=2.0, track_window=False)
    N = sys0.geo.n_supports
    sys_ = _system(rail_modes=2 * N + 1, margin=2.0, track_window=False)
    K = linear_stiffness(sys_)
    act = np.flatnonzero(sys_.active)
    pos = -np.ones(sys_.n_exp, dtype=int)
    pos[act] = np.arange(len(act))
    Mv = np.concatenate([sys_.mass[act], np.ones(len(sys_.bridge_omega))])
    r = sys_.rails
    rows = pos[sys_.rail_off:sys_.rail_off + r.n_modes]
    x_sup = r.x_support[N // 2]
    g_mid = np.zeros(len(Mv))
    g_sup = np.zeros(len(Mv))
    g_mid[rows] = r.shape([x_sup + D / 2])[0]
    g_sup[rows] = r.shape([x_sup])[0]
    f_pp = pinned_pinned_hz(_track().rail, D)
    assert abs(f_pp - 1424) < 1.0  # pi/(2 d^2) sqrt(EI/m) by hand for UIC60 at 0.6 m
    # receptances from the (undamped) modal expansion of the assembled system
    lam, phi = scipy.linalg.eigh(K, np.diag(Mv))
    freqs = f_pp * np.linspace(0.99, 1.01, 2001)
    om2 = (2 * math.pi * freqs) ** 2
    cm = (g_mid @ phi) ** 2
    cs = (g_sup @ phi) ** 2
    h_mid = np.abs((cm[None, :] / (lam[None, :] - om2[:, None])).sum(axis=1))
    h_sup = np.abs((cs[None, :] / (lam[None, :] - om2[:, None])).sum(axis=1))
    k = int(np.argmax(h_mid))
    err = freqs[k] / f_pp - 1
    print(f"mid-bay receptance peak at {freqs[k]:.1f} Hz, f_pp = {f_pp:.1f} Hz "
          f"({100 * err:+.3f} %);"
          f" support/mid-bay receptance there {h_sup[k] / h_mid[k]:.2e}")
    assert abs(err) <= 0.005
    assert h_sup[k] < 1e-3 * h_mid[k]
