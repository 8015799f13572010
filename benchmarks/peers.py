"""The libraries a user would pick instead of ``rotations``, for ``benchmarks/bench.py``.

Each peer that imports here (the optional ``bench`` extra: ``pip install -e .[bench]``; roma is not
in it, it requires torch: ``pip install torch==2.13.0 roma``, the local CPU build) contributes, per conversion it has, a triple

* ``prep(*args)`` — our inputs in the peer's own layout (a quaternion array, a torch tensor, x-y-z-w
  order), done once and not timed: a user of that library holds its types already;
* ``fn(*prepped)`` — the timed call (from a matrix: the peer's fast path for orthogonal input,
  ``nonorthogonal=False``, not its default eigenvector fit);
* ``post(result)`` — the result in our layout, for the agreement check (not timed).

Peers without a batch API (transforms3d) are timed at N = 1 only.  Also here: the two floors, the
read-input/write-output compiled loop and a copy into a pre-allocated array.
"""
from __future__ import annotations

import importlib
from collections.abc import Callable

import numpy as np

from rotations._api import part_bounds
from rotations._jit import jit
from rotations._threads import run_parts

Triple = tuple[Callable, Callable, Callable]


def _same(*a):
    return a


def _xyzw(q):
    return np.ascontiguousarray(np.asarray(q)[..., [1, 2, 3, 0]])


def _wxyz(q):
    return np.asarray(q)[..., [3, 0, 1, 2]]


def _rotvec_of_axis_angle4(a):
    a = np.asarray(a)
    return a[..., :3] * a[..., 3:4]


def _pytransform3d() -> dict[str, Triple]:
    br = importlib.import_module("pytransform3d.batch_rotations")
    return {
        "exp_map": (_same, br.matrices_from_compact_axis_angles, np.asarray),
        "log_map": (_same, br.axis_angles_from_matrices, _rotvec_of_axis_angle4),
        "quat_to_matrix": (_same, br.matrices_from_quaternions, np.asarray),
        "matrix_to_quat": (_same, br.quaternions_from_matrices, np.asarray),
        "quat_multiply": (_same, br.batch_concatenate_quaternions, np.asarray),
        "axis_angle_to_matrix": (lambda ax, t: (np.asarray(ax) * np.asarray(t)[..., None],), br.matrices_from_compact_axis_angles, np.asarray),
        "matrix_to_axis_angle": (_same, br.axis_angles_from_matrices, lambda a: (np.asarray(a)[..., :3], np.asarray(a)[..., 3])),
    }


def _numpy_quaternion() -> dict[str, Triple]:
    nq = importlib.import_module("quaternion")
    return {
        "exp_map": (_same, lambda w: nq.as_rotation_matrix(nq.from_rotation_vector(w)), np.asarray),
        "log_map": (_same, lambda R: nq.as_rotation_vector(nq.from_rotation_matrix(R, nonorthogonal=False)), np.asarray),
        "quat_to_matrix": (lambda q: (nq.as_quat_array(q),), nq.as_rotation_matrix, np.asarray),
        "matrix_to_quat": (_same, lambda R: nq.from_rotation_matrix(R, nonorthogonal=False), nq.as_float_array),
        "quat_multiply": (lambda p, q: (nq.as_quat_array(p), nq.as_quat_array(q)), lambda a, b: a * b, nq.as_float_array),
    }


def _quaternionic() -> dict[str, Triple]:
    qn = importlib.import_module("quaternionic")
    return {
        "exp_map": (_same, lambda w: qn.array.from_rotation_vector(w).to_rotation_matrix, np.asarray),
        "log_map": (_same, lambda R: qn.array.from_rotation_matrix(R, nonorthogonal=False).to_rotation_vector, np.asarray),
        "quat_to_matrix": (lambda q: (qn.array(q),), lambda a: a.to_rotation_matrix, np.asarray),
        "matrix_to_quat": (_same, lambda R: qn.array.from_rotation_matrix(R, nonorthogonal=False), lambda a: np.asarray(a.ndarray)),
        "quat_multiply": (lambda p, q: (qn.array(p), qn.array(q)), lambda a, b: a * b, lambda a: np.asarray(a.ndarray)),
    }


def _transforms3d() -> dict[str, Triple]:
    t3 = importlib.import_module("transforms3d")
    ax, eu, qt = t3.axangles, t3.euler, t3.quaternions
    return {
        "exp_map": (_same, lambda w: ax.axangle2mat(w, float(np.sqrt(w @ w))), np.asarray),
        "log_map": (_same, ax.mat2axangle, lambda r: r[0] * r[1]),
        "quat_to_matrix": (_same, qt.quat2mat, np.asarray),
        "matrix_to_quat": (_same, qt.mat2quat, np.asarray),
        "quat_multiply": (_same, qt.qmult, np.asarray),
        "euler_to_matrix": (_same, lambda a: eu.euler2mat(a[0], a[1], a[2], "sxyz"), np.asarray),
        "matrix_to_euler": (_same, lambda R: eu.mat2euler(R, "sxyz"), np.asarray),
        "axis_angle_to_matrix": (_same, ax.axangle2mat, np.asarray),
        "matrix_to_axis_angle": (_same, ax.mat2axangle, lambda r: (np.asarray(r[0]), r[1])),
    }


def _roma() -> dict[str, Triple]:
    torch = importlib.import_module("torch")
    roma = importlib.import_module("roma")

    def tensors(*a):
        return tuple(torch.from_numpy(np.ascontiguousarray(x)) for x in a)

    def quats(*a):
        return tensors(*[_xyzw(q) for q in a])

    def arr(t):
        return t.numpy()

    return {
        "exp_map": (tensors, roma.rotvec_to_rotmat, arr),
        "log_map": (tensors, roma.rotmat_to_rotvec, arr),
        "quat_to_matrix": (quats, lambda q: roma.unitquat_to_rotmat(q), arr),
        "matrix_to_quat": (tensors, roma.rotmat_to_unitquat, lambda t: _wxyz(t.numpy())),
        "quat_multiply": (quats, roma.quat_product, lambda t: _wxyz(t.numpy())),
        "euler_to_matrix": (tensors, lambda a: roma.euler_to_rotmat("xyz", a), arr),
        "matrix_to_euler": (tensors, lambda R: roma.rotmat_to_euler("xyz", R), arr),
    }


#: peer -> (module to import, the table of its conversions, batch API?)
_PEERS = {
    "pytransform3d": ("pytransform3d", _pytransform3d, True),
    "numpy-quaternion": ("quaternion", _numpy_quaternion, True),
    "quaternionic": ("quaternionic", _quaternionic, True),
    "transforms3d": ("transforms3d", _transforms3d, False),
    "roma": ("roma", _roma, True),
}


def available() -> dict[str, tuple[str, dict[str, Triple], bool]]:
    """peer -> (version, conversions, has a batch API), for the peers that import here."""
    out = {}
    for peer, (module, table, batch) in _PEERS.items():
        try:
            mod = importlib.import_module(module)
            out[peer] = (getattr(mod, "__version__", "?"), table(), batch)
        except ImportError:
            continue
    try:  # roma's cost is torch's: say which one
        import torch

        if "roma" in out:
            out["roma"] = (f"{out['roma'][0]} (torch {torch.__version__}, {torch.get_num_threads()} threads)",) + out["roma"][1:]
    except ImportError:
        pass
    return out


@jit
def _read_write(x, out):  # type: ignore[no-untyped-def]
    """Every input element read, every output element written: what no conversion can beat."""
    kin, kout = x.shape[1], out.shape[1]
    for i in range(x.shape[0]):
        s = 0.0
        for k in range(kin):
            s += x[i, k]
        for k in range(kout):
            out[i, k] = s


def floors(args: tuple, n: int, k: int) -> dict[str, Callable[[], object]]:
    """The two floors for ``n`` rows of inputs ``args`` and ``k`` output floats per row (the first
    output): ``read/write`` (a compiled loop over the inputs' elements writing a new output array,
    split over the package's threads as its kernels are: ``rotations.get_num_threads()``) and
    ``copy`` (the first input copied into a pre-allocated array)."""
    arrays = [np.asarray(a, dtype=np.float64) for a in args]
    x = np.ascontiguousarray(np.concatenate([a.reshape(n, -1) for a in arrays], axis=1))
    _read_write(x[:1], np.empty((1, k)))
    buf = np.empty_like(arrays[0])

    def rw():
        out = np.empty((n, k))
        run_parts(lambda lo, hi: _read_write(x[lo:hi], out[lo:hi]) is None, part_bounds(n))
        return out

    return {"read/write": rw, "copy": lambda: np.copyto(buf, arrays[0])}
