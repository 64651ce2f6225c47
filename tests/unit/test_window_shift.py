"""Unit tests of the travelling track window (ttb.solver, "Track window")."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.sparse

from ttb import library
from ttb.config import ConfigError
from ttb.coupled.layout import WIN_D0, WIN_D1, WIN_I0, WIN_N_ROUTE, WIN_RANGES
from ttb.solver import (
    SolverOptions,
    _shift_window,
    build_system,
    lower_point,
    rail_line_point,
    run_system,
)


def _system(track="slab_crts2", n_spans=3, margin=10.0, **opt):
    br = library.load("bridge", "box32_chn").with_n_spans(n_spans)
    tr = library.load("track", track)
    veh = library.load("vehicle", "zhai_high_speed_car")
    o = SolverOptions(rail_margin_m=margin, approach_m=5.0, exit_m=5.0, **opt)
    return build_system(br, [(veh, 10.2)], tr, 300 / 3.6, o), o


def _rail_at_supports(sys_, u, qb, s):
    """Total rail displacement (modes + base line) at the window's supports, side s."""
    r = sys_.rails
    M = sys_.data
    i0, Ng, N = int(M.win[WIN_I0]), int(M.win[WIN_N_ROUTE]), r.n_supports
    ro = sys_.rail_off + s * r.n_modes
    modal = r.shape(r.x_support) @ u[ro:ro + r.n_modes]
    args = (M.rl_ptr, M.rl_mode, M.rl_val)
    za = rail_line_point(s, i0 - 1, Ng, qb, qb, *args)[0]
    zb = rail_line_point(s, i0 + N, Ng, qb, qb, *args)[0]
    fr = np.arange(1, N + 1) / (N + 1)
    return modal + za + (zb - za) * fr


@pytest.mark.parametrize("track", ["slab_crts2", "ballasted_zhai", "double_block"])
def test_shift_keeps_the_rail_at_the_supports(track):
    """A shift by one bay keeps the total rail displacement and velocity at every support that
    stays in the window (to round-off) and puts the entering support's rail on its fastener's
    lower point; the structure/deck ranges follow the window table."""
    sys_, _ = _system(track)
    rng = np.random.default_rng(4)
    n = sys_.n_exp
    u = rng.normal(scale=1e-4, size=n)
    v = rng.normal(scale=1e-2, size=n)
    a = rng.normal(size=n)
    ap = rng.normal(size=n)
    nb = len(sys_.bridge_omega)
    qb = rng.normal(scale=1e-3, size=nb)
    qbd = rng.normal(scale=1e-2, size=nb)
    M = sys_.data
    win = M.win
    ranges = slice(WIN_D0, WIN_D0 + WIN_RANGES)
    # move the window onto the bridge first (base line ends on the deck)
    target = int(round(sys_.geo.x_bridge0 / sys_.geo.spacing_m)) - sys_.rails.n_supports // 2
    win[WIN_I0] = max(target, 1)
    win[ranges] = M.win_tab[win[WIN_I0]]
    i0, Ng = int(win[WIN_I0]), int(win[WIN_N_ROUTE])
    N = sys_.rails.n_supports
    before = [_rail_at_supports(sys_, u, qb, s) for s in (0, 1)]
    before_v = [_rail_at_supports(sys_, v, qbd, s) for s in (0, 1)]
    entering = [lower_point(s, i0 + N, Ng, u, v, qb, qbd, M.fastener_ptr, M.fastener_dof,
                            M.fastener_coef, M.fastener_bp, M.bp_ptr, M.bp_mode, M.bp_val)
                for s in (0, 1)]
    qbdd = rng.normal(size=nb)
    d1_old = int(win[WIN_D1])
    _shift_window(u, v, a, ap, qb, qbd, qbdd, M, sys_.work)
    assert int(win[WIN_I0]) == i0 + 1
    assert list(win[ranges]) == list(M.win_tab[i0 + 1])
    # structure DOFs entering the window start in the static follow of the deck (E q_b ...)
    en = scipy.sparse.csr_matrix((M.follow_val, M.follow_col, M.follow_ptr), shape=(n, nb))
    new = slice(d1_old, int(win[WIN_D1]))
    for x, q in ((u, qb), (v, qbd), (a, qbdd), (ap, qbdd)):
        assert np.array_equal(x[new], (en @ q)[new]) or np.allclose(x[new], (en @ q)[new],
                                                                    rtol=1e-12, atol=0)
    for s in (0, 1):
        after = _rail_at_supports(sys_, u, qb, s)
        after_v = _rail_at_supports(sys_, v, qbd, s)
        scale = np.abs(before[s]).max()
        assert np.abs(after[:-1] - before[s][1:]).max() <= 1e-10 * scale
        assert abs(after[-1] - entering[s][0]) <= 1e-10 * scale
        assert np.abs(after_v[:-1] - before_v[s][1:]).max() <= 1e-10 * np.abs(before_v[s]).max()
        assert abs(after_v[-1] - entering[s][1]) <= 1e-10 * np.abs(before_v[s]).max()


def test_window_size_is_independent_of_the_route():
    """The rail model and the explicit DOFs outside the bridge do not grow with the route."""
    s2, _ = _system(n_spans=2)
    s20, _ = _system(n_spans=20)
    assert s2.geo.track_window and s20.geo.track_window
    assert s2.rails.n_modes == s20.rails.n_modes
    assert s20.geo.n_supports_route > 5 * s2.rails.n_supports
    whole, _ = _system(n_spans=2, track_window=False)
    assert not whole.geo.track_window
    assert whole.rails.n_supports == whole.geo.n_supports_route == s2.geo.n_supports_route


def test_window_follows_the_train_with_its_margins():
    """After a run the window sits where the shift rule puts it: the front wheel at least the
    window margin behind the rail's front end, the rear wheel at least the margin ahead of its
    start."""
    sys_, opt = _system(margin=8.0, n_spans=1)
    res = run_system(sys_, opt, duration_s=0.2)
    d = sys_.geo.spacing_m
    N = sys_.rails.n_supports
    x_wheels = np.array([w["x0"] for w in sys_.wheel_info]) + sys_.speed_ms * res.n_steps * res.dt
    i0 = int(sys_.data.win[WIN_I0])
    assert i0 > 0
    x_start, x_end = i0 * d, (i0 + N + 1) * d
    assert x_end - x_wheels.max() >= 8.0
    assert x_end - x_wheels.max() < 8.0 + d + 1e-9  # shifted no further than needed
    assert x_wheels.min() - x_start >= 8.0
    want = math.ceil((x_wheels.max() + 8.0) / d - 1e-9) - (N + 1)
    assert i0 == want


def test_more_modes_than_window_supports_is_refused():
    s, _ = _system()
    with pytest.raises(ConfigError, match="options.rail_modes"):
        _system(rail_modes=s.rails.n_supports + 1)
    whole, _ = _system(track_window=False, rail_modes=s.rails.n_supports + 1)
    assert whole.rails.n_modes == s.rails.n_supports + 1


@pytest.mark.parametrize("track", ["slab_crts2", "ballasted_zhai"])
def test_entering_structure_follows_the_deck_statically(track):
    """E (build_system) is the static response of the track structure (its own springs, no
    rails) to a deck displacement: K_ss E + K_sb = 0, to round-off and the 1e-12 pruning."""
    sys_, _ = _system(track)
    n = sys_.n_exp
    nb = len(sys_.bridge_omega)
    so = sys_.struct_off
    M = sys_.data
    lk = scipy.sparse.csr_matrix((M.lin_K, M.lin_col, M.lin_ptr), shape=(n, n))
    ksb = scipy.sparse.csr_matrix((M.sb_K, M.sb_col, M.sb_ptr), shape=(n, nb))
    en = scipy.sparse.csr_matrix((M.follow_val, M.follow_col, M.follow_ptr), shape=(n, nb))
    assert en.nnz > 0
    res = (lk[so:, so:] @ en[so:] + ksb[so:]).toarray()
    assert np.abs(res).max() <= 1e-8 * np.abs(ksb.toarray()).max()
