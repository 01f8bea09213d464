"""swingarm for Python: swing angles (Eq. 6), their gradients (Eq. 8) and Hessians for
batches of configurations, and the failure analyses of the swingarm command line, from
the same Rust code — numpy in, numpy out.

    >>> import numpy as np, swingarm
    >>> arm = swingarm.arms.K1207i                     # the bundled arm, generated code
    >>> s = arm.swing(np.zeros((4, 7)), gradient=True)
    >>> s.theta.shape, s.gradient.shape
    ((4, 7), (4, 7, 7))

``swingarm.load(path)`` reads any description the command line reads (on the numeric
reference). The analyses (``ranges``, ``table``, ``plan``, ``trace``, ``settle``,
``release``, ``workspace``, ``formulas``, ``scenario``) return what the command line's
``--json`` prints, as dicts and lists, with every array of numbers a numpy array.
"""

from enum import IntEnum

from . import _errors
from ._errors import *  # noqa: F401,F403 (the exception classes)
from ._native import BUNDLED, SCENARIOS, Arm, Swings, bundled, load, run_scenario


class State(IntEnum):
    """The case of a swing angle, as ``Swings.state`` codes it."""

    REGULAR = 0
    """Eq. 6 holds and the derivatives are defined."""
    AXIS_ALIGNED = 1
    """Eq. 7: ``s*`` or ``g`` is parallel to the joint axis; ``θ̂ = 0``, no gradient."""
    INVERTED = 2
    """``θ̂ = π``: the links beyond balance above the joint; no gradient."""
    INVALID = 3
    """The configuration is not finite; every array holds 0 for it."""


from . import arms  # noqa: E402 (after the names it uses)

__all__ = [
    "Arm",
    "Swings",
    "State",
    "load",
    "bundled",
    "run_scenario",
    "arms",
    "BUNDLED",
    "SCENARIOS",
    *_errors.__all__,
]
