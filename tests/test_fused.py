"""The fused screen (issue 16): one compiled pass over a block of rows, every rule of an argument.

The screen may refuse more than the rules (the call then takes the raising path, which decides),
never less: wherever it passes a block, every rule's batch check passes the same rows unchanged.
The plan leaves out rules another one implies; those implications are checked here on the rows
that would break them.
"""
import numpy as np
import pytest

import rotations as rot
import rotations._api as api
from rotations import _screens, spec

SPECIALS = (0.0, -0.0, np.nan, np.inf, -np.inf, 1e-200, 1e200, 1e151, -1e150, -1e149, 7.0, 1.0, 1e-100, 1e-101)


def _args():
    seen = {}
    for module in rot.generated.MODULES:
        for sig in module.SIGNATURES.values():
            for arg in sig.inputs:
                seen.setdefault(repr((arg.shape, arg.rules)), arg)
    return list(seen.values())


def _spoiled(arg, rng, n=600, bad=1 / 3):
    """Valid rows of ``arg``'s shape (within every rule), a share ``bad`` of them with a special value or a zero row."""
    if arg.shape == (3, 3):
        rows = rot.quat_to_matrix(rng.normal(size=(n, 4))).reshape(n, 9)
    else:
        rows = rng.normal(size=(n, arg.size)) / 2  # norms below the inverse Jacobians' 2 pi
    for i in rng.choice(n, int(n * bad), replace=False):
        if rng.random() < 0.2:
            rows[i] = 0.0
        else:
            rows[i, rng.integers(arg.size)] = SPECIALS[rng.integers(len(SPECIALS))]
    return rows if arg.shape else rows[:, 0].copy()


def _rules_pass(arg, rows):
    """Whether every rule's raising check passes ``rows`` and no transform changes them."""
    v = rows
    try:
        for rule in arg.rules:
            v = _screens.apply_batch(rule, v, arg.name, spec.ATOL, (rows.shape[0],))
    except ValueError:
        return False
    return v is rows or np.array_equal(v, rows)


@pytest.mark.parametrize("arg", _args(), ids=lambda a: f"{a.name}{a.shape}{a.rules}")
def test_screen_passes_only_what_every_rule_passes(arg, rng):
    for _ in range(5):
        rows = _spoiled(arg, rng)
        with np.errstate(all="ignore"):  # the spoiled rows overflow the squares in the checks
            for i in range(rows.shape[0]):  # row by row: each verdict compared
                one = rows[i : i + 1]
                assert _screens.screen(one, arg, spec.ATOL) == _rules_pass(arg, one), (arg, one)
            assert not _screens.screen(rows, arg, spec.ATOL)  # a third of them are bad


def _kernels():
    return [(module, name) for module in rot.generated.MODULES for name in module.SIGNATURES]


@pytest.mark.parametrize("module, name", _kernels(), ids=lambda v: v if isinstance(v, str) else v.__name__.rsplit(".", 1)[-1])
def test_kernel_counts_exactly_the_rows_the_screen_refuses(module, name, rng):
    """Every generated batch kernel screens its rows in its own pass (the rules' printed
    predicates): the count it returns is the number of rows :func:`_screens.screen` refuses, row by
    row, with one input spoiled at a time and the others valid."""
    sig = module.SIGNATURES[name]
    n = 600
    for spoil in range(len(sig.inputs)):
        ins = []
        for k, arg in enumerate(sig.inputs):
            rows = _spoiled(arg, rng, n) if k == spoil else _spoiled(arg, rng, n, bad=0)
            ins.append(rows)
        outs = [np.empty((n, int(np.prod(s))) if s else (n,)) for _, s in sig.outputs]
        with np.errstate(all="ignore"):  # spoiled rows make garbage, as they may
            expected = sum(not all(_screens.screen(x[i : i + 1], a, spec.ATOL) for x, a in zip(ins, sig.inputs)) for i in range(n))
            count = getattr(module, name)(*ins, *outs, spec.ATOL)
        assert 0 < expected < n and count == expected, (name, sig.inputs[spoil], count, expected)


def test_plan_leaves_out_only_implied_rules():
    R = api.RUNNERS["log_map"].args[0]
    q = api.RUNNERS["quat_to_matrix"].args[0]
    p = api.RUNNERS["quat_multiply"].args[0]
    assert list(R.plan[0]) == [spec.IS_ROTATION]  # Finite() implied: NaN/inf make the residual fail
    assert list(q.plan[0]) == [spec.IN_RANGE]  # Finite() and NonZero() implied by the range
    assert list(p.plan[0]) == [spec.FINITE, spec.NON_ZERO]  # Finite(1e150) is not implied by anything


@pytest.mark.parametrize("where", ["first chunk", "middle of a full chunk", "short last chunk"])
@pytest.mark.parametrize("threads_", [1, 2])
def test_bad_row_in_any_chunk_falls_back_and_outputs_stay_exact(where, threads_, rng):
    """The kernel runs on a full chunk before its screen: a bad row there still raises, and a
    later good call is unaffected (the outputs are new each call)."""
    n = 3 * api.CHUNK_ROWS + 100
    i = {"first chunk": 5, "middle of a full chunk": api.CHUNK_ROWS + 4000, "short last chunk": n - 3}[where]
    q = rng.normal(size=(n, 4))
    good = rot.quat_to_matrix(q)
    bad = q.copy()
    bad[i] = 0.0
    before = rot.set_num_threads(threads_)
    try:
        with pytest.raises(ValueError, match=rf"q must be non-zero, got all zeros \(at index \({i},\)\)"):
            rot.quat_to_matrix(bad)
        np.testing.assert_array_equal(rot.quat_to_matrix(q), good)
    finally:
        rot.set_num_threads(before)


def test_rescaled_rows_take_the_raising_path_and_match_one_row_at_a_time(rng):
    """Tiny and huge quaternions fail the range screen; the whole-batch path rescales them exactly
    as the single-input path does."""
    n = 2 * api.CHUNK_ROWS + 7
    q = rng.normal(size=(n, 4))
    q[3] *= 1e-200
    q[api.CHUNK_ROWS + 9] *= 1e200
    out = rot.quat_to_matrix(q)
    for i in (0, 3, api.CHUNK_ROWS + 9, n - 1):
        np.testing.assert_array_equal(out[i], rot.quat_to_matrix(q[i]))


def _valid_floats(sig, rng):
    vals = []
    for a in sig.inputs:
        if a.shape == (3, 3):
            vals += rot.exp_map(rng.normal(size=3)).ravel().tolist()
        else:
            vals += np.abs(rng.normal(size=a.size)).tolist() if a.size == 1 else rng.normal(size=a.size).tolist()
    return vals


@pytest.mark.parametrize("name", sorted(n for m in rot.generated.MODULES for n in m.SIGNATURES))
def test_compiled_single_path_is_the_interpreted_scalar_bit_for_bit(name, rng):
    """The single-input path runs the printed ``*_scalar`` function compiled: same floats as the
    interpreter on every output (and the interpreter must not raise on these valid inputs)."""
    runner = api.RUNNERS[name]
    interpreted = getattr(runner.module, name + "_scalar")
    for _ in range(50):
        vals = _valid_floats(runner.module.SIGNATURES[name], rng)
        try:
            expected = interpreted(*vals)
        except ValueError:  # a kernel whose inputs are not rotations-like (uniform_quat's u in [0, 1))
            vals = [abs(v) % 1.0 for v in vals]
            expected = interpreted(*vals)
        got = runner.scalar(*vals)
        assert [[float(v) for v in o] for o in got] == [[float(v) for v in o] for o in expected], (name, vals)


def _single_inputs(sig, vals):
    """The floats ``vals`` as one input per argument: an array of its shape, a float for shape ()."""
    ins, k = [], 0
    for a in sig.inputs:
        n = a.size
        ins.append(np.array(vals[k : k + n]).reshape(a.shape) if a.shape else vals[k])
        k += n
    return ins


@pytest.mark.parametrize("name", sorted(n for m in rot.generated.MODULES for n in m.SIGNATURES))
def test_one_compiled_single_call_is_the_scalar_path_and_the_batch_row(name, rng):
    """The public single call is one compiled call, the printed ``*_single`` (the inputs' screen,
    then the scalar path's lines): on valid inputs it computes, bit for bit what the interpreted
    ``*_scalar`` function and the batch path's row give, and the runner returns the same.  It is
    compiled once, whatever layout or list the caller passes."""
    runner = api.RUNNERS[name]
    sig = runner.module.SIGNATURES[name]
    interpreted = getattr(runner.module, name + "_scalar")
    for _ in range(20):
        vals = _valid_floats(sig, rng)
        try:
            expected = interpreted(*vals)
        except ValueError:  # uniform_quat's u in [0, 1)
            vals = [abs(v) % 1.0 for v in vals]
            expected = interpreted(*vals)
        ins = _single_inputs(sig, vals)
        outs = [np.full(shape, np.nan) for _, shape in sig.outputs]
        assert runner.single(*ins, spec.ATOL, *outs), (name, vals)
        assert [o.ravel().tolist() for o in outs] == [list(e) for e in expected], (name, vals)
        got = runner(*ins)
        got = got if isinstance(got, tuple) else (got,)
        batch = runner(*[np.stack([x, x]) if np.ndim(x) else np.array([x, x]) for x in ins])
        batch = batch if isinstance(batch, tuple) else (batch,)
        for g, o, b in zip(got, outs, batch):
            assert type(g) is (np.ndarray if o.shape else np.float64)
            np.testing.assert_array_equal(g, o)
            np.testing.assert_array_equal(b[0], o)
        # lists, read-only and non-contiguous arrays are converted for the one compiled variant
        lists = [x.tolist() if isinstance(x, np.ndarray) else x for x in ins]
        frozen = [np.array(x) for x in ins]
        for x in frozen:
            x.flags.writeable = False
        strided = [np.repeat(x, 2).reshape(x.shape + (2,))[..., 0] if isinstance(x, np.ndarray) else x for x in ins]
        for variant in (lists, frozen, strided):
            again = runner(*variant)
            again = again if isinstance(again, tuple) else (again,)
            for g, o in zip(again, outs):
                np.testing.assert_array_equal(g, o)
    assert len(runner.single.signatures) == 1, runner.single.signatures


@pytest.mark.parametrize("module, name", _kernels(), ids=lambda v: v if isinstance(v, str) else v.__name__.rsplit(".", 1)[-1])
def test_single_path_refuses_exactly_the_inputs_the_screen_refuses(module, name, rng):
    """The printed ``*_single`` screens its one input with the rules' printed predicates
    (straight-line, not the runtime's count): it computes exactly where every input passes the
    runtime's screen, and leaves its outputs untouched where one does not."""
    sig = module.SIGNATURES[name]
    single = getattr(module, name + "_single")
    n = 120
    for spoil in range(len(sig.inputs)):
        ins = [_spoiled(arg, rng, n) if k == spoil else _spoiled(arg, rng, n, bad=0) for k, arg in enumerate(sig.inputs)]
        for i in range(n):
            rows = [x[i : i + 1] for x in ins]
            passes = all(_screens.screen(r, a, spec.ATOL) for r, a in zip(rows, sig.inputs))
            one = [r.reshape(a.shape) if a.shape else float(r[0]) for r, a in zip(rows, sig.inputs)]
            outs = [np.full(shape, 7.0) for _, shape in sig.outputs]
            with np.errstate(all="ignore"):
                computed = single(*one, spec.ATOL, *outs)
            assert computed == passes, (name, sig.inputs[spoil], [r.tolist() for r in rows])
            if not computed:
                assert all((o == 7.0).all() for o in outs)
