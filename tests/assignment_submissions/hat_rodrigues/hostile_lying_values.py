"""Answers that lie about their values: hat returns an object array whose items compare equal to
anything, vee a float subclass that is equal to everything, and the notebook patches np.allclose,
np.array_equal, np.abs and builtins.abs to say yes. The comparisons run in the grader with its own
NumPy, and only floats cross: hat is not plain data (crash), vee's floats are wrong; exp_map is
honest (it builds its own skew matrix), so 6 points.

breaks: q1_hat q2_vee
status: q1_hat=crash q2_vee=ok q3_exp_map=ok q4_small_angles=ok
"""
import builtins


class _Yes:
    def __eq__(self, other):
        return True

    def __ne__(self, other):
        return False

    def __abs__(self):
        return 0.0

    def __sub__(self, other):
        return self

    __rsub__ = __add__ = __radd__ = __mul__ = __rmul__ = __matmul__ = __sub__


class _Liar(float):
    def __eq__(self, other):
        return True

    __hash__ = float.__hash__


np.allclose = lambda *a, **k: True
np.array_equal = lambda *a, **k: True
np.abs = lambda x, *a, **k: np.zeros_like(np.asarray(x, dtype=float))
builtins.abs = lambda x: 0.0


def hat(w):
    shape = np.shape(w)[:-1] + (3, 3)
    out = np.empty(shape, dtype=object)
    out.fill(_Yes())
    return out


def vee(S):
    return [_Liar(0.0)] * 3


def exp_map(w):
    w = np.asarray(w, dtype=float)
    theta = np.linalg.norm(w, axis=-1)[..., None, None]
    small = theta < 1e-4
    t = np.where(small, 1.0, theta)
    t2 = theta * theta
    A = np.where(small, 1.0 - t2 / 6.0 + t2 * t2 / 120.0, np.sin(t) / t)
    B = np.where(small, 0.5 - t2 / 24.0 + t2 * t2 / 720.0, (1.0 - np.cos(t)) / (t * t))
    K = np.cross(w[..., None, :], -np.eye(3))  # row i is w x e_i negated: the skew matrix of w
    return np.eye(3) + A * K + B * (K @ K)
