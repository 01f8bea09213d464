"""The command line's analyses from Python: the same JSON as the command line for the same
inputs, numpy arrays where it has arrays of numbers, and its error messages as exceptions
of one class per kind."""

import math

import numpy as np
import pytest
from conftest import ROBOTS, plain

K1207I = ROBOTS / "k1207i.toml"
PLANAR = ROBOTS / "planar3r.toml"


def test_ranges_equal_the_cli(swingarm, cli):
    for arm, file in [(swingarm.arms.K1207i, K1207I), (swingarm.load(PLANAR), PLANAR)]:
        mine = arm.ranges()
        assert plain(mine) == cli("ranges", file)
    k2 = swingarm.arms.K1207i.ranges()["joints"][1]
    # Table 5: K_2 of the K-1207i is [−2.2801, −1.2477].
    assert isinstance(k2["postfailure"], np.ndarray) and k2["postfailure"].shape == (1, 2)
    np.testing.assert_allclose(k2["postfailure"][0], [-2.2801, -1.2477], atol=5e-5)
    assert k2["witnesses"].shape == (2, 7)
    assert swingarm.arms.K1207i.ranges()["joints"][6]["witnesses"] == []


def test_sweeps_and_design_queries_equal_the_cli(swingarm, cli):
    arm = swingarm.load(PLANAR)
    sweep = arm.ranges(param="link3_mass=1..3:1")
    assert plain(sweep) == cli("ranges", PLANAR, "--param", "link3_mass=1..3:1")
    assert [point["value"] for point in sweep["values"]] == [1.0, 2.0, 3.0]
    design = arm.design(3, "link3_com.x", width=1.0)
    assert plain(design) == cli("design", PLANAR, "--joint", 3, "--param", "link3_com.x", "--width", 1.0)
    assert plain(arm.design(2)) == cli("design", PLANAR, "--joint", 2)
    with pytest.raises(swingarm.ArgumentError) as bad:
        arm.ranges(param="link3_mass=1..3")
    assert str(bad.value).split(": ", 1)[-1] in cli.fails("ranges", PLANAR, "--param", "link3_mass=1..3")
    with pytest.raises(swingarm.ArgumentError):
        arm.design(4)
    with pytest.raises(swingarm.InertialError) as refused:
        arm.design(3, width=float("nan"))
    assert str(refused.value) == cli.fails("design", PLANAR, "--joint", 3, "--width", "nan")


def test_table_and_lookup_equal_the_cli(swingarm, cli, tmp_path):
    arm = swingarm.arms.Planar3R
    table = arm.table()
    out = tmp_path / "planar.table"
    coverage = cli.text("table", PLANAR, "-o", out)
    assert out.read_text() == table["text"]
    for joint in table["joints"]:
        assert joint["filled"] <= joint["bins"]
        assert f"{joint['filled']}" in coverage
    found = arm.lookup(table["text"], 1, "-120deg")
    assert plain(found) == cli("lookup", out, "--description", PLANAR, "--joint", 1, "--value", "-120deg")
    with pytest.raises(swingarm.TableError):
        arm.lookup(table["text"], 1, 0.5)
    with pytest.raises(swingarm.TableError) as raised:
        arm.lookup(table["text"].replace("entry", "entri", 1), 1, -2.0)
    assert raised.value.args[0].startswith("table:")


def test_plan_trace_settle_release_equal_the_cli(swingarm, cli):
    arm = swingarm.load(PLANAR)
    lock = "-2.498091544796509,-0.6435011087932844"
    plan = arm.plan(1, [-1.2, 0.4, 0.3], [-2.5, 0], weights=[9, 4, 1], lock_range=[float(x) for x in lock.split(",")])
    assert plain(plan) == cli("plan", PLANAR, "--failed", 1, "--start", "-1.2,0.4,0.3", "--target", "-2.5,0", "--weights", "9,4,1", "--lock-range", lock)
    # Fig. 5: the plan locks, releases, and locks again.
    assert [step["mode"] for step in plan["steps"]] == ["locked", "free", "locked"]
    start = "-1.445344724925507,-0.000371306315941414,-1.6802048967686498"
    q = [float(x) for x in start.split(",")]
    trace = arm.trace(1, "free", q, [-0.75, 0], duration=4, steps=50)
    assert plain(trace) == cli("trace", PLANAR, "--failed", 1, "--mode", "free", "--start", start, "--to", "-0.75,0", "--duration", 4, "--steps", 50)
    assert trace["samples"][0]["q"].shape == (3,)
    settle = arm.settle(2, q, motor_friction=0.5)
    assert plain(settle) == cli("settle", PLANAR, "--joint", 2, "--q", start, "--motor-friction", 0.5)
    release = arm.release(2, q, duration=2)
    assert plain(release) == cli("release", PLANAR, "--joint", 2, "--q", start, "--duration", 2)
    assert release["settling"]["joint"] == 2 and release["duration"] == 2


def test_workspace_formulas_scenario_equal_the_cli(swingarm, cli):
    arm = swingarm.arms.Planar3R
    areas = arm.workspace()
    assert plain(areas) == cli("workspace", PLANAR)
    # Fig. 4: 7.7 m² free-swinging, 19.8 m² switching.
    assert round(areas["free_swinging"]["any"], 1) == 7.7
    assert round(areas["switching"]["any"], 1) == 19.8
    assert arm.formulas() == cli.text("formulas", PLANAR)
    assert arm.formulas(2, latex=True) == cli.text("formulas", PLANAR, "--joint", 2, "--latex")
    for name in swingarm.SCENARIOS:
        robot = swingarm.arms.K1207i if "k1207i" in name else arm
        mine = plain(robot.scenario(name))
        theirs = cli("scenario", name)
        for timing in ["worst_step_us", "mean_step_us"]:
            assert mine.pop(timing) >= 0 and theirs.pop(timing) >= 0
        assert mine == theirs


def test_angles_may_be_written_exactly(swingarm):
    arm = swingarm.arms.Planar3R
    assert arm.settle(1, ["-pi/2", "90deg", 0]) == arm.settle(1, [-math.pi / 2, math.pi / 2, 0.0])


@pytest.mark.parametrize(
    "call, kind, args",
    [
        (lambda a: a.plan(4, [0, 0, 0], [1, 1]), "ArgumentError", ["plan", PLANAR, "--failed", 4, "--start", "0,0,0", "--target", "1,1"]),
        (lambda a: a.settle(1, [0, 0]), "ArgumentError", ["settle", PLANAR, "--joint", 1, "--q", "0,0"]),
        (lambda a: a.formulas(0), "ArgumentError", ["formulas", PLANAR, "--joint", 0]),
        (lambda a: a.evaluate([0, 0, "zero"]), "ArgumentError", ["eval", PLANAR, "--q", "0,0,zero"]),
        (lambda a: a.evaluate([0, 0, 1e300]), "ArgumentError", ["eval", PLANAR, "--q", "0,0,1e300"]),
        (lambda a: a.trace(1, "locked", [0, 0, 0], [1, 1], duration=1e5), "ArgumentError", ["trace", PLANAR, "--failed", 1, "--mode", "locked", "--start", "0,0,0", "--to", "1,1", "--duration", "1e5"]),
    ],
)
def test_errors_carry_the_cli_message(swingarm, cli, call, kind, args):
    arm = swingarm.load(PLANAR)
    with pytest.raises(getattr(swingarm, kind)) as raised:
        call(arm)
    message = str(raised.value)
    theirs = cli.fails(*args)
    # clap words a value error "invalid value 'X' for '--flag <NAME>': why"; the library's
    # errors are the same text.
    assert message.split(": ", 1)[-1] in theirs, (message, theirs)


def test_description_errors(swingarm, tmp_path, cli):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "Bad"\n[[link]]\na = "x"\n')
    with pytest.raises(swingarm.DescriptionError) as raised:
        swingarm.load(bad)
    assert str(raised.value) == cli.fails("ranges", bad)
    with pytest.raises(swingarm.FileError) as missing:
        swingarm.load(tmp_path / "none.toml")
    assert isinstance(missing.value, OSError)
    assert str(missing.value) == cli.fails("ranges", tmp_path / "none.toml")
    with pytest.raises(swingarm.DescriptionError) as named:
        swingarm.load(PLANAR, base="base_link")
    assert str(named.value) == cli.fails("ranges", PLANAR, "--base", "base_link")
    with pytest.raises(swingarm.ArgumentError):
        swingarm.load(PLANAR, base="")
    with pytest.raises(swingarm.ArgumentError):
        swingarm.load(ROBOTS / "ur5.urdf", snap=0.5)
    with pytest.raises(swingarm.ArgumentError):
        swingarm.bundled("R2D2")
    with pytest.raises(swingarm.ArgumentError):
        swingarm.arms.K1207i.scenario("planar-fig5")


def test_warnings_are_python_warnings(swingarm):
    with pytest.warns(swingarm.DescriptionWarning):
        swingarm.load(ROBOTS / "ur5.urdf", tip="tool0")
    with pytest.warns(swingarm.DescriptionWarning, match="snapped 5 angles"):
        swingarm.load(ROBOTS / "ur5.urdf", tip="tool0", snap=1e-4)
