"""Drift and determinism of the generated code: it must be exactly what the derivations print."""
from __future__ import annotations

import hashlib
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from test_fused import _spoiled  # valid rows of an argument's shape (bad=0)

import rotations.codegen as codegen

ROOT = Path(__file__).resolve().parent.parent


def _run(*args, cwd=ROOT, env=None):
    return subprocess.run([sys.executable, "-m", "rotations.codegen", *args], cwd=cwd, env=env, capture_output=True, text=True)


# runs the whole generator (SymPy, half a minute): make test, not make check, which runs --check once
@pytest.mark.slow
def test_check_passes_on_committed_files():
    result = _run("--check")
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.fixture(scope="module")
def generated() -> dict[str, str]:
    """What the derivations print, rendered once for this module's tests (in this process: a few
    seconds once the kernels are built, where each command in a new process derives them again)."""
    return codegen.generate()


@pytest.fixture
def cli(generated, monkeypatch, capsys):
    """``python -m rotations.codegen ARGS`` in this process over :func:`generated`: its exit status,
    stdout and stderr.  The command itself, in a process of its own, is test_check_passes_on_committed_files."""
    monkeypatch.setattr(codegen, "generate", lambda: dict(generated))

    def run(*args: str) -> tuple[int, str, str]:
        status = codegen.main(list(args))
        out, err = capsys.readouterr()
        return status, out, err

    return run


# renders every module once per worker (the fixture): make test; make check runs --check --quick
@pytest.mark.slow
def test_check_fails_after_hand_edit(tmp_path, cli):
    out = tmp_path / "generated"
    shutil.copytree(codegen.GENERATED, out)
    target = out / "so3.py"
    text = target.read_text()
    edited = text.replace("def exp_map(w, R, atol=ATOL):", "def exp_map(w, R, atol=ATOL):  # tweaked by hand", 1)
    assert edited != text
    target.write_text(edited)
    status, stdout, stderr = cli("--check", "--out", str(out))
    assert status == 1
    assert "tweaked by hand" in stdout  # the unified diff shows the edit
    assert "stale" in stderr


# renders every module once per worker (the fixture): make test; make check runs --check --quick
@pytest.mark.slow
def test_check_fails_when_a_file_is_missing(tmp_path, cli):
    out = tmp_path / "generated"
    shutil.copytree(codegen.GENERATED, out)
    (out / "euler.py").unlink()
    assert cli("--check", "--out", str(out))[0] == 1


# renders every module once per worker (the fixture): make test; make check runs --check --quick
@pytest.mark.slow
def test_update_writes_what_check_accepts(tmp_path, cli, generated):
    out = tmp_path / "gen"
    assert cli("--update", "--out", str(out))[0] == 0
    assert cli("--check", "--out", str(out))[0] == 0
    for name in generated:
        assert (out / name).read_text() == (codegen.GENERATED / name).read_text()


# runs the whole generator in a new process (SymPy, half a minute)
@pytest.mark.slow
def test_output_is_identical_across_hash_seeds(tmp_path, generated):
    """The generator under another string-hash seed prints the same bytes as in this process (whose
    seed is random, or whatever PYTHONHASHSEED says: the other seed is chosen to differ from it)."""
    seed = "12345" if os.environ.get("PYTHONHASHSEED") == "0" else "0"
    out = tmp_path / f"seed{seed}"
    result = _run("--out", str(out), env=dict(os.environ, PYTHONHASHSEED=seed))
    assert result.returncode == 0, result.stderr
    texts = {p.name: p.read_bytes() for p in sorted(out.glob("*.py"))}
    assert texts == {name: text.encode("utf-8") for name, text in generated.items()}


def _sources_copy(tmp_path, monkeypatch):
    """A copy of the sources the generated headers hash, which codegen then reads (to be edited)."""
    fake = tmp_path / "rotations"
    for folder in ("derivations", "codegen"):
        shutil.copytree(codegen.PACKAGE / folder, fake / folder)
    for name in ("spec.py", "_trig.py", "_jit.py", "conventions.py"):
        shutil.copy(codegen.PACKAGE / name, fake / name)
    monkeypatch.setattr(codegen, "PACKAGE", fake)
    return fake


def test_quick_check_passes_on_committed_files_and_fails_on_each_kind_of_staleness(tmp_path, monkeypatch, capsys):
    """``--check --quick`` (make check) reads the headers' hashes: it accepts the committed files and
    refuses a hand edit anywhere in a file, a missing file, and a file whose sources changed since
    it was printed (here a derivation, as a contributor's edit would)."""
    assert codegen.main(["--check", "--quick"]) == 0
    out = tmp_path / "generated"
    shutil.copytree(codegen.GENERATED, out)
    for name, edit in [("so3.py", lambda t: t.replace("def exp_map(", "def exp_map(  ", 1)),
                       ("ops.py", lambda t: t + "\n"),
                       ("euler.py", lambda t: t.replace("# Derived in", "# derived in", 1))]:
        path = out / name
        text = path.read_text()
        path.write_text(edit(text))
        assert codegen.quick_check(out) == [f"{name}: edited since it was printed (its text does not hash to its header's)"]
        path.write_text(text)
    (out / "quaternion.py").unlink()
    assert codegen.main(["--check", "--quick", "--out", str(out)]) == 1
    assert "quaternion.py: missing" in capsys.readouterr().err
    shutil.copy(codegen.GENERATED / "quaternion.py", out / "quaternion.py")
    fake = _sources_copy(tmp_path, monkeypatch)
    assert codegen.quick_check(out) == []
    with open(fake / "derivations" / "jacobians.py", "a") as fh:
        fh.write("\n# a change\n")
    # se3.py is printed from derivations/se3.py, which imports jacobians.py: both are stale
    assert codegen.quick_check(out) == [f"{name}: its sources or the SymPy version changed since it was printed" for name in ("jacobians.py", "se3.py")]


def test_header_names_sympy_version_and_source_hash():
    """The committed files' headers (what the generator prints is compared with them in
    test_check_passes_on_committed_files)."""
    import sympy

    for name in [f"{m}.py" for m in codegen.modules()] + ["__init__.py"]:
        text = (codegen.GENERATED / name).read_text(encoding="utf-8")
        first = text.splitlines()[0]
        assert "GENERATED" in first and "do not edit" in first, name
        if name != "__init__.py":
            assert f"SymPy {sympy.__version__}" in text
            assert codegen.source_hash(name.removesuffix(".py"), text) in text
            lines = text.split("\n")
            assert lines[3] == codegen.TEXT_HASH + hashlib.sha256("\n".join(lines[:3] + lines[4:]).encode()).hexdigest()


def test_source_hash_tracks_each_modules_own_sources(tmp_path, monkeypatch):
    """Each generated file's header hashes what it is printed from: its derivation and what that imports,
    the generator, spec.py and _trig.py; a change elsewhere leaves its header as it is."""
    modules = list(codegen.modules())
    before = {m: codegen.source_hash(m) for m in modules}
    fake = _sources_copy(tmp_path, monkeypatch)
    assert {m: codegen.source_hash(m) for m in modules} == before

    def touch(name):
        with open(fake / name, "a") as fh:
            fh.write("\n# a change\n")
        now = {m: codegen.source_hash(m) for m in modules}
        changed = {m for m in modules if now[m] != before[m]}
        before.update(now)
        return changed

    # every derivation builds on so3's symbols: all change; the Jacobians are imported by se3's derivation
    # alone, and the Euler table is read by euler_seq alone
    assert touch("derivations/so3.py") == set(modules)
    assert touch("derivations/jacobians.py") == {"jacobians", "se3"}
    assert touch("conventions.py") == {"euler_seq"}
    assert touch("derivations/quaternion.py") == {"quaternion", "euler_seq", "ops", "jacobians", "se3"}
    # the compiled single paths embed spec.py's screen and every sine inlines _trig's: all change
    assert touch("spec.py") == set(modules)
    assert touch("_trig.py") == set(modules)
    assert touch("codegen/emit.py") == set(modules)


def test_sympy_is_pinned_exactly():
    text = (ROOT / "pyproject.toml").read_text()
    import sympy

    assert f'"sympy=={sympy.__version__}"' in text


def test_generated_code_has_no_piecewise_or_select():
    for text in codegen.generate().values():
        assert "select(" not in text and "Piecewise" not in text


def _compiled(text):
    """Exec'd generated source, compiled with the package's options (uncached: it has no file)."""
    import math

    import numba

    from rotations import _trig, spec
    from rotations._jit import OPTIONS
    from rotations.codegen.emit import BLOCK
    from rotations.generated.so3 import rotation_residual_scalar_jit

    namespace = {"math": math, "np": np, "jit": numba.njit(**OPTIONS), "BLOCK": BLOCK, "_trig": _trig, "ATOL": spec.ATOL,
                 "rotation_residual_scalar_jit": rotation_residual_scalar_jit}
    exec(text, namespace)
    return namespace


def test_generated_kernels_are_checked_as_printed():
    """conftest runs every small batch that passes the screen through the kernel's printed source
    too: an overflow in it (here x*x of 1e200, which the default rule, finite, lets through) fails
    the test that caused it, although the compiled loop itself reports nothing."""
    import sympy as sp

    from conftest import _checked
    from rotations.codegen.emit import render_kernel
    from rotations.derivations.kernel import Kernel

    x = sp.Symbol("x")
    kernel = Kernel(name="square", summary="test kernel", inputs=(("v", (1,), (x,)),), steps=(), outputs=(("s", (), (x * x,)),))
    checked = _checked("square", _compiled(render_kernel(kernel))["square"], 1, 1)
    assert checked(np.full((4, 1), 3.0), np.empty(4)) == 0
    with pytest.raises(FloatingPointError, match="square, run as Python"):
        checked(np.full((4, 1), 1e200), np.empty(4))
    assert checked(np.full((4, 1), np.inf), np.empty(4)) == 4  # refused by the screen: nothing to run as Python


def test_phased_batch_path_matches_the_scalar_path_on_a_synthetic_kernel():
    """The printer's phase split on a kernel with two rounds of libm calls (one call's result is
    another's argument), a call on one side of a guarded branch, a pivot and a scalar output:
    over several blocks (and a partial one), the compiled batch path equals the scalar path bit
    for bit, and every libm call sits in a loop of its own."""
    import math

    import sympy as sp

    from rotations.codegen.emit import BLOCK, render_kernel
    from rotations.derivations.kernel import Branch, Kernel, Let, Pivot

    x0, x1, t, a, b, c, k = sp.symbols("x0 x1 t a b c k")
    kernel = Kernel(
        name="synthetic",
        summary="test kernel",
        inputs=(("x", (2,), (x0, x1)), ("ang", (), (t,))),
        steps=(
            Let(a, sp.sin(t) * x0 + x1**2),
            Let(b, sp.atan2(a, sp.cos(a) + 2)),  # second round: depends on a call's result
            Branch((c,), x1**2 < sp.Rational(1, 100), (1 + x1**2 / 2,), (sp.tan(x1) / x1,), guard_else=((x1, sp.Integer(1)),)),
            Pivot((k,), (x0, x1, -x0), ((x0 + b,), (x1 - b,), (c * b,))),
        ),
        outputs=(("out", (2, 2), (a, b, c, k)), ("s", (), (a * b,))),
    )
    text = render_kernel(kernel)
    namespace = _compiled(text)
    from rotations import spec

    batch, scalar = namespace["synthetic"], namespace["synthetic_scalar"]
    src = text.split("def synthetic_scalar")[0]
    for line in src.splitlines():
        if "sincos_reduced(" in line or "math.atan2(" in line or "math.tan(" in line:
            assert line.strip().startswith("_f") or "= math." in line or "= _trig." in line  # a hoisted call, alone on its line
    assert "_trig.sincos_reduced(t)" in src and "if not (abs(t) <= _trig.LIMIT):" in src  # libm redoes rows beyond its range
    assert "_trig.atan2_reduced(a, " in src and "math.atan2(a, " in src and "redo_b[n_redo] = j" in src  # listed first, then redone
    assert src.count("for j in range(block)") >= 5  # copy in, arithmetic, calls, arithmetic, calls, ...

    rng = np.random.default_rng(7)
    n = 3 * BLOCK + 17
    x = rng.normal(size=(n, 2))
    x[::5, 1] = rng.normal(size=x[::5, 1].shape) * 1e-3  # some rows on the Taylor side
    ang = rng.uniform(-4, 4, n)
    ang[::7] = rng.uniform(-1e7, 1e7, ang[::7].size)  # beyond rotations._trig.LIMIT
    out, s = np.empty((n, 4)), np.empty(n)
    assert batch(x, ang, out, s) == 0  # every row passes the screen printed into the pass
    bad_x, bad_ang = x.copy(), ang.copy()
    bad_x[[3, BLOCK + 1], 0], bad_ang[[5, n - 1]] = np.nan, np.inf
    assert batch(bad_x, ang, np.empty((n, 4)), np.empty(n)) == 2 and batch(bad_x, bad_ang, np.empty((n, 4)), np.empty(n)) == 4
    single = namespace["synthetic_single"]
    o, so = np.empty((2, 2)), np.empty(())
    for i in range(0, n, 37):
        (o0, o1, o2, o3), (si,) = scalar(x[i, 0], x[i, 1], ang[i])
        assert out[i].tolist() == [o0, o1, o2, o3] and s[i] == si
        # the compiled single path: the same lines on one input, a (2, 2) and a () output
        assert single(x[i].copy(), float(ang[i]), spec.ATOL, o, so)
        assert o.ravel().tolist() == [o0, o1, o2, o3] and so[()] == si
    # its screen: the default rule (finite) of either input refuses, leaving the outputs untouched
    o[:], so[()] = 7.0, 7.0
    assert not single(np.array([np.nan, 1.0]), 0.5, spec.ATOL, o, so)
    assert not single(np.array([1.0, 1.0]), math.inf, spec.ATOL, o, so)
    assert (o == 7.0).all() and so[()] == 7.0


@pytest.mark.parametrize("name", ["log_map", "quat_multiply", "axis_angle_to_matrix", "matrix_to_euler"])
def test_unscreened_batch_is_the_same_kernel_without_its_screen(name, rng):
    """``render_batch(kernel, screen=False)`` (what the benchmark's validation share divides by)
    prints the kernel's lines without a rule: the same outputs bit for bit, and no return count."""
    from rotations import generated
    from rotations.codegen.emit import render_batch

    module, kernel = codegen.find(name)
    screened, plain = render_batch(kernel), render_batch(kernel, screen=False)
    assert "bad +=" in screened and "return bad" in screened
    assert "bad" not in plain and "atol" not in plain and "rotation_residual" not in plain
    mod = getattr(generated, module)
    namespace = dict(vars(mod), **_compiled("")) | {"rotation_residual_scalar_jit": generated.so3.rotation_residual_scalar_jit}
    exec(plain, namespace)
    sig = mod.SIGNATURES[name]
    n = 700
    ins = [_spoiled(a, rng, n, bad=0) for a in sig.inputs]
    outs = [np.empty((n, math.prod(s)) if s else (n,)) for _, s in sig.outputs]
    twins = [np.empty_like(o) for o in outs]
    assert getattr(mod, name)(*ins, *outs) == 0
    assert namespace[name](*ins, *twins) is None
    for a, b in zip(outs, twins):
        np.testing.assert_array_equal(a, b)



def test_crossing_values_share_one_array_per_type():
    """A phased kernel hands values from one loop to the next through the rows of one scratch array
    per type (``emit.CROSSING``), never an array each: with separate arrays the compiler must check
    every pair for overlap before it vectorises a loop, and past about 16 arrays in a loop it runs
    the loop one row at a time (angle_between, 52 values: 60 -> 32 ns a row)."""
    import re

    from rotations.codegen import emit

    phased = 0
    for factories in codegen.modules().values():
        for factory in factories:
            kernel = factory()
            text = emit.render_batch(kernel)
            allocated = re.findall(r"^    (\w+) = np\.empty\(", text, re.M)
            columns = {f"{a.name}_b" for a in kernel.inputs if a.shape} | {f"{name}_b" for name, shape, _ in kernel.outputs if shape}
            extra = set(allocated) - columns - set(emit.CROSSING.values()) - {"redo_b"}
            assert not extra, f"{kernel.name}: scratch arrays {sorted(extra)} outside the columns and emit.CROSSING"
            assert len(allocated) == len(set(allocated)), kernel.name
            phased += "for lo in range(0, rows, BLOCK):" in text
            for name in emit.CROSSING.values():  # every row declared is a value some loop writes
                rows = {int(k) for k in re.findall(rf"^ +{name}\[(\d+), j\] = ", text, re.M)}
                declared = re.search(rf"^    {name} = np\.empty\(\((\d+),", text, re.M)
                assert rows == (set(range(int(declared.group(1)))) if declared else set()), (kernel.name, name)
    assert phased > 50


@pytest.mark.parametrize("name", ["i", "blk", "bad", "redo_b", *sorted(codegen.emit.CROSSING.values())])
def test_a_kernel_symbol_may_not_shadow_what_the_batch_function_binds(name):
    """A kernel whose step is named like one of the batch function's own variables (its loop
    indices, its count, its scratch arrays: emit.CROSSING's among them) is refused when printed,
    not printed into a function that silently overwrites its own state."""
    import sympy as sp

    from rotations.codegen.emit import render_batch
    from rotations.derivations.kernel import Kernel, Let

    x, t = sp.Symbol("x"), sp.Symbol(name)
    kernel = Kernel(name="shadowing", summary="test kernel", inputs=(("x", (), (x,)),), steps=(Let(t, 2 * x),), outputs=(("y", (), (t + 1,)),))
    with pytest.raises(ValueError, match="shadow"):
        render_batch(kernel)


def _summed():
    return [(module, factory()) for module, factories in codegen.modules().items() for factory in factories if factory().summed]


def _printed_sums() -> list[tuple[str, str]]:
    """(generated module, kernel name) of every kernel printed with a summed path, read from the
    generated modules: collecting this file in each worker must not derive every kernel (a quarter
    of a minute)."""
    from rotations import generated

    return [(m.__name__.rsplit(".", 1)[1], name) for m in generated.MODULES for name in m.SIGNATURES if hasattr(m, f"{name}_sums")]


@pytest.mark.parametrize("module, name", _printed_sums(), ids=lambda x: x)
def test_summed_path_adds_the_batch_paths_terms_in_row_order_block_by_block(module, name, rng):
    """``<name>_sums`` (emit.render_sums) is the sum of the batch path's terms: column ``blk`` of its
    output equals, bit for bit, the terms of rows ``blk * SUM_BLOCK`` up to the next block's first
    added one after another in row order; a last block of fewer rows and an empty input included."""
    from rotations import generated
    from rotations.codegen.emit import SUM_BLOCK

    mod = getattr(generated, module)
    sig = mod.SIGNATURES[name]
    (_, shape), = sig.outputs
    k = math.prod(shape)
    for n in (0, 1, SUM_BLOCK, 3 * SUM_BLOCK + 17):
        ins = [_spoiled(a, rng, max(n, 1), bad=0)[:n] for a in sig.inputs]
        terms = np.empty((n, k))
        assert getattr(mod, name)(*ins, terms if shape else terms[:, 0]) == 0
        partial = np.full((k, -(-n // SUM_BLOCK)), np.nan)
        getattr(mod, f"{name}_sums")(*ins, partial)
        expect = np.zeros_like(partial)
        for blk in range(partial.shape[1]):
            for c in range(k):
                total = 0.0
                for t in terms[blk * SUM_BLOCK : (blk + 1) * SUM_BLOCK, c].tolist():
                    total += t
                expect[c, blk] = total
        np.testing.assert_array_equal(partial, expect)


def test_summed_kernels_are_the_sums_the_rotation_object_takes():
    """The Rotation object's sums over rows (mean, align_vectors' profile matrix and residual) run
    summed paths; no other kernel is marked summed, and those marked are the ones printed with one."""
    summed = sorted((m, k.name) for m, k in _summed())
    assert [name for _, name in summed] == ["align_residual", "attitude_profile", "quat_mean_matrix", "quat_mean_matrix_unweighted"]
    assert summed == sorted(_printed_sums())


def test_only_a_summed_kernel_has_a_summed_path_and_its_sums_are_not_shadowed():
    import sympy as sp

    from rotations.codegen.emit import render_kernel, render_sums
    from rotations.derivations.kernel import Kernel, Let

    x, t = sp.Symbol("x"), sp.Symbol("y_0")
    plain = Kernel(name="plain", summary="test kernel", inputs=(("xs", (), (x,)),), steps=(), outputs=(("y", (), (x + 1,)),))
    with pytest.raises(ValueError, match="summed"):
        render_sums(plain)
    assert "def plain_sums(" not in render_kernel(plain)
    summed = Kernel(name="summed", summary="test kernel", inputs=(("xs", (), (x,)),), steps=(), outputs=(("y", (), (x + 1,)),), summed=True)
    assert "def summed_sums(xs, y):" in render_kernel(summed)
    shadowing = Kernel(name="shadow", summary="test kernel", inputs=(("xs", (), (x,)),), steps=(Let(t, 2 * x),), outputs=(("y", (), (t + 1,)),), summed=True)
    with pytest.raises(ValueError, match="shadow"):
        render_sums(shadowing)
