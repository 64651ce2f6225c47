"""No numba kernel of ttb/coupled reads a tuple by an integer literal index.

The kernels take named structures (``typing.NamedTuple``, :mod:`ttb.coupled.layout`,
:mod:`ttb.coupled.lateral_layout`) and read their fields by name; the slots of the small
arrays they mutate (the track window, the running maxima) have named constants. This test
finds the kernels' tuple arguments from the types numba compiled them for (a short vertical
and a short spatial run call every top-level kernel), follows them through the calls between
kernels and through local names bound from them, and fails on any subscript of such a value
by an integer literal (``I[16]``, ``win[0]``, ``sc[3]``, ``md_par[e, 0]``)."""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
import textwrap

import numba
import pytest
from numba.core import types

import ttb.coupled
from ttb import library
from ttb.solver import SolverOptions, build_system, run_system
from ttb.spatial import build_spatial, run_spatial

#: array attributes indexed by position legitimately (x.shape[0])
ARRAY_ATTRS = {"shape", "strides"}


def _kernels() -> dict[tuple[str, str], numba.core.registry.CPUDispatcher]:
    out = {}
    for info in pkgutil.iter_modules(ttb.coupled.__path__):
        mod = importlib.import_module(f"ttb.coupled.{info.name}")
        for name, obj in vars(mod).items():
            if (isinstance(obj, numba.core.registry.CPUDispatcher)
                    and obj.py_func.__module__ == mod.__name__):
                out[mod.__name__, name] = obj
    return out


def _root(node):
    while isinstance(node, (ast.Attribute, ast.Subscript)):
        node = node.value
    return node.id if isinstance(node, ast.Name) else None


def _is_int_literal(node) -> bool:
    if isinstance(node, ast.Constant):
        return isinstance(node.value, int) and not isinstance(node.value, bool)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return _is_int_literal(node.operand)
    if isinstance(node, ast.Tuple):
        return any(_is_int_literal(e) for e in node.elts)
    return False


class _Kernel:
    def __init__(self, disp):
        self.disp = disp
        self.mod = inspect.getmodule(disp.py_func)
        src = textwrap.dedent(inspect.getsource(disp.py_func))
        self.fn = ast.parse(src).body[0]
        self.params = [a.arg for a in self.fn.args.args]
        self.tuple_params = set()
        for sig in disp.signatures:
            for name, ty in zip(self.params, sig, strict=False):
                if isinstance(ty, types.BaseTuple):
                    self.tuple_params.add(name)

    def struct_names(self) -> set[str]:
        """Tuple parameters and the local names bound from them (fixpoint over the body)."""
        names = set(self.tuple_params)
        while True:
            before = len(names)
            for node in ast.walk(self.fn):
                if not isinstance(node, ast.Assign):
                    continue
                for tgt in node.targets:
                    pairs = []
                    if isinstance(tgt, ast.Tuple) and isinstance(node.value, ast.Tuple):
                        pairs = list(zip(tgt.elts, node.value.elts, strict=False))
                    elif isinstance(tgt, ast.Tuple):
                        pairs = [(e, node.value) for e in tgt.elts]
                    else:
                        pairs = [(tgt, node.value)]
                    for t, val in pairs:
                        if isinstance(t, ast.Name) and _root(val) in names:
                            names.add(t.id)
            if len(names) == before:
                return names

    def calls(self, kernels_by_func):
        """(callee _Kernel, parameter name) for every structure passed whole to another kernel
        (a field passed on is an array or a scalar record, typed by the callee's own
        signatures)."""
        for node in ast.walk(self.fn):
            if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)):
                continue
            target = getattr(self.mod, node.func.id, None)
            callee = kernels_by_func.get(id(target))
            if callee is None:
                continue
            for i, arg in enumerate(node.args):
                if (isinstance(arg, ast.Name) and arg.id in self.tuple_params
                        and i < len(callee.params)):
                    yield callee, callee.params[i]

    def literal_reads(self) -> list[str]:
        names = self.struct_names()
        bad = []
        for node in ast.walk(self.fn):
            if not isinstance(node, ast.Subscript) or not _is_int_literal(node.slice):
                continue
            if isinstance(node.value, ast.Attribute) and node.value.attr in ARRAY_ATTRS:
                continue
            if _root(node.value) in names:
                bad.append(f"{self.mod.__name__}.{self.fn.name}: {ast.unparse(node)} "
                           f"(line {self.fn.lineno + node.lineno - 1} of the function source)")
        return bad


@pytest.fixture(scope="module")
def kernels():
    """Every kernel of ttb/coupled, after a short vertical and a short spatial run."""
    br = library.load("bridge", "box32_chn").with_n_spans(1)
    tr = library.load("track", "slab_crts2")
    veh = library.load("vehicle", "ice3_velaro_middle")
    opt = SolverOptions(approach_m=5.0, exit_m=5.0, rail_margin_m=8.0, dt_s=1e-4)
    sys_ = build_system(br, [(veh, 10.0)], tr, 300 / 3.6, opt)
    assert sys_.geo.track_window
    run_system(sys_, opt, duration_s=0.05)
    ss = build_spatial(br, [(veh, 10.0)], tr, 300 / 3.6, opt)
    run_spatial(ss, opt, duration_s=0.002)
    ks = {key: _Kernel(d) for key, d in _kernels().items()}
    by_func = {id(k.disp): k for k in ks.values()}
    while True:  # structures passed on to other kernels
        n = sum(len(k.tuple_params) for k in ks.values())
        for k in list(ks.values()):
            for callee, param in k.calls(by_func):
                callee.tuple_params.add(param)
        if sum(len(k.tuple_params) for k in ks.values()) == n:
            return ks


def test_the_scan_sees_the_kernels_and_their_structures(kernels):
    """Not vacuous: the force routines, the window shift and both time loops take structures."""
    with_structs = {name for (_mod, name), k in kernels.items() if k.tuple_params}
    assert {"_forces", "_shift_window", "_run_chunk", "_spatial_forces", "_eval_all",
            "_run_chunk_spatial", "_fd_columns"} <= with_structs


def test_literal_index_detector():
    """The detector flags a literal read of a structure and of a name bound from one, and
    nothing else."""
    src = textwrap.dedent('''
        def k(I, a):
            x = I[16]
            ic, w = I
            y = ic[0] + a[0] + x.shape[0] + I.win[2] + I.tab[i, 3] + I.tab[i, j]
    ''')
    fn = ast.parse(src).body[0]
    kern = _Kernel.__new__(_Kernel)
    kern.fn, kern.params, kern.tuple_params = fn, ["I", "a"], {"I"}
    kern.mod = type("m", (), {"__name__": "fake"})
    got = [b.split(": ")[1].split(" (")[0] for b in kern.literal_reads()]
    assert sorted(got) == sorted(["I[16]", "ic[0]", "I.win[2]", "I.tab[i, 3]"])


def test_no_kernel_reads_a_structure_by_literal_index(kernels):
    bad = [b for k in kernels.values() for b in k.literal_reads()]
    assert not bad, "kernel reads by integer literal index:\n" + "\n".join(bad)
