"""Named structures that the vertical model's numba kernels take (:class:`VerticalData`,
:class:`VerticalWork`), and the slot names of the small arrays the kernels mutate (the track
window ``win``, the running maxima ``stats``, the rails' base line ``zb``).

The structures are ``typing.NamedTuple`` classes: numba compiles them as tuples and a kernel
reads a field by name (``M.fastener_ptr``), never by position. Arrays inside may be written
(window state, deck ``K_bb``, work arrays); the scalar records (:class:`VerticalSizes`,
:class:`VerticalConsts`) are constant in a run. Units SI.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

# ----------------------------------------------------------------------------------------------
# Slots of the arrays the kernels mutate

#: track window ``win`` (int64): the rails span the global supports i0..i0+N-1 of the route
WIN_I0 = 0            # first global support of the rail model (moves by one per shift)
WIN_N_ROUTE = 1       # supports of the whole route
WIN_D0 = 2            # explicit structure DOFs evaluated: d0..d1-1 (global indices)
WIN_D1 = 3
WIN_P0 = 4            # bridge points under the window's fasteners: p0..p1-1
WIN_P1 = 5
WIN_E0 = 6            # track-deck elements condensed in K_bb: e0..e1-1
WIN_E1 = 7
WIN_LAST = 8          # last window position (rows of the window table - 1)
WIN_ON = 9            # 1: the window travels, 0: the rails span the whole route
WIN_SIZE = 10
#: columns of the window table ``win_tab`` (one row per position) = slots WIN_D0..WIN_E1
WIN_RANGES = 6

#: running maxima ``stats`` (float64) of the time loops
STAT_FASTENER_FORCE = 0   # largest fastener force (N, compression +)
STAT_STRUCTURE_DISP = 1   # largest structure displacement under the fasteners (m, + down)
STAT_ON = 2               # > 0: the force routine updates the two maxima above
STAT_RAIL_DEFLECTION = 3  # largest rail deflection under a wheel (m, + down)
STAT_SIZE = 4

#: rails' base line ``zb`` (float64): per side s the deck under the rail just outside the
#: window's ends A (support i0-1) and B (support i0+N), at 4 s + slot, then the reactions of
#: the rail on those two points at ZB_R_A + 2 s and ZB_R_B + 2 s
ZB_Z_A = 0                # displacement at A (m)
ZB_Z_B = 1                # displacement at B (m)
ZB_ZD_A = 2               # velocity at A (m/s)
ZB_ZD_B = 3               # velocity at B (m/s)
ZB_STRIDE = 4
ZB_R_A = 8                # reaction at A (N)
ZB_R_B = 9                # reaction at B (N)
ZB_SIZE = 12

#: ``bb_act``: slot of the count of the bridge modes touched by the window's deck elements,
#: the modes follow it
BB_COUNT = 0


def empty_stats() -> np.ndarray:
    """Running maxima at the start of a time loop (recording on)."""
    s = np.full(STAT_SIZE, -np.inf)
    s[STAT_ON] = 1.0
    return s


# ----------------------------------------------------------------------------------------------
# Scalars constant in a run


class VerticalSizes(NamedTuple):
    """Counts and offsets of the vertical system."""

    n_supports: int       # N: supports of the rail model (the window's or the whole route's)
    n_modes: int          # sine modes per rail
    rail_off: int         # first rail DOF (left rail; the right rail follows at + n_modes)
    n_wheels: int         # wheels of the train


class VerticalConsts(NamedTuple):
    """Float parameters of the force routine and the window rule."""

    rail_scale: float     # sqrt(2 / (m_r L)): amplitude of the rail mode shapes (1/sqrt(kg))
    k_fastener: float     # vertical fastener stiffness (N/m)
    c_fastener: float     # vertical fastener damping (N s/m)
    speed: float          # train speed (m/s)
    irr_dx: float         # sampling interval of the rail geometry grid (m)
    rail_length: float    # length of the rail model L = (N + 1) d (m)
    spacing: float        # support spacing d (m)
    margin: float         # rail kept beyond the outermost wheels (m)
    x_lead0: float        # position of the leading wheel at t = 0 (m, rail coordinates)


# ----------------------------------------------------------------------------------------------
# Arrays


class VerticalData(NamedTuple):
    """Everything the vertical force routine, the window shift and the time loop read.

    CSR triples (ptr, index, value) are row-compressed sparse matrices; "global" DOF indices
    run over the explicit DOFs [vehicles | rails | track structure]."""

    sizes: VerticalSizes
    consts: VerticalConsts
    # linear spring-damper elements not touching the bridge, assembled: K, C (one pattern)
    lin_ptr: np.ndarray       # int64 (n_exp + 1,)
    lin_col: np.ndarray       # int64: global DOF
    lin_K: np.ndarray         # N/m
    lin_C: np.ndarray         # N s/m
    # track-deck elements condensed onto the bridge modes (eqs 32-34)
    sb_ptr: np.ndarray        # int64: K_sb, C_sb by structure DOF (rows) x bridge mode
    sb_col: np.ndarray        # int64: bridge mode
    sb_K: np.ndarray          # N/m
    sb_C: np.ndarray          # N s/m
    bs_ptr: np.ndarray        # int64: the same by bridge mode (K_bs = K_sb^T)
    bs_col: np.ndarray        # int64: global structure DOF (sorted per row)
    bs_K: np.ndarray          # N/m
    bs_C: np.ndarray          # N s/m
    bs_range: np.ndarray      # int64 (2 n_bridge_modes,): entries of row m on the window's DOFs
    bb_ptr: np.ndarray        # int64: K_bb, C_bb of the window's deck elements (fixed pattern)
    bb_col: np.ndarray        # int64: bridge mode
    bb_K: np.ndarray          # N/m, re-summed when the window's element range changes
    bb_C: np.ndarray          # N s/m
    bb_active: np.ndarray     # int64: [count (BB_COUNT), bridge modes touched...]
    el_ptr: np.ndarray        # int64: per deck element, b phi_e (bridge-point shape, scaled)
    el_mode: np.ndarray       # int64: bridge mode
    el_val: np.ndarray        # -: b phi_e values
    el_k: np.ndarray          # N/m: stiffness per deck element
    el_c: np.ndarray          # N s/m: damping per deck element
    el_pair_ptr: np.ndarray   # int64: per deck element, its mode pairs' positions in bb
    el_pair_pos: np.ndarray   # int64: position in the bb pattern
    follow_ptr: np.ndarray    # int64: E = -K_ss^-1 K_sb, static follow of the structure
    follow_col: np.ndarray    # int64: bridge mode
    follow_val: np.ndarray    # m per modal coordinate
    # fasteners: lower point of side s at global support i (row s * N_route + i)
    fastener_ptr: np.ndarray  # int64
    fastener_dof: np.ndarray  # int64: global structure DOF
    fastener_coef: np.ndarray  # -: coefficient of that DOF
    fastener_bp: np.ndarray   # int64: bridge point under the fastener, -1 none
    # bridge points: deck displacement w + theta y per bridge mode (eqs 32, 34)
    bp_ptr: np.ndarray        # int64
    bp_mode: np.ndarray       # int64: bridge mode
    bp_val: np.ndarray        # m per modal coordinate
    # rails (seed eq 19): sine modes, folded onto the support DST-I grid
    fold_j: np.ndarray        # int64 (n_modes,): support-DST index of mode k, -1 none
    fold_s: np.ndarray        # float (n_modes,): sign +1/-1/0 of that fold
    rail_w2: np.ndarray       # rad^2/s^2: modal stiffness per unit modal mass
    rail_c: np.ndarray        # 1/s: modal damping 2 zeta omega
    fft_axes: np.ndarray      # int64 (1,): axis argument of rocket_fft.dst
    # wheels (one per wheel, order of System.wheel_info)
    wheel_z: np.ndarray       # int64: vertical DOF of the wheelset
    wheel_roll: np.ndarray    # int64: roll DOF of the wheelset
    wheel_side: np.ndarray    # int64: 0 left, 1 right
    wheel_y: np.ndarray       # m: lateral position of the contact (+ right)
    wheel_x0: np.ndarray      # m: position at t = 0 (rail coordinates)
    wheel_G: np.ndarray       # m/N^(2/3): Hertz constant
    wheels_by_side: tuple     # (left, right) int64 wheel indices
    # rail geometry and gravity
    irr_left: np.ndarray      # m (+ down): left rail profile on the grid x = i irr_dx
    irr_right: np.ndarray     # m (+ down): right rail profile
    gravity: np.ndarray       # N: weight on the explicit DOFs
    # track window
    win: np.ndarray           # int64 (WIN_SIZE,): the window's state (slots WIN_*)
    win_tab: np.ndarray       # int64 (positions, WIN_RANGES): ranges per window position
    rl_ptr: np.ndarray        # int64: deck under rail s at global support i (row s N_route + i)
    rl_mode: np.ndarray       # int64: bridge mode
    rl_val: np.ndarray        # m per modal coordinate


class SideWork(NamedTuple):
    """Work arrays of one rail's wheels (contact)."""

    sines: np.ndarray         # (n_modes, wheels of the side): sin(k theta_w)
    force: np.ndarray         # N: wheel force
    cheb_c2: np.ndarray       # 2 cos(theta_w) (Chebyshev recurrence)
    cheb_s0: np.ndarray       # sin((k - 1) theta_w)
    cheb_s1: np.ndarray       # sin(k theta_w)
    modal: np.ndarray         # (n_modes,): S P
    rail_q: np.ndarray        # modal rail deflection under the wheels S^T q (/ rail_scale)


class VerticalWork(NamedTuple):
    """Work arrays of the vertical force routine; ``wheel_P``, ``wheel_zr`` hold the last
    evaluation's wheel forces and rail deflections."""

    bp_w: np.ndarray          # m: bridge points' displacement
    bp_wd: np.ndarray         # m/s: their velocity
    bp_force: np.ndarray      # N: force on them
    buf_a: np.ndarray         # (N,): DST buffer
    buf_b: np.ndarray         # (N,): DST buffer
    wheel_P: np.ndarray       # N: wheel-rail force per wheel
    wheel_zr: np.ndarray      # m (+ down): rail deflection under each wheel
    zb: np.ndarray            # (ZB_SIZE,): rails' base line (slots ZB_*)
    sides: tuple              # (left, right) SideWork
