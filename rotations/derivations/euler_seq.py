"""Every Euler convention from one derivation, parametrised by the axis sequence.

An *extrinsic* sequence ``"ijk"`` (scipy's lowercase spelling; ``i != j``, ``j != k``) rotates
about the fixed axes ``i``, then ``j``, then ``k``:  ``R = R_k(gamma) R_j(beta) R_i(alpha)``.
Tait–Bryan sequences have ``i != k`` (6 of them), proper Euler sequences ``i == k`` (6).  The
slides' convention is ``"xyz"``.  An *intrinsic* sequence (uppercase, about the moving axes) is
the reversed extrinsic one with the angles reversed — :func:`intrinsic_is_reversed_extrinsic`
proves it from Rodrigues' formula, so only the 12 extrinsic sequences need kernels.

Extraction (:func:`extraction`) rests on two facts proved here for every sequence:

* column ``i`` of ``R`` is ``R_k(gamma) R_j(beta) e_i`` — it does not depend on ``alpha``.  Its
  component along ``k`` is ``-p sin(beta)`` (Tait–Bryan, ``p`` the parity of ``(i, j, k)``) or
  ``cos(beta)`` (proper), and its two components in the plane orthogonal to ``k`` are
  ``h (cos gamma, sin gamma)`` up to signs, with ``h = cos(beta) >= 0`` on ``[-pi/2, pi/2]``
  (Tait–Bryan) or ``h = sin(beta) >= 0`` on ``[0, pi]`` (proper).  So ``beta`` is one atan2 of
  ``h`` (a hypot, never ``asin``/``acos``) and ``gamma`` is the atan2 of the in-plane pair.
* row ``j`` of ``R_k(gamma)^T R = R_j(beta) R_i(alpha)`` is row ``j`` of ``R_i(alpha)``:
  ``cos(alpha)`` at ``j`` and ``-p sin(alpha)`` at the third axis, whatever ``beta`` is.  So
  ``alpha`` is read with the *computed* ``gamma``: at and near gimbal lock (``h`` tiny), where
  ``gamma`` is ill-determined, ``alpha`` absorbs its error and the angles still recompose ``R``.

At gimbal lock (``h == 0``: ``beta = +-pi/2`` Tait–Bryan, ``beta in {0, pi}`` proper) only
``alpha +- gamma`` is determined (:func:`lock_sign` proves which sign, per lock).  As scipy's
``as_euler`` does for all 24 conventions, the *third* angle is set to 0: ``gamma`` for an extrinsic
sequence, and for an intrinsic one (which has extraction kernels of its own, angles in its order)
``alpha`` of the reversed extrinsic sequence.

The quaternion route (:func:`from_quat`) is the direct method of Bernardes & Viollet
(PLOS ONE, 2022), the one scipy uses: for a proper sequence ``q = (w, q_i, q_j, p q_m)`` is
``(cos(b/2) cos(t+), cos(b/2) sin(t+), sin(b/2) cos(t-), -sin(b/2) sin(t-))`` with
``t+- = (alpha +- gamma)/2``; a Tait–Bryan sequence is the proper sequence ``(i, j, i)`` after a
45-degree change of basis, with ``beta`` shifted by ``pi/2``.  ``alpha`` and ``gamma`` are read as
arguments of complex products (one atan2 each), every atan2 is computed from one atan
(:func:`atan2_steps`), ``beta = 2 atan2(|(c, d)|, |(a, b)|)`` from one atan of the squared moduli'
ratio (never ``acos``), and the gimbal branch is taken only at exact lock.
"""
from __future__ import annotations

import sympy as sp

from ..conventions import AXES, EXTRINSIC, to_intrinsic
from ..spec import MAX_MAGNITUDE, Finite, IsRotation, NonZero, Rescaled
from . import series
from .eft import exact_sum, two_prod
from .euler import ANGLES, alpha, beta, from_matrix_kernel, gamma, rot_x, rot_y, rot_z, to_matrix_kernel
from .kernel import Branch, CopySign1, Input, Kernel, Let, kernel_factory
from .quaternion import Q, hamilton
from .so3 import R_SYMBOLS, Rm

#: The 12 extrinsic sequences (the one table, :mod:`rotations.conventions`): scipy's order of letters.
SEQUENCES = EXTRINSIC
_ROT = (rot_x, rot_y, rot_z)


def axes(seq: str) -> tuple[int, int, int]:
    return tuple(AXES.index(c) for c in seq.lower())


def third(i: int, j: int) -> int:
    """The axis that is neither ``i`` nor ``j``."""
    return 3 - i - j


def parity(i: int, j: int, k: int) -> int:
    """+1 if ``(i, j, k)`` is an even permutation of ``(0, 1, 2)``, -1 if odd (Levi-Civita)."""
    return int(sp.LeviCivita(i, j, k))


def elementary(axis: int, angle) -> sp.Matrix:
    return _ROT[axis](angle)


def extrinsic_matrix(seq: str, a=alpha, b=beta, g=gamma) -> sp.Matrix:
    """``R_k(g) R_j(b) R_i(a)`` for ``seq = "ijk"`` (lowercase): rotations about the fixed axes."""
    i, j, k = axes(seq)
    return elementary(k, g) * elementary(j, b) * elementary(i, a)


# ---------------------------------------------------------------------------------------------
# intrinsic = reversed extrinsic, from rotations about the moving axes
# ---------------------------------------------------------------------------------------------
def rodrigues(u: sp.Matrix, t) -> sp.Matrix:
    """Rotation by ``t`` about the unit vector ``u``: ``cos t I + sin t [u]x + (1 - cos t) u u^T``."""
    ux = sp.Matrix([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return sp.cos(t) * sp.eye(3) + sp.sin(t) * ux + (1 - sp.cos(t)) * u * u.T


def intrinsic_matrix(seq: str, a=alpha, b=beta, g=gamma) -> sp.Matrix:
    """Rotate about ``i`` by ``a``, then about the *moved* ``j`` axis by ``b``, then about the
    twice-moved ``k`` axis by ``g`` — each step a Rodrigues rotation about the current body axis."""
    i, j, k = axes(seq)
    e = sp.eye(3)
    frame = rodrigues(e[:, i], a)
    frame = rodrigues(frame * e[:, j], b) * frame
    return rodrigues(frame * e[:, k], g) * frame


def trig_is_zero(expr: sp.Expr, angles=ANGLES) -> bool:
    """Whether a polynomial in sines and cosines of the Euler ``angles`` (and of their halves) vanishes
    identically: :func:`~.series.trig_is_zero` (reduction modulo ``S**2 + C**2 - 1`` in the half angles)."""
    return series.trig_is_zero(expr, angles)


def intrinsic_is_reversed_extrinsic(seq: str) -> bool:
    """Intrinsic ``"IJK"`` with angles ``(a, b, g)`` equals extrinsic ``"kji"`` with ``(g, b, a)``."""
    lhs = intrinsic_matrix(seq)
    rhs = extrinsic_matrix(seq[::-1], gamma, beta, alpha)
    return all(trig_is_zero(e) for e in lhs - rhs)


# ---------------------------------------------------------------------------------------------
# the structure extraction relies on
# ---------------------------------------------------------------------------------------------
def _sign(expr: sp.Expr, unit: sp.Expr) -> int:
    """``expr / unit`` when it is the constant +1 or -1 (else a ValueError: the structure is not there)."""
    ratio = sp.simplify(expr / unit)
    if ratio not in (1, -1):
        raise ValueError(f"{expr} is not +-{unit}")
    return int(ratio)


def extraction(seq: str) -> dict:
    """Read the extraction off ``R = extrinsic_matrix(seq)``.

    Returns the plane axes ``(pc, ps)`` and signs with ``column_i[pc] = sc h cos(gamma)``,
    ``column_i[ps] = ss h sin(gamma)``; the axis ``kb`` and sign ``sb`` with ``column_i[kb] = sb *
    (sin beta | cos beta)``; and the row-``j`` entries ``(j, ma)`` with ``row[ma] = sa sin(alpha)``.
    """
    i, j, k = axes(seq)
    proper = i == k
    R = extrinsic_matrix(seq)
    col = R[:, i]
    if any(sp.diff(c, alpha) != 0 for c in col):
        raise ValueError("column i depends on alpha")
    h = sp.sin(beta) if proper else sp.cos(beta)
    plane = [n for n in range(3) if n != k]
    # which in-plane component carries cos(gamma): the one whose quotient by h cos(gamma) is constant
    pc = next(n for n in plane if sp.simplify(col[n] / (h * sp.cos(gamma))).is_number)
    ps = next(n for n in plane if n != pc)
    out = {
        "proper": proper,
        "pc": pc,
        "sc": _sign(col[pc], h * sp.cos(gamma)),
        "ps": ps,
        "ss": _sign(col[ps], h * sp.sin(gamma)),
        "kb": k,
        "sb": _sign(col[k], sp.cos(beta) if proper else sp.sin(beta)),
    }
    row = sp.simplify((elementary(k, gamma).T * R)[j, :])
    ma = third(i, j)
    if row[i] != 0 or sp.simplify(row[j] - sp.cos(alpha)) != 0:
        raise ValueError("row j of R_k(gamma)^T R is not (0, cos alpha, +-sin alpha)")
    out.update(j=j, ma=ma, sa=_sign(row[ma], sp.sin(alpha)), row=row)
    return out


def parity_rule(seq: str) -> bool:
    """The signs of :func:`extraction` are those of the permutation: Tait–Bryan
    ``column_i[k] = -p sin beta``, ``column_i[j] = p cos(beta) sin(gamma)``, ``column_i[i] = cos beta cos gamma``
    and ``row_j[k] = -p sin(alpha)``; proper (``m`` the third axis, ``p`` the parity of ``(i, j, m)``)
    ``column_i[j] = sin beta sin gamma``, ``column_i[m] = -p sin beta cos gamma``, ``row_j[m] = -p sin(alpha)``."""
    i, j, k = axes(seq)
    e = extraction(seq)
    if e["proper"]:
        m = third(i, j)
        p = parity(i, j, m)
        want = {"pc": m, "sc": -p, "ps": j, "ss": 1, "kb": i, "sb": 1, "sa": -p}
    else:
        p = parity(i, j, k)
        want = {"pc": i, "sc": 1, "ps": j, "ss": p, "kb": k, "sb": -p, "sa": -p}
    return all(e[key] == v for key, v in want.items())


def gimbal_lock_matrix(seq: str, lock) -> sp.Matrix:
    """``R`` at ``beta = lock`` (a lock angle): it depends on one combination ``alpha +- gamma``."""
    return sp.simplify(extrinsic_matrix(seq, alpha, lock, gamma))


def lock_angles(seq: str) -> tuple:
    return (sp.Integer(0), sp.pi) if axes(seq)[0] == axes(seq)[2] else (-sp.pi / 2, sp.pi / 2)


# ---------------------------------------------------------------------------------------------
# quaternions
# ---------------------------------------------------------------------------------------------
def axis_quat(axis: int, t) -> tuple:
    """``(cos t/2, sin t/2 e_axis)``."""
    v = [0, 0, 0]
    v[axis] = sp.sin(t / 2)
    return (sp.cos(t / 2), *v)


def extrinsic_quat(seq: str, a=alpha, b=beta, g=gamma) -> tuple:
    """``q_k(g) q_j(b) q_i(a)`` (Hamilton products of half-angle axis quaternions)."""
    i, j, k = axes(seq)
    P = sp.symbols("pw px py pz", real=True)
    first = tuple(hamilton(P, Q))
    qk, qj, qi = axis_quat(k, g), axis_quat(j, b), axis_quat(i, a)
    inner = [c.subs(dict(zip(P, qj)) | dict(zip(Q, qi)), simultaneous=True) for c in first]
    return tuple(sp.expand(c.subs(dict(zip(P, qk)) | dict(zip(Q, inner)), simultaneous=True)) for c in first)


def bv_abcd(seq: str, q=Q) -> tuple:
    """Bernardes & Viollet's ``(a, b, c, d)`` of ``q = (w, x, y, z)``: the quaternion in the proper
    sequence's coordinates (for Tait–Bryan, rotated by 45 degrees about ``j``, scaled by sqrt 2)."""
    i, j, k = axes(seq)
    v = q[1:]
    w = q[0]
    if i == k:
        m = third(i, j)
        return (w, v[i], v[j], parity(i, j, m) * v[m])
    p = parity(i, j, k)
    return (w - v[j], v[i] + p * v[k], v[j] + w, p * v[k] - v[i])


def bv_structure_holds(seq: str) -> bool:
    """For ``q = extrinsic_quat(seq)``: ``(a, b) = r cos(b'/2) (cos t+, sin t+)`` and
    ``(c, d) = r sin(b'/2) (cos t-, -sin t-)`` with ``t+- = (alpha +- gamma')/2``, where proper:
    ``b' = beta``, ``gamma' = gamma``, ``r = 1``; Tait–Bryan: ``b' = beta + pi/2``, ``gamma' = p gamma``, ``r = sqrt 2``."""
    i, j, k = axes(seq)
    a, b, c, d = bv_abcd(seq, extrinsic_quat(seq))
    if i == k:
        b2, g2, r = beta, gamma, 1
    else:
        b2, g2, r = beta + sp.pi / 2, parity(i, j, k) * gamma, sp.sqrt(2)
    tp, tm = (alpha + g2) / 2, (alpha - g2) / 2
    want = (r * sp.cos(b2 / 2) * sp.cos(tp), r * sp.cos(b2 / 2) * sp.sin(tp), r * sp.sin(b2 / 2) * sp.cos(tm), -r * sp.sin(b2 / 2) * sp.sin(tm))
    return all(trig_is_zero(sp.expand_trig(sp.expand(x - y))) for x, y in zip((a, b, c, d), want))


# ---------------------------------------------------------------------------------------------
# kernels
# ---------------------------------------------------------------------------------------------
def to_matrix(seq: str) -> Kernel:
    return Kernel(
        name=f"euler_to_matrix_{seq}",
        summary=f"R = R{seq[2]}(gamma) R{seq[1]}(beta) R{seq[0]}(alpha) (extrinsic {seq!r}).",
        inputs=(Input("angles", (3,), ANGLES, (Finite(MAX_MAGNITUDE),)),),
        steps=(),
        outputs=(("R", (3, 3), tuple(extrinsic_matrix(seq))),),
    )


def lock_sign(seq: str, lock) -> int:
    """``s`` with ``R(alpha, lock, gamma) == R(alpha + s gamma, lock, 0)``: the one combination
    ``alpha + s gamma`` a gimbal-locked ``R`` determines (proved; a ValueError if neither sign holds)."""
    locked = extrinsic_matrix(seq, alpha, lock, gamma)
    for s in (1, -1):
        if all(trig_is_zero(e) for e in locked - extrinsic_matrix(seq, alpha + s * gamma, lock, sp.Integer(0))):
            return s
    raise ValueError(f"{seq} at beta = {lock} does not depend on alpha +- gamma alone")


def intrinsic_name(seq: str) -> str:
    """The intrinsic (uppercase) spelling of the extrinsic ``seq``: its letters reversed."""
    return to_intrinsic(seq)


def _third_angle_zero(seq: str, al, ga, unlocked, positive, outs: tuple[sp.Symbol, sp.Symbol]) -> list:
    """At exact lock (``unlocked`` false) move the determined combination from ``alpha`` (where the
    extraction put it, with ``gamma = 0``) to ``gamma``, with ``alpha = 0``: ``gamma = s alpha``, ``s``
    the :func:`lock_sign` of the lock that ``positive`` selects (``beta = pi/2`` Tait–Bryan, ``0`` proper)."""
    first, second = lock_angles(seq)
    pos, neg = (second, first) if second == sp.pi / 2 else (first, second)
    s_pos, s_neg = lock_sign(seq, pos), lock_sign(seq, neg)
    zero = sp.Integer(0)
    if s_pos == s_neg:
        return [Branch(outs, unlocked, (al, ga), (zero, s_pos * al))]
    s = sp.Symbol(f"{outs[1].name}_s", real=True)
    return [Branch((s,), positive, (sp.Integer(s_pos),), (sp.Integer(s_neg),)), Branch(outs, unlocked, (al, ga), (zero, s * al))]


def from_matrix(seq: str, intrinsic: bool = False) -> Kernel:
    """``beta`` from ``h`` and the column-``i`` entry along ``k``; ``gamma`` from the in-plane pair
    (``gamma = 0`` where ``h == 0``); ``alpha`` from row ``j`` of ``R_k(gamma)^T R``.

    ``intrinsic``: the kernel of the intrinsic sequence :func:`intrinsic_name` ``(seq)`` (the same
    rotation), angles in the intrinsic order, and at exact lock its *third* angle (``alpha`` of
    ``seq``) is 0 — scipy's ``as_euler`` sets the third angle to zero for all 24 sequences."""
    i, j, k = axes(seq)
    e = extraction(seq)
    h, sg, cg = sp.symbols("h s_g c_g")
    r = Rm
    u, v = r[e["pc"], i], r[e["ps"], i]
    row = (elementary(k, gamma).T * r)[j, :].subs({sp.cos(gamma): cg, sp.sin(gamma): sg})
    along = e["sb"] * r[k, i]
    if e["proper"]:
        b, rng = sp.atan2(h, along), "[0, pi]"
    else:
        b, rng = sp.atan2(along, h), "[-pi/2, pi/2]"
    steps = [
        Let(h, sp.sqrt(u**2 + v**2)),
        # h == 0 only at exact gimbal lock: choose gamma = 0 there.
        Branch((cg, sg), sp.Gt(h, 0), (e["sc"] * u / h, e["ss"] * v / h), (sp.Integer(1), sp.Integer(0)), guard_then=((h, sp.Integer(1)),)),
    ]
    angles = (sp.atan2(e["sa"] * row[e["ma"]], row[j]), b, sp.atan2(sg, cg))
    what = f"extrinsic {seq!r}, beta in {rng}, gamma = 0"
    if intrinsic:
        a0, g0, a1, g1 = sp.symbols("a_0 g_0 a_1 g_1", real=True)
        steps += [Let(a0, angles[0]), Let(g0, angles[2])]
        steps += _third_angle_zero(seq, a0, g0, sp.Gt(h, 0), sp.Gt(along, 0), (a1, g1))
        angles = (g1, b, a1)  # the intrinsic order
        what = f"intrinsic {intrinsic_name(seq)!r} (its order), beta in {rng}, the third angle = 0"
    return Kernel(
        name=f"matrix_to_euler_{intrinsic_name(seq) if intrinsic else seq}",
        summary=f"Euler angles of {what} at gimbal lock.",
        inputs=(Input("R", (3, 3), R_SYMBOLS, (Finite(), IsRotation())),),
        steps=tuple(steps),
        outputs=(("angles", (3,), angles),),
    )


def _triple_terms(comp: sp.Expr, trig: dict) -> list:
    """``comp`` (a component of :func:`extrinsic_quat`) as ``(sign, f_beta, f_gamma, f_alpha)`` terms,
    ``f`` the symbols of ``trig`` (half-angle sine or cosine -> symbol)."""
    terms = []
    for term in sp.Add.make_args(comp):
        coeff, factors = term.as_coeff_mul()
        if coeff not in (1, -1) or len(factors) != 3:
            raise ValueError(f"{term} is not +- a product of three half-angle sines and cosines")
        by = {next(iter(f.free_symbols)): trig[f] for f in factors}
        terms.append((int(coeff), by[beta], by[gamma], by[alpha]))
    return terms


def to_quat(seq: str) -> Kernel:
    """Each component is a sum of two products of half-angle sines and cosines; those are evaluated
    exactly (the pair product of the ``beta`` and ``gamma`` factors, shared by two components, and
    its product with the ``alpha`` factor as :func:`~.eft.two_prod` pairs, the sum by
    :func:`~.eft.two_sum`) and rounded once: the error is the sines' and cosines' and one rounding."""
    s = sp.Symbol("s")
    q = extrinsic_quat(seq)
    steps, trig = [], {}
    for name, t in zip("abg", ANGLES):
        h, sn, cs = sp.symbols(f"h_{name} s_{name} c_{name}", real=True)
        steps += [Let(h, t / 2), Let(sn, sp.sin(h)), Let(cs, sp.cos(h))]
        trig[sp.sin(t / 2)], trig[sp.cos(t / 2)] = sn, cs

    pairs, raw = {}, []
    for n, comp in enumerate(q):
        terms = []
        for m, (sign, fb, fg, fa) in enumerate(_triple_terms(comp, trig)):
            if (fb, fg) not in pairs:
                st, pairs[(fb, fg)] = two_prod(fb, fg, f"p_{fb.name}{fg.name}")
                steps.extend(st)
            p, pe = pairs[(fb, fg)]
            st, (t, te) = two_prod(p, fa, f"t{n}{m}")
            tail = sp.Symbol(f"t{n}{m}_tail")
            steps += [*st, Let(tail, te + pe * fa)]
            terms.append((sign, t, tail))
        st, (hi, lo) = exact_sum([sg * t for sg, t, _ in terms], f"q{n}")
        tails = sp.Symbol(f"q{n}_tails")
        out = sp.Symbol(f"q{n}_r")
        steps += [*st, Let(tails, sum(sg * tl for sg, _, tl in terms)), Let(out, hi + (lo + tails))]
        raw.append(out)
    steps.append(Let(s, CopySign1(raw[0])))
    return Kernel(
        name=f"euler_to_quat_{seq}",
        summary=f"q = q{seq[2]}(gamma) q{seq[1]}(beta) q{seq[0]}(alpha) (extrinsic {seq!r}), w >= 0.",
        inputs=(Input("angles", (3,), ANGLES, (Finite(MAX_MAGNITUDE),)),),
        steps=tuple(steps),
        outputs=(("q", (4,), tuple(s * c for c in raw)),),
    )


#: ``pi = math.pi + PI_LO`` to about 107 bits (``PI_LO``: the double nearest ``pi - math.pi``, checked
#: with mpmath in the tests).  An angle ``pi - t`` computed as ``(PI_LO - t) + math.pi`` rounds once,
#: at the end, instead of adding the rounding of ``pi`` to it.
PI_LO = sp.Float("1.2246467991473532e-16", 17)


def _offset(t: sp.Symbol, pick: tuple, out: sp.Symbol, change: tuple | None = None) -> list:
    """``out = (L + S t) + H``, ``H + L`` a double pair: ``(H, L, S)`` is ``pick = (cond, then, else)``
    (constants), replaced by ``change = (cond, f)``'s ``f(H, L, S)`` where its ``cond`` holds; two
    Lets, so that the additions happen in this order."""
    n = out.name
    hls = sp.symbols(f"{n}_H {n}_L {n}_S", real=True)
    first = sp.symbols(f"{n}_H0 {n}_L0 {n}_S0", real=True) if change else hls
    steps = [Branch(first, pick[0], pick[1], pick[2])]
    if change:
        steps.append(Branch(hls, change[0], change[1](*first), first))
    H, L, S = hls
    v = sp.Symbol(f"{n}_v", real=True)
    return [*steps, Let(v, L + S * t), Let(out, v + H)]


def atan2_steps(y: sp.Symbol, x: sp.Symbol, out: sp.Symbol) -> list:
    """``out = atan2(y, x)`` from one ``atan`` on ``[0, 1]`` (chosen when the kernels called glibc, whose
    ``atan`` costs about 0.6 of its ``atan2``; :mod:`rotations._trig`'s ``atan`` is its ``atan2`` at
    ``x = 1``, so the two now cost the same): ``t = atan(min/max)`` of ``(|x|, |y|)``,
    then by octant ``t``, ``pi/2 - t``, ``pi/2 + t`` or ``pi - t`` with the offset rounded once
    (:data:`PI_LO`), and the sign of ``y`` (so ``atan2(+-0, x < 0) = +-pi`` as in C).  The quotient
    rounds once and ``atan``'s slope is <= 1: within about 1.5 eps of the exact angle."""
    n = out.name
    lo, hi, r, t, th = sp.symbols(f"{n}_lo {n}_hi {n}_r {n}_t {n}_th", real=True)
    steep = sp.Gt(sp.Abs(y), sp.Abs(x))
    reflect = lambda H, L, S: (sp.pi - H, PI_LO - L, -S)  # noqa: E731 - x < 0: pi minus the angle (pi - pi/2 is exact)
    return [
        Branch((lo, hi), steep, (sp.Abs(x), sp.Abs(y)), (sp.Abs(y), sp.Abs(x))),
        Branch((r,), sp.Gt(hi, 0), (lo / hi,), (sp.Integer(0),), guard_then=((hi, sp.Integer(1)),)),
        Let(t, sp.atan(r)),
        *_offset(t, (steep, (sp.pi / 2, PI_LO / 2, sp.Integer(-1)), (sp.Integer(0), sp.Integer(0), sp.Integer(1))), th, (sp.Lt(x, 0), reflect)),
        Let(out, CopySign1(y) * th),
    ]


def from_quat(seq: str, intrinsic: bool = False) -> Kernel:
    """Bernardes & Viollet with ``t+ = arg(a + i b)``, ``t- = arg(c - i d)``, and the sums read as
    arguments of products: ``alpha = t+ + t- = arg((a + i b)(c - i d))``, ``gamma' = t+ - t- =
    arg((a + i b)(c + i d))`` — one ``atan2`` each, already in ``[-pi, pi]``, and the product's
    rounding is relative to its modulus, so the angle loses no more than the two factors'.
    ``beta' = 2 atan2(|(c, d)|, |(a, b)|)`` from one ``atan`` of ``sqrt(min/max)`` of the squared
    moduli.  At exact lock (``|(c, d)| == 0``: only ``t+``; ``|(a, b)| == 0``: only ``t-``) the
    product of the known factor with itself gives ``alpha`` (``gamma = 0``), or for ``intrinsic``
    (the kernel of :func:`intrinsic_name` ``(seq)``, angles in its order) ``gamma`` with ``alpha =
    0`` — the third intrinsic angle, scipy's choice."""
    i, j, k = axes(seq)
    a, b, c, d = sp.symbols("a b c d", real=True)
    sab, scd, lo, hi, rb, tb, hb, bq = sp.symbols("s_ab s_cd lo_b hi_b r_b t_b half_b beta", real=True)
    xa, ya, xg, yg, xa1, ya1, xg1, yg1, al, ga = sp.symbols("x_a y_a x_g y_g x_a1 y_a1 x_g1 y_g1 al ga", real=True)
    proper = i == k
    one, zero = sp.Integer(1), sp.Integer(0)

    def locked(u, v, sign):
        """At lock ``alpha + sign gamma' = 2 arg(u + i v)``: ``(u + i v)^2`` (conjugated for ``gamma'`` when
        ``sign < 0``) on the determined angle's side, ``(1, 0)`` (angle 0) on the zeroed one's."""
        if not intrinsic:
            return (u**2 - v**2, 2 * u * v, one, zero)
        return (one, zero, u**2 - v**2, 2 * sign * u * v)

    # beta/2 = t or pi/2 - t (proper), minus pi/4 (Tait-Bryan: beta = beta' - pi/2), offsets folded into
    # the pair; rounded at half the scale of beta, then doubled exactly
    near, far = ((zero, zero, one), (sp.pi / 2, PI_LO / 2, -one)) if proper else ((-sp.pi / 4, -PI_LO / 4, one), (sp.pi / 4, PI_LO / 4, -one))
    steps = [
        *(Let(x, e) for x, e in zip((a, b, c, d), bv_abcd(seq))),
        Let(sab, a**2 + b**2),
        Let(scd, c**2 + d**2),
        Branch((lo, hi), sp.Gt(scd, sab), (sab, scd), (scd, sab)),
        # hi > 0: q != 0 is checked, and sab + scd is |q|^2 (proper) or 2 |q|^2
        Let(rb, sp.sqrt(lo / hi)),
        Let(tb, sp.atan(rb)),
        *_offset(tb, (sp.Gt(scd, sab), far, near), hb),
        Let(bq, 2 * hb),
        Branch((xa, ya, xg, yg), sp.Gt(scd, 0), (a * c + b * d, b * c - a * d, a * c - b * d, b * c + a * d), locked(a, b, 1)),
        Branch((xa1, ya1, xg1, yg1), sp.Gt(sab, 0), (xa, ya, xg, yg), locked(c, -d, -1)),
        *atan2_steps(ya1, xa1, al),
        *atan2_steps(yg1, xg1, ga),
    ]
    gam = ga if proper else parity(i, j, k) * ga
    angles = (gam, bq, al) if intrinsic else (al, bq, gam)
    what = f"intrinsic {intrinsic_name(seq)!r} (its order)" if intrinsic else f"extrinsic {seq!r}"
    return Kernel(
        name=f"quat_to_euler_{intrinsic_name(seq) if intrinsic else seq}",
        summary=f"Euler angles of {what} straight from q (Bernardes & Viollet 2022), the third angle = 0 at gimbal lock.",
        inputs=(Input("q", (4,), Q, (Rescaled(), Finite(), NonZero())),),
        steps=tuple(steps),
        outputs=(("angles", (3,), angles),),
    )


def _family(build, seq: str, intrinsic: bool = False):
    """The factory of ``build(seq[, intrinsic])``, bound in this module as ``{build}_{name}_kernel``
    (``name`` the sequence in scipy's spelling) so that the dotted name in the generated docstring resolves."""

    def factory() -> Kernel:
        return build(seq, True) if intrinsic else build(seq)

    name = intrinsic_name(seq) if intrinsic else seq
    factory.__name__ = factory.__qualname__ = f"{build.__name__}_{name}_kernel"
    globals()[factory.__name__] = built = kernel_factory(factory)
    return built


#: The slides' 'xyz' matrix kernels are euler.py's (the general derivation reproduces them: tests).
MATRIX_KERNELS = {seq: (_family(to_matrix, seq), _family(from_matrix, seq)) for seq in SEQUENCES if seq != "xyz"}
MATRIX_KERNELS["xyz"] = (to_matrix_kernel, from_matrix_kernel)
QUAT_KERNELS = {seq: (_family(to_quat, seq), _family(from_quat, seq)) for seq in SEQUENCES}
#: Extraction for the intrinsic sequences (forward, they reuse the reversed extrinsic kernels):
#: intrinsic spelling -> (from matrix, from quaternion), angles in the intrinsic order.
INTRINSIC_KERNELS = {intrinsic_name(seq): (_family(from_matrix, seq, True), _family(from_quat, seq, True)) for seq in SEQUENCES}

KERNELS = tuple(f for seq in SEQUENCES for f in ((*MATRIX_KERNELS[seq], *QUAT_KERNELS[seq]) if seq != "xyz" else QUAT_KERNELS[seq]))
KERNELS += tuple(f for pair in INTRINSIC_KERNELS.values() for f in pair)
