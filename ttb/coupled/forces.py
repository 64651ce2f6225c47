"""The vertical force routine (numba): vehicle suspensions, Hertz contact, rails by DST-I,
fasteners, track structure and the track--bridge springs and dampers (seed eqs 1--41)."""

from __future__ import annotations

import math

import numpy as np
import rocket_fft  # noqa: F401  (registers the FFT low-level interface for numba)
from numba import njit

from ..contact import hertz_force
from .layout import (
    BB_COUNT,
    STAT_FASTENER_FORCE,
    STAT_ON,
    STAT_STRUCTURE_DISP,
    WIN_D0,
    WIN_D1,
    WIN_I0,
    WIN_N_ROUTE,
    WIN_P0,
    WIN_P1,
    ZB_R_A,
    ZB_R_B,
    ZB_STRIDE,
    ZB_Z_A,
    ZB_Z_B,
    ZB_ZD_A,
    ZB_ZD_B,
)
from .rail_geometry import grid_point
from .sparse import csr_row_dot, gather_points, kc_rows_sub, rail_line_point


@njit(cache=True)
def _forces(u, v, qb, qbd, t, f, fb, M, W, contact_on, stats):
    """Generalised forces on the explicit DOFs (f) and modal forces on the bridge (fb).

    M: :class:`ttb.coupled.layout.VerticalData` (the system's arrays and constants; deck
    coupling: sb/bb the track-deck elements condensed onto the bridge modes, bs K_sb by mode
    with bs_range its entries on the window's DOFs, see build_system); W:
    :class:`ttb.coupled.layout.VerticalWork` (wheel forces W.wheel_P and rail deflections
    W.wheel_zr of this evaluation, the rails' base line W.zb); stats: running maxima (slots
    STAT_*, updated when stats[STAT_ON] > 0).

    Track window (``M.win``, slots WIN_*): the rails span the global supports i0..i0+N-1; only
    the structure DOFs d0..d1-1 (with their deck elements e0..e1-1, condensed in bb) and the
    bridge points under the fasteners p0..p1-1 are evaluated (the whole route when the window
    is off).
    """
    sb_ptr, sb_col, sb_K, sb_C = M.sb_ptr, M.sb_col, M.sb_K, M.sb_C
    fl_ptr, fl_dof, fl_coef, fl_bp = (M.fastener_ptr, M.fastener_dof, M.fastener_coef,
                                      M.fastener_bp)
    bp_ptr, bp_mode, bp_val = M.bp_ptr, M.bp_mode, M.bp_val
    fold_j, fold_s, rail_w2, rail_c, axes = M.fold_j, M.fold_s, M.rail_w2, M.rail_c, M.fft_axes
    w_z, w_roll, w_y, w_x0, w_G = M.wheel_z, M.wheel_roll, M.wheel_y, M.wheel_x0, M.wheel_G
    lk_ptr, lk_col, lk_K, lk_C = M.lin_ptr, M.lin_col, M.lin_K, M.lin_C
    win = M.win
    rl_ptr, rl_mode, rl_val = M.rl_ptr, M.rl_mode, M.rl_val
    bb_ptr, bb_col, bb_K, bb_C, bb_act = M.bb_ptr, M.bb_col, M.bb_K, M.bb_C, M.bb_active
    bs_col, bs_K, bs_C, bs_rng = M.bs_col, M.bs_K, M.bs_C, M.bs_range
    irr_L, irr_R, gvec = M.irr_left, M.irr_right, M.gravity
    wp, wpd, Fp, bufA, bufB, P, zr, zb = (W.bp_w, W.bp_wd, W.bp_force, W.buf_a, W.buf_b,
                                          W.wheel_P, W.wheel_zr, W.zb)
    N = M.sizes.n_supports
    nm = M.sizes.n_modes
    roff = M.sizes.rail_off
    nw = M.sizes.n_wheels
    soff = roff + 2 * nm
    i0 = win[WIN_I0]
    Ng = win[WIN_N_ROUTE]
    d0 = win[WIN_D0]
    d1 = win[WIN_D1]
    p0 = win[WIN_P0]
    p1 = win[WIN_P1]
    sc = M.consts
    scale = sc.rail_scale
    kf = sc.k_fastener
    cf = sc.c_fastener
    speed = sc.speed
    irr_dx = sc.irr_dx
    rail_L = sc.rail_length
    xoff = i0 * sc.spacing
    n_irr = irr_L.shape[0]
    for i in range(soff):
        f[i] = gvec[i]
    for i in range(d0, d1):
        f[i] = gvec[i]
    for m in range(fb.shape[0]):
        fb[m] = 0.0
    # bridge deck points under fasteners
    gather_points(bp_ptr, bp_mode, bp_val, qb, qbd, wp, wpd, Fp, p0, p1)
    # linear spring-damper elements not touching the bridge, assembled: f -= K u + C v (CSR);
    # rows of the vehicles and rails, then of the structure DOFs in the window
    kc_rows_sub(lk_ptr, lk_col, lk_K, lk_C, u, v, f, 0, soff)
    kc_rows_sub(lk_ptr, lk_col, lk_K, lk_C, u, v, f, d0, d1)
    # spring-damper elements onto the bridge deck (track-bridge, eqs 32, 34), condensed onto
    # the bridge modes: structure side f_s -= K_sb q_b + C_sb q_b', bridge side
    # f_b -= K_bs u_s + C_bs v_s (structure DOFs in the window) + K_bb q_b + C_bb q_b'
    kc_rows_sub(sb_ptr, sb_col, sb_K, sb_C, qb, qbd, f, d0, d1)
    for r in range(bb_act[BB_COUNT]):
        m = bb_act[BB_COUNT + 1 + r]
        acc = 0.0
        for j in range(bs_rng[2 * m], bs_rng[2 * m + 1]):
            c = bs_col[j]
            acc += bs_K[j] * u[c] + bs_C[j] * v[c]
        for j in range(bb_ptr[m], bb_ptr[m + 1]):
            n = bb_col[j]
            acc += bb_K[j] * qb[n] + bb_C[j] * qbd[n]
        fb[m] -= acc
    # rail base line of the window: the deck under the rail just outside both ends, per side
    for s in range(2):
        za, zda = rail_line_point(s, i0 - 1, Ng, qb, qbd, rl_ptr, rl_mode, rl_val)
        zbb, zdb = rail_line_point(s, i0 + N, Ng, qb, qbd, rl_ptr, rl_mode, rl_val)
        zb[ZB_STRIDE * s + ZB_Z_A] = za
        zb[ZB_STRIDE * s + ZB_Z_B] = zbb
        zb[ZB_STRIDE * s + ZB_ZD_A] = zda
        zb[ZB_STRIDE * s + ZB_ZD_B] = zdb
    # fasteners: rail displacement at supports and modal forces by DST-I
    half = 0.5 * scale
    for s in range(2):
        ro = roff + s * nm
        za = zb[ZB_STRIDE * s + ZB_Z_A]
        dza = zb[ZB_STRIDE * s + ZB_Z_B] - za
        zda = zb[ZB_STRIDE * s + ZB_ZD_A]
        dzda = zb[ZB_STRIDE * s + ZB_ZD_B] - zda
        ra = 0.0
        rb = 0.0
        for i in range(N):
            bufA[i] = 0.0
        for k in range(nm):
            j = fold_j[k]
            if j >= 0:
                bufA[j] += fold_s[k] * (kf * u[ro + k] + cf * v[ro + k])
        rocket_fft.dst(bufA, bufB, axes, 1, 1.0, False, 1)
        for i in range(N):
            idx = s * Ng + i0 + i
            fr = (i + 1.0) / (N + 1.0)
            zl, vl = csr_row_dot(fl_ptr, fl_dof, fl_coef, idx, u, v)
            bp = fl_bp[idx]
            if bp >= 0:
                zl += wp[bp]
                vl += wpd[bp]
            Ff = (half * bufB[i] + kf * (za + fr * dza) + cf * (zda + fr * dzda)
                  - kf * zl - cf * vl)
            if stats[STAT_ON] > 0.0:
                if Ff > stats[STAT_FASTENER_FORCE]:
                    stats[STAT_FASTENER_FORCE] = Ff
                if zl > stats[STAT_STRUCTURE_DISP]:
                    stats[STAT_STRUCTURE_DISP] = zl
            for j in range(fl_ptr[idx], fl_ptr[idx + 1]):
                f[fl_dof[j]] += Ff * fl_coef[j]
            if bp >= 0:
                Fp[bp] += Ff
            bufA[i] = Ff
            ra -= Ff * (1.0 - fr)
            rb -= Ff * fr
        zb[ZB_R_A + 2 * s] = ra
        zb[ZB_R_B + 2 * s] = rb
        rocket_fft.dst(bufA, bufB, axes, 1, 1.0, False, 1)
        for k in range(nm):
            j = fold_j[k]
            if j >= 0:
                f[ro + k] -= fold_s[k] * half * bufB[j]
    # rails: modal stiffness and damping (eq 19)
    for s in range(2):
        ro = roff + s * nm
        for k in range(nm):
            f[ro + k] -= rail_w2[k] * u[ro + k] + rail_c[k] * v[ro + k]
    # wheel-rail Hertz contact (eqs 28-29): sin(k th_w) by the Chebyshev recurrence, stored in
    # S (n_modes x wheels of the side) -> rail deflection under the wheels S^T q and modal
    # forces S P (BLAS gemv); plus the window's base line at the wheel
    if contact_on:
        kth = math.pi / rail_L
        for s in range(2):
            side = W.sides[s]
            S = side.sines
            Pv = side.force
            c2 = side.cheb_c2
            s0 = side.cheb_s0
            s1 = side.cheb_s1
            fv = side.modal
            zz = side.rail_q
            idx = M.wheels_by_side[s]
            nn = idx.shape[0]
            ro = roff + s * nm
            for jj in range(nn):
                th = kth * (w_x0[idx[jj]] + speed * t - xoff)
                c2[jj] = 2.0 * math.cos(th)
                s1[jj] = math.sin(th)
                s0[jj] = 0.0
                zz[jj] = 0.0
            for k in range(nm):
                q = u[ro + k]
                for jj in range(nn):
                    sk = s1[jj]
                    S[k, jj] = sk
                    zz[jj] += sk * q
                    s1[jj] = c2[jj] * sk - s0[jj]
                    s0[jj] = sk
            za = zb[ZB_STRIDE * s + ZB_Z_A]
            dza = zb[ZB_STRIDE * s + ZB_Z_B] - za
            for jj in range(nn):
                w = idx[jj]
                x = w_x0[w] + speed * t
                zr[w] = scale * zz[jj] + za + dza * ((x - xoff) / rail_L)
                i0r, fr = grid_point(x, irr_dx, n_irr)
                if s == 0:
                    eta = irr_L[i0r] * (1.0 - fr) + irr_L[i0r + 1] * fr
                else:
                    eta = irr_R[i0r] * (1.0 - fr) + irr_R[i0r + 1] * fr
                dz = u[w_z[w]] + w_y[w] * u[w_roll[w]] - zr[w] - eta
                Pw = hertz_force(dz, w_G[w])
                P[w] = Pw
                Pv[jj] = Pw
                f[w_z[w]] -= Pw
                f[w_roll[w]] -= Pw * w_y[w]
                frw = (x - xoff) / rail_L
                zb[ZB_R_A + 2 * s] += Pw * (1.0 - frw)
                zb[ZB_R_B + 2 * s] += Pw * frw
            if nn > 0:
                np.dot(S, Pv, fv)
                for k in range(nm):
                    f[ro + k] += scale * fv[k]
    else:
        for w in range(nw):
            P[w] = 0.0
    # reactions of the rails' base line (forces on the rail, projected linearly) on the deck
    # at the window's ends: action = reaction, and the forces derive from the same potential
    # as the base line (symmetric stiffness)
    for s in range(2):
        for e in range(2):
            i = i0 - 1 if e == 0 else i0 + N
            if i < 0 or i >= Ng:
                continue
            rr = zb[ZB_R_A + 2 * s + e]
            idx = s * Ng + i
            for j in range(rl_ptr[idx], rl_ptr[idx + 1]):
                fb[rl_mode[j]] += rr * rl_val[j]
    # bridge modal forces
    for p in range(p0, p1):
        fp = Fp[p]
        if fp != 0.0:
            for j in range(bp_ptr[p], bp_ptr[p + 1]):
                fb[bp_mode[j]] += bp_val[j] * fp
