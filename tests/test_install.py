"""The package as users install it: read-only, without a writable cache, and as a wheel in a fresh venv.

Each test runs the package in a child process, from a directory outside this checkout, with an
environment stripped of this checkout's paths, so nothing here (editable install, __pycache__,
the numba cache beside the sources) can make it pass.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# Run in the child: import, one batch call (compiles or loads exp_map), report where the cache went.
PROBE = textwrap.dedent(
    """
    import json, sys, warnings
    import numpy as np
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        import rotations
        from rotations import _jit
        from rotations.generated import so3
        R = rotations.exp_map(np.array([[0.0, 0.0, np.pi / 2]] * 3))
    stats = so3.exp_map.stats
    print(json.dumps({
        "file": rotations.__file__,
        "cache": _jit.cache_location,
        "prebuilt": _jit.prebuilt_loaded,
        "warnings": [f"{w.category.__name__}: {w.message}" for w in caught],
        "hits": sum(stats.cache_hits.values()),
        "misses": sum(stats.cache_misses.values()),
        "R": R[0].round(12).tolist(),
    }))
    """
)
QUARTER_TURN_Z = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]


def _clean_env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "PYTHON", "XDG_"))}
    env.update(extra)
    return env


def _copy_package(dest: Path) -> Path:
    shutil.copytree(ROOT / "rotations", dest / "rotations", ignore=shutil.ignore_patterns("__pycache__"))
    return dest


def _run_read_only(read_only: list[Path], cwd: Path, env: dict[str, str]) -> dict:
    """Run PROBE with the directories ``read_only`` not writable, even for root: private read-only bind
    mounts in a mount namespace of its own (``unshare -r`` maps an unprivileged user to root for that)."""
    if shutil.which("unshare") is None:
        pytest.skip("needs unshare (util-linux) to make directories read-only for the child")
    script = 'for d in "$@"; do mount --bind "$d" "$d" && mount -o remount,ro,bind "$d" "$d" || exit 97; done; exec "$PY" -c "$PROBE"'
    userns = [] if os.geteuid() == 0 else ["-r"]
    cmd = ["unshare", *userns, "-m", "--propagation", "private", "sh", "-c", script, "sh", *map(str, read_only)]
    proc = subprocess.run(cmd, cwd=cwd, env={**env, "PY": sys.executable, "PROBE": PROBE}, capture_output=True, text=True, timeout=600)
    if proc.returncode == 97 or (proc.returncode != 0 and "unshare failed" in proc.stderr):
        pytest.skip(f"cannot create read-only bind mounts here: {proc.stderr.strip()}")
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_read_only_install_with_unwritable_home_caches_in_a_private_temp_dir(tmp_path):
    site = _copy_package(tmp_path / "site")
    home, tmp, work = (tmp_path / d for d in ("home", "tmp", "work"))
    for d in (home, tmp, work):
        d.mkdir()
    env = _clean_env(HOME=str(home), TMPDIR=str(tmp), PYTHONPATH=str(site))
    first = _run_read_only([site, home], work, env)
    assert first["file"] == str(site / "rotations" / "__init__.py")
    assert first["R"] == QUARTER_TURN_Z
    assert first["warnings"] == []
    assert first["cache"] is not None and Path(first["cache"]).parent == tmp
    assert first["misses"] >= 1  # compiled here, and written to the private cache
    second = _run_read_only([site, home], work, env)
    assert second["cache"] == first["cache"] and second["hits"] >= 1 and second["misses"] == 0
    assert not (site / "rotations" / "generated" / "__pycache__").exists()


def test_read_only_install_with_no_writable_cache_anywhere_imports_with_one_warning(tmp_path):
    site = _copy_package(tmp_path / "site")
    home, tmp, work = (tmp_path / d for d in ("home", "tmp", "work"))
    for d in (home, tmp, work):
        d.mkdir()
    env = _clean_env(HOME=str(home), TMPDIR=str(tmp), PYTHONPATH=str(site))
    # tempfile falls back from an unwritable TMPDIR to /tmp, /var/tmp and the working directory: close them all
    out = _run_read_only([site, home, tmp, work, *{Path(p) for p in ("/tmp", "/var/tmp") if Path(p).is_dir()}], work, env)
    assert out["file"] == str(site / "rotations" / "__init__.py")
    assert out["R"] == QUARTER_TURN_Z
    assert out["cache"] is None
    assert len(out["warnings"]) == 1 and out["warnings"][0].startswith("RuntimeWarning: rotations: no writable directory")


def test_read_only_install_loads_the_cache_built_at_install_time(tmp_path):
    """``python -m rotations.precompile`` run while the install is writable; then, with the install,
    the home, the temporary directories and the working directory all read-only, the kernel it built is
    loaded from the install's __pycache__ (a hit, no compilation) and nothing is written there."""
    site = _copy_package(tmp_path / "site")
    home, tmp, work = (tmp_path / d for d in ("home", "tmp", "work"))
    for d in (home, tmp, work):
        d.mkdir()
    env = _clean_env(HOME=str(home), TMPDIR=str(tmp), PYTHONPATH=str(site))
    # exp_map alone keeps this test short; the full run (every kernel, the object's loops) is the same calls
    built = subprocess.run([sys.executable, "-m", "rotations.precompile", "--only", "exp_map"], cwd=work, env=env,
                           capture_output=True, text=True, timeout=600)
    assert built.returncode == 0, built.stderr
    cache = site / "rotations" / "generated" / "__pycache__"
    before = sorted(p.name for p in cache.iterdir())
    assert any(name.startswith("so3.exp_map-") and name.endswith(".nbi") for name in before)
    out = _run_read_only([site, home, tmp, work, *{Path(p) for p in ("/tmp", "/var/tmp") if Path(p).is_dir()}], work, env)
    assert out["file"] == str(site / "rotations" / "__init__.py")
    assert out["R"] == QUARTER_TURN_Z
    assert out["hits"] >= 1 and out["misses"] == 0  # loaded, not compiled
    assert out["prebuilt"] >= 3  # exp_map's batch, scalar and single functions at least
    assert sorted(p.name for p in cache.iterdir()) == before
    # the functions it did not build have no cache anywhere here: said once, as without a prebuilt cache
    assert len(out["warnings"]) == 1 and out["warnings"][0].startswith("RuntimeWarning: rotations: no writable directory")


@pytest.mark.slow
def test_wheel_in_a_fresh_venv_compiles_once_and_reuses_its_cache(tmp_path):
    """``pip install .`` (not editable) into a new venv, used from another directory: the first process
    compiles into site-packages' __pycache__, a second process loads from it."""
    src = _copy_package(tmp_path / "src")
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    env = _clean_env(PIP_DISABLE_PIP_VERSION_CHECK="1")
    wheels = tmp_path / "wheels"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(wheels), str(src)],
                   check=True, env=env, timeout=600)
    (wheel,) = wheels.glob("rotations-*.whl")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, env=env, timeout=600)
    py = venv / "bin" / "python"
    subprocess.run([str(py), "-m", "pip", "install", "-q", str(wheel)], check=True, env=env, timeout=1200)
    work = tmp_path / "elsewhere"
    work.mkdir()
    runs = []
    for _ in range(2):
        proc = subprocess.run([str(py), "-c", PROBE], cwd=work, env=env, capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr
        runs.append(json.loads(proc.stdout.strip().splitlines()[-1]))
    first, second = runs
    site_packages = Path(first["file"]).parent.parent
    assert site_packages.is_relative_to(venv) and first["R"] == QUARTER_TURN_Z and first["warnings"] == []
    assert first["cache"] == "numba" and first["misses"] >= 1
    assert (site_packages / "rotations" / "generated" / "__pycache__").is_dir()
    assert second["hits"] >= 1 and second["misses"] == 0
    # the derivations and the generator ship too: a user can regenerate and check from the wheel
    check = subprocess.run([str(py), "-m", "rotations.codegen", "--check"], cwd=work, env=env, capture_output=True, text=True, timeout=600)
    assert check.returncode == 0, check.stdout + check.stderr
