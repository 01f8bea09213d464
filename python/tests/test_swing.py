"""Batches of swing angles: shapes, dtypes and states; the same numbers as the command
line's `eval --json`; conversion of arrays of other dtypes and layouts; errors."""

import math
import warnings

import numpy as np
import pytest
from conftest import ROBOTS, q_text


def configurations(dof, count, seed=7):
    rng = np.random.default_rng(seed)
    return rng.uniform(-math.pi, math.pi, size=(count, dof))


def test_bundled_arms_are_generated_and_named(swingarm):
    assert swingarm.BUNDLED == ["Planar3R", "K1207i", "Panda", "UR5", "XArm7"]
    for arm, dof in zip(swingarm.arms.ALL, [3, 7, 7, 6, 7]):
        assert arm.generated and arm.dof == dof
        assert repr(arm) == f"swingarm.arms.{arm.name}"
    assert not swingarm.load(ROBOTS / "k1207i.toml").generated


@pytest.mark.parametrize("order", ["value", "gradient", "hessian"])
def test_shapes_and_dtypes(swingarm, order):
    arm = swingarm.arms.K1207i
    q = configurations(7, 5)
    s = arm.swing(q, gradient=order == "gradient", hessian=order == "hessian", conditioning=True)
    assert s.theta.shape == (5, 7) and s.theta.dtype == np.float64
    assert s.state.shape == (5, 7) and s.state.dtype == np.uint8
    assert s.conditioning.shape == (5, 7)
    if order == "value":
        assert s.gradient is None and s.hessian is None
    else:
        assert s.gradient.shape == (5, 7, 7) and s.gradient.dtype == np.float64
    if order == "hessian":
        assert s.hessian.shape == (5, 7, 7, 7)
        np.testing.assert_array_equal(s.hessian, np.swapaxes(s.hessian, 2, 3))
    else:
        assert s.hessian is None
    assert arm.swing(q).conditioning is None
    one = arm.swing(q[0], gradient=True)
    assert one.theta.shape == (1, 7) and one.gradient.shape == (1, 7, 7)
    empty = arm.swing(np.zeros((0, 7)), hessian=True)
    assert empty.theta.shape == (0, 7) and empty.hessian.shape == (0, 7, 7, 7)


def test_states_and_the_paper(swingarm):
    arm = swingarm.arms.K1207i
    s = arm.swing(configurations(7, 50), gradient=True, conditioning=True)
    # Joint 7's swing angle is identically zero (its centre of mass on its axis, Eq. 7).
    assert (s.state[:, 6] == swingarm.State.AXIS_ALIGNED).all()
    assert (s.theta[:, 6] == 0).all() and (s.gradient[:, 6] == 0).all()
    assert (s.conditioning[:, 6] == 0).all()
    regular = s.state[:, :6] == swingarm.State.REGULAR
    assert regular.all()
    # Sec. 3.2: ∂θ̂_i/∂q_i = −1 wherever the angle is regular.
    for i in range(6):
        np.testing.assert_array_equal(s.gradient[:, i, i], -1.0)
    assert ((s.conditioning[:, :6] > 0) & (s.conditioning[:, :6] <= 1 + 1e-12)).all()
    bad = arm.swing([[math.nan] * 7, [math.inf] + [0.0] * 6], gradient=True)
    assert (bad.state == swingarm.State.INVALID).all()
    assert (bad.theta == 0).all() and (bad.gradient == 0).all()


def joints_of(report):
    theta = [j["swing_angle"] for j in report["joints"]]
    gradient = [j["gradient"] or [0.0] * report["dof"] for j in report["joints"]]
    hessian = [j["hessian"] or [[0.0] * report["dof"]] * report["dof"] for j in report["joints"]]
    return np.array(theta), np.array(gradient), np.array(hessian)


@pytest.mark.parametrize("robot", ["k1207i.toml", "planar3r.toml", "ur5.toml"])
def test_batch_equals_eval_json(swingarm, cli, robot):
    """`evaluate` is `eval --json`, exactly. A batch of a loaded arm runs the reference's
    batch evaluator (vector lanes, the same formulas in another order) and the bundled arm
    of the same description its generated code: both agree with `eval` to rounding."""
    with warnings.catch_warnings():
        # The UR5's note on its snapped angles: test_warnings_are_python_warnings.
        warnings.simplefilter("ignore", swingarm.DescriptionWarning)
        loaded = swingarm.load(ROBOTS / robot)
    bundled = swingarm.bundled(loaded.name)
    q = configurations(loaded.dof, 6)
    batches = [loaded.swing(q, hessian=True), bundled.swing(q, hessian=True)]
    for r, row in enumerate(q):
        report = cli("eval", ROBOTS / robot, "--q", q_text(row))
        theta, gradient, hessian = joints_of(report)
        for batch in batches:
            np.testing.assert_allclose(batch.theta[r], theta, rtol=0, atol=1e-10)
            np.testing.assert_allclose(batch.gradient[r], gradient, rtol=0, atol=1e-9)
            np.testing.assert_allclose(batch.hessian[r], hessian, rtol=0, atol=1e-8)
            regular = [j["gradient"] is not None for j in report["joints"]]
            assert (batch.state[r] == swingarm.State.REGULAR).tolist() == regular
        evaluated = loaded.evaluate(list(row))
        assert evaluated["q"].tolist() == report["q"]
        assert [j["swing_angle"] for j in evaluated["joints"]] == list(theta)


def test_other_dtypes_and_layouts_are_converted(swingarm):
    arm = swingarm.arms.K1207i
    q = configurations(7, 8)
    expected = arm.swing(q, gradient=True)
    fortran = np.asfortranarray(q)
    strided = np.zeros((8, 14))
    strided[:, ::2] = q
    big_endian = q.astype(">f8")
    for variant in [fortran, strided[:, ::2], big_endian, q.tolist(), [tuple(r) for r in q]]:
        got = arm.swing(variant, gradient=True)
        np.testing.assert_array_equal(got.theta, expected.theta)
        np.testing.assert_array_equal(got.gradient, expected.gradient)
    reversed_rows = arm.swing(q[::-1], gradient=True)
    np.testing.assert_array_equal(reversed_rows.theta, expected.theta[::-1])
    as_float32 = arm.swing(q.astype(np.float32))  # the same order on both sides: values_into and gradients_into may differ in the last bit
    np.testing.assert_array_equal(as_float32.theta, arm.swing(q.astype(np.float32).astype(np.float64)).theta)
    integers = arm.swing(np.zeros((2, 7), dtype=np.int32))
    np.testing.assert_array_equal(integers.theta, arm.swing(np.zeros((2, 7))).theta)


@pytest.mark.parametrize(
    "q, message",
    [
        (np.zeros(6), "q has shape (6,) but K1207i has 7 joints: give an array of shape (7,) or (N, 7)"),
        (np.zeros((3, 8)), "q has shape (3, 8) but K1207i has 7 joints"),
        (np.zeros((2, 3, 7)), "q has shape (2, 3, 7)"),
        (0.5, "q has shape () but K1207i has 7 joints"),
        (np.zeros(7, dtype=complex), "q has dtype complex128; give real joint values"),
        (np.zeros(7, dtype=bool), "q has dtype bool"),
        (["a"] * 7, "q has dtype <U1"),
        ([[0.0] * 7, [0.0] * 6], "q cannot be read as an array of joint values"),
    ],
)
def test_bad_arrays_are_refused_with_a_message(swingarm, q, message):
    with pytest.raises(swingarm.ArgumentError) as raised:
        swingarm.arms.K1207i.swing(q)
    assert message in str(raised.value)
    assert isinstance(raised.value, ValueError)


def test_batches_release_the_gil(swingarm):
    """Two threads each evaluating a large batch finish, and give what one thread gives."""
    import threading

    arm = swingarm.arms.K1207i
    q = configurations(7, 20000)
    expected = arm.swing(q, gradient=True).gradient
    results = [None, None]

    def work(k):
        results[k] = arm.swing(q, gradient=True).gradient

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for got in results:
        np.testing.assert_array_equal(got, expected)


def test_arms_pickle(swingarm):
    import pickle

    for arm in [swingarm.arms.UR5, swingarm.load(ROBOTS / "planar3r.toml")]:
        again = pickle.loads(pickle.dumps(arm))
        assert again.name == arm.name and again.generated == arm.generated
        q = configurations(arm.dof, 3)
        np.testing.assert_array_equal(again.swing(q).theta, arm.swing(q).theta)
