"""One walk over ``rotations.__all__``: every public name is registered everywhere a user meets it.

A public name needs a reference entry (``book/a3_api_reference.md``), a derivation (a generated kernel
that its runner is built from, or a stated composite), an accuracy search family with confirmed worst
cases in ``tests/data/worst_cases.json`` (or a stated reason), and a benchmark row (or a stated reason in
``bench.NOT_BENCHED``).  The test names every gap at once, so that adding a public name without its
registrations fails here, not in a reader's hands.
"""
from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import rotations as rot
from rotations import accuracy, conventions, generated

#: Every generated kernel (a runner of the same name is built from its signature on first call).
KERNELS = {name for mod in generated.MODULES for name in mod.SIGNATURES}
ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
import bench  # noqa: E402

#: Public names that are not one kernel's runner, and what they are built from instead (euler_to_matrix and
#: matrix_to_euler are the default sequence's kernels and dispatch the other 23 as these two do).
COMPOSITES = {
    "ATOL": "a constant",
    "vee": "a check, then a NumPy gather",
    "euler_to_quat": "the 24 sequences' kernels (rotations.conventions)",
    "quat_to_euler": "the 24 sequences' kernels (rotations.conventions)",
    "is_rotation": "the rotation_residual kernel",
    "Rotation": "the object over the kernels",
    "Slerp": "the object over the kernels",
    "RigidTransform": "the object over Rotation's kernels and the SO(3) Jacobians (rotations.rigid)",
    "nearest_rotation": "NumPy's SVD and the quaternion kernels",
    "se3_vee": "a check, then a NumPy gather",
    "se3_log": "the se3_log_rt kernel on T's rotation block and translation, after the bottom-row check",
    "se3_adjoint": "the se3_adjoint_rt kernel on T's rotation block and translation, after the bottom-row check",
}
#: Public names without an accuracy family, and why (test_accuracy measures the rest).
NOT_SEARCHED = {
    "ATOL": "a constant",
    "vee": "exact (a gather)",
    "is_rotation": "a predicate (tested on its boundary in test_api)",
    "Rotation": "its operations are families of their own (accuracy.rotation_families)",
    "nearest_rotation": "NumPy's SVD (checked against mpmath's in test_rotation)",
    "RigidTransform": "its rotation is Rotation's (searched); exp/log are exp_map/log and the SO(3) Jacobians, each searched; "
    "no SE(3) family yet (tests/test_rigid.py checks it against scipy and mpmath's expm)",
    "se3_vee": "exact (a gather)",
}


def _reference_entries() -> set[str]:
    text = (ROOT / "book" / "a3_api_reference.md").read_text()
    return set(re.findall(r"^\.\. auto(?:function|class|data):: rotations\.(\w+)\s*$", text, re.M))


def test_every_public_name_is_registered_everywhere():
    documented = _reference_entries()
    families = {f.function for f in accuracy.families()}
    worst = {c["function"] for c in json.loads(Path(accuracy.WORST_CASES).read_text())["cases"]}
    benched = {name.split("[")[0] for name in bench.CASES}
    gaps = []
    for name in rot.__all__:
        if name not in documented:
            gaps.append(f"{name}: no entry in book/a3_api_reference.md")
        if name not in KERNELS and name not in COMPOSITES:
            gaps.append(f"{name}: no generated kernel of that name and not a stated composite")
        if name not in NOT_SEARCHED:
            if name not in families:
                gaps.append(f"{name}: no accuracy.families() search family")
            elif name not in worst:
                gaps.append(f"{name}: no confirmed worst case in tests/data/worst_cases.json (accuracy --record)")
        if name not in benched and name not in bench.NOT_BENCHED:
            gaps.append(f"{name}: no bench.CASES row and no reason in bench.NOT_BENCHED")
    assert not gaps, "\n".join(gaps)


def test_the_exemptions_are_not_stale():
    """A reason for a missing registration must name a public name that still lacks it."""
    public = set(rot.__all__)
    assert set(COMPOSITES) <= public and set(NOT_SEARCHED) <= public and set(bench.NOT_BENCHED) <= public
    assert not set(bench.NOT_BENCHED) & {name.split("[")[0] for name in bench.CASES}
    assert not set(COMPOSITES) & KERNELS
    assert not set(NOT_SEARCHED) & {f.function for f in accuracy.families()}


def test_every_euler_sequence_has_its_kernels():
    """The conventions table and the generated kernels agree: every sequence's four kernels exist."""
    for seq in conventions.SEQUENCES:
        ext = conventions.to_extrinsic(seq)
        for base in ("euler_to_matrix", "euler_to_quat"):
            assert conventions.kernel_name(base, ext) in KERNELS, (base, seq)
        for base in ("matrix_to_euler", "quat_to_euler"):
            assert conventions.extraction_kernel(base, seq) in KERNELS, (base, seq)
