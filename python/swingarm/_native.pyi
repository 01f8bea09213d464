"""Type stubs of ``swingarm._native``, the compiled part of swingarm.

Joints are numbered from 1 wherever a number names one (``failed``, ``joint``), as in the
paper and the command line; array axes are indexed from 0 as numpy does. Angles are
radians; an angle argument may also be a string in the command line's angle syntax
(``"3pi/4"``, ``"-120deg"``). Every analysis returns what the command line's ``--json``
prints: dicts in its key order, lists, numbers, strings and ``None``, where every array of
numbers (or non-empty array of equal-length arrays of numbers) is a float64 numpy array
of that shape and an empty array is an empty list. Errors raise the classes of
``swingarm._errors`` with the command line's messages (which name its flags:
``--failed``, ``--start``).
"""

from os import PathLike
from typing import Any, Literal, Sequence, Union

import numpy as np
import numpy.typing as npt

Angle = Union[float, str]
"""A joint value: radians, or a string in the angle syntax (``"pi/2"``, ``"90deg"``)."""
Angles = Union[Sequence[Angle], npt.ArrayLike]
Point = Sequence[float]
Report = dict[str, Any]

BUNDLED: list[str]
"""The names of the bundled arms: ``swingarm.arms.<name>``."""
SCENARIOS: list[str]
"""The names of the bundled controller scenarios."""

class Swings:
    """Swing angles of a batch of ``N`` configurations of an ``n``-joint arm.

    Entries that are undefined (a gradient where the state is not regular, anything of
    an invalid configuration) are 0, never NaN; ``state`` says which they are.
    """

    @property
    def theta(self) -> npt.NDArray[np.float64]:
        """``θ̂`` (Eq. 6), shape ``(N, n)``: ``theta[r, i]`` is joint ``i + 1``'s."""
    @property
    def gradient(self) -> npt.NDArray[np.float64] | None:
        """``∇θ̂`` (Eq. 8), shape ``(N, n, n)``: ``gradient[r, i, j] = ∂θ̂_{i+1}/∂q_{j+1}``;
        ``None`` unless asked for (``gradient=True`` or ``hessian=True``)."""
    @property
    def hessian(self) -> npt.NDArray[np.float64] | None:
        """``H(θ̂)``, shape ``(N, n, n, n)``: ``hessian[r, i, j, k] =
        ∂²θ̂_{i+1}/∂q_{j+1}∂q_{k+1}``; ``None`` unless ``hessian=True``."""
    @property
    def state(self) -> npt.NDArray[np.uint8]:
        """Each angle's case, shape ``(N, n)``: codes of ``swingarm.State`` (0 regular,
        1 axis-aligned by Eq. 7, 2 inverted, 3 invalid configuration)."""
    @property
    def conditioning(self) -> npt.NDArray[np.float64] | None:
        """``|(u_i1, u_i2)| / (‖s*_{i−1}‖ ‖g‖)``, shape ``(N, n)``: the product of the
        sines of the angles ``s*_{i−1}`` and ``g`` make with the joint's axis — 1 at best,
        0 at Eq. 7, where the gradient (which grows as its inverse) is undefined; ``None``
        unless ``conditioning=True``."""

class Arm:
    """A robot arm: batches of swing angles on its generated code (a bundled arm) or the
    numeric reference's batch evaluator (a description read by ``load``), and the command line's analyses
    on the numeric reference."""

    @property
    def name(self) -> str:
        """The arm's name, as its description gives it."""
    @property
    def dof(self) -> int:
        """Its number of joints."""
    @property
    def generated(self) -> bool:
        """Whether ``swing`` runs on generated code (a bundled arm)."""
    def swing(
        self,
        q: npt.ArrayLike,
        *,
        gradient: bool = False,
        hessian: bool = False,
        conditioning: bool = False,
    ) -> Swings:
        """Every joint's swing angle at each row of ``q``.

        ``q`` is any array-like of real numbers of shape ``(n,)`` (one configuration,
        answered as ``N = 1``) or ``(N, n)``, in radians; it is converted to contiguous
        float64 (a copy when it is another dtype or strided). Complex, boolean, string
        or object arrays and wrong shapes raise ``ArgumentError``. ``hessian=True``
        gives the gradients too. The batch runs outside the GIL.
        """
    def evaluate(self, q: Angles) -> Report:
        """``swingarm eval --json``: swing angles, gradients, Hessians and the hand pose
        at one configuration, on the numeric reference."""
    def ranges(self, param: str | None = None) -> Report:
        """``swingarm ranges --json``: ``{"robot", "joints": [{"joint", "limits",
        "full_range", "postfailure", "witnesses", "degenerate"}, …]}`` — every joint's
        post-failure range ``K_i`` (Sec. 5.1, Table 5). With ``param``
        (``"payload_mass=0..5:0.5"``), ``ranges --param``: ``{"robot", "parameter",
        "unit", "values": [{"value", "joints"}, …]}``, every ``K_i`` at each value of
        that inertial parameter."""
    def design(
        self,
        joint: int,
        param: str | None = None,
        *,
        width: float | None = None,
        stiffness: float | None = None,
    ) -> Report:
        """``swingarm design --json``: the smallest change of inertial parameter
        ``param`` (``"link7_com.x"``, ``"payload_com.y"``, …; default the last link's
        centre of mass along x) that makes joint ``joint``'s ``K_i`` non-empty, or
        ``width`` rad wide (Sec. 6.2.3), with a joint ``stiffness`` (N·m/rad) if given."""
    def table(self, robot_name: str | None = None) -> Report:
        """``swingarm table``: ``{"robot", "joints": [{"joint", "filled", "bins"}, …],
        "text"}`` — the table of Sec. 5.2 as its file's text, and its coverage in 1°
        bins."""
    def lookup(self, table: str, joint: int, value: Angle) -> Report:
        """``swingarm lookup --json``: ``{"joint", "value", "q"}`` from the table text
        ``table`` (what ``table()["text"]`` gives, or a table file's contents)."""
    def plan(
        self,
        failed: int,
        start: Angles,
        target: Point,
        *,
        weights: Sequence[float] | None = None,
        lock: Angle | None = None,
        lock_range: Sequence[Angle] | None = None,
    ) -> Report:
        """``swingarm plan --json``: ``{"failed", "lock_value", "steps": [{"mode",
        "brake_after", "path"}, …], "final_q", "final_hand", "hand_error"}`` — reach
        ``target`` (x, y or x, y, z in m) after joint ``failed`` fails locked at ``start``
        by switching its brake (Sec. 4)."""
    def trace(
        self,
        failed: int,
        mode: Literal["free", "locked"],
        start: Angles,
        to: Point,
        *,
        duration: float = 8.0,
        steps: int = 200,
        dynamics: bool = False,
        durations: Sequence[float] | None = None,
    ) -> Report:
        """``swingarm trace --json``: ``{"robot", "failed", "mode", "samples": [{"t",
        "q", "hand", "swing_angle"}, …], "max_path_error", "max_swing_angle", "duration",
        "dynamics"}`` — the hand along the line from the hand at ``start`` to ``to``."""
    def settle(
        self,
        joint: int,
        q: Angles,
        *,
        motor_inertia: float = 0.0,
        motor_friction: float = 0.0,
    ) -> Report:
        """``swingarm settle --json``: ``{"joint", "zeta", "omega_n", "tau_c", "m_ii",
        "stiffness"}`` (Eqs. 13–15)."""
    def release(
        self,
        joint: int,
        q: Angles,
        *,
        offset_deg: float = 25.0,
        duration: float = 10.0,
        motor_inertia: float = 0.0,
        motor_friction: float = 0.0,
    ) -> Report:
        """``swingarm release --json``: the release experiment of Fig. 3 (settling
        figures, the equilibrium, and the predicted, linear and nonlinear periods)."""
    def workspace(self, *, voxel: float | None = None, convergence: bool = False) -> Report:
        """``swingarm workspace --json``: areas of a planar arm's guaranteed workspaces
        (Fig. 4: ``{"robot", "free_swinging": {"any", "per_joint"}, "locking",
        "switching"}``), or with ``voxel`` (m; always for a spatial arm) volumes on the
        voxel lattice."""
    def formulas(self, joint: int | None = None, *, latex: bool = False) -> str:
        """``swingarm formulas``: each joint's swing angle and gradient as formulas
        (Eqs. 6 and 8), text or LaTeX."""
    def scenario(self, name: str) -> Report:
        """``swingarm scenario NAME --json``: a bundled scenario of this arm (see
        ``SCENARIOS``), run on its generated code."""

def load(
    path: str | PathLike[str],
    base: str | None = None,
    tip: str | None = None,
    snap: float | None = None,
) -> Arm:
    """Reads a description as the command line does (a D-H TOML, a TOML pointer to a
    URDF, or a URDF), its chain from link ``base`` to link ``tip``, angles and axes within
    ``snap`` rad of a quarter turn or an axis read as exact; warnings are
    ``swingarm.DescriptionWarning``s. Its batches run on the numeric reference's batch
    evaluator (several configurations in vector lanes): ``evaluate`` is ``eval`` exactly,
    batches agree with it to rounding."""

def bundled(name: str) -> Arm:
    """The bundled arm ``name`` (one of ``BUNDLED``), on its generated code."""

def run_scenario(name: str) -> Report:
    """``swingarm scenario NAME --json`` for the bundled scenario ``name``."""
