"""What the search needs for one public function: :class:`Family`."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any


# -- the families: one per public function and quantity ---------------------------------------
@dataclass
class Family:
    """What the search needs for one public function.

    ``sample(rng, n)`` -> dict of float64 parameter arrays (what the refinement perturbs);
    ``build(params)`` -> (args, ctx): the float64 arguments (rows) and whatever the references need;
    ``quantities``: {name: (ld_err(ctx, outs), mp_err(args_row, params_row, outs_row))}, ``outs`` the
    tuple of outputs (batch arrays / one row); ``scipy(args)`` -> outputs shaped like ours, or None;
    ``exact_inputs(params_row)`` -> the float64 arguments rebuilt from 50-digit values (inverse
    functions: the correctly rounded exact rotation), or None when ``build``'s are already exact.
    """

    function: str
    fn: object
    sample: object
    build: object
    quantities: dict[str, Any]
    scipy: object = None
    exact_inputs: object = None
    #: the domain, in words (docs and chapter 9)
    domain: str = ""
    #: ``project(params) -> params``: brings the refinement's perturbed rows back into the domain
    project: object = None


def _rotvec_family_build(params: dict[str, Any]) -> tuple[tuple[Any, ...], dict[str, Any]]:
    w = params["w"]
    return (w,), {"w": w}


def _scipy() -> Any:
    from scipy.spatial.transform import Rotation  # a reference only; never imported by the package

    return Rotation


def _quiet(f: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """scipy warns at gimbal lock; the warning is not an error here."""

    def run(args: Any) -> Any:
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return f(args)

    return run
