//! `swingarm.Arm`: one arm, its model (for the analyses, which run on the numeric
//! reference as the command line runs them) and its batch evaluator (generated code for a
//! bundled arm, the reference's batch evaluator for a description read at run time).

use std::path::{Path, PathBuf};

use pyo3::prelude::*;
use pyo3::types::PyTuple;
use swingarm::batch::BatchReference;
use swingarm_bridge::{WithDof, reference, with_dof};
use swingarm_cli::args::{self, Angles, DescriptionArgs};
use swingarm_cli::files::Inputs;
use swingarm_cli::{
    eval, formulas, inertial, plan, ranges, scenario, settle, spatial, table, trace, workspace,
};
use swingarm_codegen::Model;
use swingarm_codegen::describe::Choice;

use crate::batch::{self, Asked, Evaluator, Order, Swings};
use crate::bundled::Bundled;
use crate::convert::{self, list, parsed, whole};
use crate::errors::{Kind, OrRaise, argument, error};

/// Where an arm came from, to pickle it by.
#[derive(Clone, Debug, PartialEq)]
enum Origin {
    /// A bundled arm, by name.
    Bundled(&'static str),
    /// A description file and the chain chosen in it.
    File {
        path: PathBuf,
        base: Option<String>,
        tip: Option<String>,
        snap: Option<f64>,
    },
}

/// A robot arm: its swing angles for batches of configurations, and the command line's
/// analyses, with results as Python objects in the shapes of the command line's JSON.
#[pyclass(module = "swingarm", frozen)]
pub struct Arm {
    model: Model,
    evaluator: Box<dyn Evaluator>,
    origin: Origin,
}

/// Reads the description at `path` (a D-H TOML, a TOML pointer to a URDF, or a URDF), its
/// chain from `base` to `tip` (URDF link names) with angles and axes within `snap` rad of
/// a quarter turn or a coordinate axis read as exact, as `swingarm --base --tip --snap`.
#[pyfunction]
#[pyo3(signature = (path, base=None, tip=None, snap=None))]
pub fn load(
    py: Python<'_>,
    path: &Bound<'_, PyAny>,
    base: Option<String>,
    tip: Option<String>,
    snap: Option<f64>,
) -> PyResult<Arm> {
    let path: PathBuf = py
        .import("os")?
        .call_method1("fspath", (path,))
        .and_then(|p| p.extract::<PathBuf>())
        .map_err(|_| argument("path: give a path to a description file (str or os.PathLike)"))?;
    let choice = Choice {
        base: base
            .as_deref()
            .map(|b| parsed("--base", b, args::link_name))
            .transpose()?,
        tip: tip
            .as_deref()
            .map(|t| parsed("--tip", t, args::link_name))
            .transpose()?,
        snap: snap
            .map(|s| parsed("--snap", &convert::number(s), args::snap))
            .transpose()?,
    };
    Inputs::new().add(&path).or_raise()?;
    let loaded = py
        .detach(|| swingarm_bridge::load_chosen(&path, &choice))
        .or_raise()?;
    for warning in &loaded.warnings {
        warn(py, &warning.to_string())?;
    }
    if let Some(snapped) = &loaded.snapped {
        warn(py, &format!("{}: note: {snapped}", path.display()))?;
    }
    let model = loaded.model;
    let evaluator = with_dof(model.dof(), Boxed(&model))
        .flatten()
        .ok_or_else(|| {
            error(
                Kind::Description,
                format!("{} has {} joints", model.name, model.dof()),
            )
        })?;
    Ok(Arm {
        model,
        evaluator,
        origin: Origin::File {
            path,
            base,
            tip,
            snap,
        },
    })
}

/// The bundled arm `name` (`"K1207i"`, `"Planar3R"`, `"Panda"`, `"UR5"`, `"XArm7"`), on its
/// generated code.
#[pyfunction]
pub fn bundled(name: &str) -> PyResult<Arm> {
    let Some(arm) = Bundled::named(name) else {
        let names: Vec<&str> = crate::bundled::BUNDLED.iter().map(|a| a.name).collect();
        return Err(argument(format!(
            "`{name}` is no bundled arm; the bundled ones are {}",
            names.join(", ")
        )));
    };
    let model = arm.model().or_raise()?;
    Ok(Arm {
        model,
        evaluator: (arm.evaluator)(),
        origin: Origin::Bundled(arm.name),
    })
}

/// Runs the bundled scenario `name` (see `SCENARIOS`) on its arm's generated code: the
/// command line's `scenario --json`.
#[pyfunction]
pub fn run_scenario<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
    let name = name.to_owned();
    let outcome = py.detach(move || scenario::run(&name)).or_raise()?;
    convert::report(py, &outcome.report)
}

/// Warns with `message`, as a `swingarm.DescriptionWarning`.
fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    let category = py
        .import("swingarm._errors")?
        .getattr("DescriptionWarning")?;
    py.import("warnings")?
        .call_method1("warn", (message, category, 1))?;
    Ok(())
}

/// The batch evaluator of a model's reference ([`BatchReference`], several
/// configurations in vector lanes), once its joint count is a const generic.
struct Boxed<'a>(&'a Model);

impl WithDof for Boxed<'_> {
    type Output = Option<Box<dyn Evaluator>>;

    fn run<const N: usize>(self) -> Self::Output {
        Some(Box::new(BatchReference::from_reference(reference::<N>(
            self.0,
        )?)))
    }
}

/// The command line's arguments structs want a file; the model is already read.
fn no_file() -> PathBuf {
    PathBuf::new()
}

/// The command line's text of `value`, or its default.
fn or(value: Option<&Bound<'_, PyAny>>, default: &str) -> PyResult<String> {
    match value {
        Some(value) if !value.is_none() => convert::entry(value),
        _ => Ok(default.to_owned()),
    }
}

/// Joint values for `--name` from a sequence of numbers or angle strings.
fn angles(values: &Bound<'_, PyAny>, name: &str) -> PyResult<Angles> {
    parsed(name, &list(values, name)?, args::angles)
}

#[pymethods]
impl Arm {
    /// The arm's name, as its description gives it.
    #[getter]
    fn name(&self) -> &str {
        &self.model.name
    }

    /// Its number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.model.dof()
    }

    /// Whether batches run on generated code (a bundled arm) rather than the reference.
    #[getter]
    fn generated(&self) -> bool {
        matches!(self.origin, Origin::Bundled(_))
    }

    fn __repr__(&self) -> String {
        match &self.origin {
            Origin::Bundled(name) => format!("swingarm.arms.{name}"),
            Origin::File { path, .. } => format!(
                "<swingarm.Arm {} ({} joints) from {}>",
                self.model.name,
                self.model.dof(),
                path.display()
            ),
        }
    }

    /// Pickles as the call that makes the arm again (a file is read again where it is
    /// unpickled).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let native = py.import("swingarm._native")?;
        match &self.origin {
            Origin::Bundled(name) => (native.getattr("bundled")?, (*name,)).into_pyobject(py),
            Origin::File {
                path,
                base,
                tip,
                snap,
            } => (
                native.getattr("load")?,
                (path.clone(), base.clone(), tip.clone(), *snap),
            )
                .into_pyobject(py),
        }
    }

    /// Every joint's swing angle at each row of `q` (shape `(n,)` or `(N, n)`, radians),
    /// with the gradients and the Hessians when asked, the state of each angle, and the
    /// conditioning when asked. The work runs outside the GIL.
    #[pyo3(signature = (q, *, gradient=false, hessian=false, conditioning=false))]
    fn swing(
        &self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        gradient: bool,
        hessian: bool,
        conditioning: bool,
    ) -> PyResult<Swings> {
        let n = self.model.dof();
        let (values, rows) = batch::rows(py, q, &self.model.name, n)?;
        let order = match (gradient, hessian) {
            (_, true) => Order::Hessian,
            (true, false) => Order::Gradient,
            (false, false) => Order::Value,
        };
        let asked = Asked {
            order,
            conditioning,
        };
        let evaluator = &*self.evaluator;
        let out = py.detach(|| batch::evaluate(evaluator, &values, asked));
        Swings::new(py, out, asked, rows, n)
    }

    /// `swingarm eval --json` at one configuration, on the numeric reference.
    fn evaluate<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let q = angles(q, "--q")?;
        let report = py.detach(|| eval::evaluate(&self.model, &q.0)).or_raise()?;
        convert::report(py, &report)
    }

    /// `swingarm ranges --json`: every joint's post-failure range `K_i` (Sec. 5.1); with
    /// `param` (`"payload_mass=0..5:0.5"`), `ranges --param`: every `K_i` at each value
    /// of that inertial parameter.
    #[pyo3(signature = (param=None))]
    fn ranges<'py>(&self, py: Python<'py>, param: Option<&str>) -> PyResult<Bound<'py, PyAny>> {
        match param {
            None => {
                let report = py.detach(|| ranges::ranges(&self.model)).or_raise()?;
                convert::report(py, &report)
            }
            Some(text) => {
                let sweep = parsed("--param", text, inertial::sweep_arg)?;
                let report = py
                    .detach(|| inertial::sweep_report(&self.model, &sweep))
                    .or_raise()?;
                convert::report(py, &report)
            }
        }
    }

    /// `swingarm design --json`: the smallest change of inertial parameter `param`
    /// (default: the last link's centre of mass along x) that makes joint `joint`'s `K_i`
    /// non-empty, or `width` rad wide (Sec. 6.2.3).
    #[pyo3(signature = (joint, param=None, *, width=None, stiffness=None))]
    fn design<'py>(
        &self,
        py: Python<'py>,
        joint: &Bound<'py, PyAny>,
        param: Option<String>,
        width: Option<&Bound<'py, PyAny>>,
        stiffness: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let args = inertial::DesignArgs {
            file: self.file(),
            chain: DescriptionArgs::default(),
            joint: whole(joint, "--joint")?,
            param,
            width: match width {
                Some(w) if !w.is_none() => {
                    Some(parsed("--width", &convert::entry(w)?, str::parse::<f64>)?)
                }
                _ => None,
            },
            stiffness: parsed("--stiffness", &or(stiffness, "0")?, str::parse::<f64>)?,
            json: true,
        };
        let report = py
            .detach(|| inertial::design_query(&self.model, &args))
            .or_raise()?;
        convert::report(py, &report)
    }

    /// `swingarm table`: the tabulated configurations of Sec. 5.2, as the table file's
    /// text (`"text"`, which `lookup` reads) and its coverage per joint.
    #[pyo3(signature = (robot_name=None))]
    fn table<'py>(
        &self,
        py: Python<'py>,
        robot_name: Option<String>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let robot = match robot_name {
            Some(name) => parsed("--robot-name", &name, args::robot_name)?,
            None => self.model.name.clone(),
        };
        let (text, coverage) = py.detach(|| table::build(&self.model, robot)).or_raise()?;
        let joints: Vec<serde_json::Value> = coverage
            .joints
            .iter()
            .map(|j| serde_json::json!({"joint": j.joint, "filled": j.filled, "bins": j.bins}))
            .collect();
        let value = serde_json::json!({"robot": coverage.robot, "joints": joints, "text": text});
        convert::value_to_python(py, &value)
    }

    /// `swingarm lookup --json`: the configuration of the table `table` (its text) for
    /// `joint` nearest `value` (radians, or a string in the angle syntax).
    fn lookup<'py>(
        &self,
        py: Python<'py>,
        table: &str,
        joint: &Bound<'py, PyAny>,
        value: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let args = table::LookupArgs {
            table: PathBuf::from("table"),
            description: self.file(),
            chain: DescriptionArgs::default(),
            joint: whole(joint, "--joint")?,
            value: parsed("--value", &convert::entry(value)?, args::one_angle)?,
            json: true,
        };
        let report = py
            .detach(|| table::lookup(&self.model, &args, table))
            .or_raise()?;
        convert::report(py, &report)
    }

    /// `swingarm plan --json`: after joint `failed` fails locked at `start`, reach `target`
    /// (x, y or x, y, z in metres) by switching its brake (Sec. 4).
    #[pyo3(signature = (failed, start, target, *, weights=None, lock=None, lock_range=None))]
    #[allow(clippy::too_many_arguments)]
    fn plan<'py>(
        &self,
        py: Python<'py>,
        failed: &Bound<'py, PyAny>,
        start: &Bound<'py, PyAny>,
        target: &Bound<'py, PyAny>,
        weights: Option<&Bound<'py, PyAny>>,
        lock: Option<&Bound<'py, PyAny>>,
        lock_range: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if lock.is_some() && lock_range.is_some() {
            return Err(argument(
                "the argument '--lock <L>' cannot be used with '--lock-range <LO,HI>'",
            ));
        }
        let args = plan::PlanArgs {
            file: no_file(),
            chain: DescriptionArgs::default(),
            failed: whole(failed, "--failed")?,
            start: angles(start, "--start")?,
            target: parsed("--target", &list(target, "--target")?, args::point)?,
            weights: weights
                .map(|w| parsed("--weights", &list(w, "--weights")?, args::weights))
                .transpose()?,
            lock: lock
                .map(|l| parsed("--lock", &convert::entry(l)?, args::one_angle))
                .transpose()?,
            lock_range: lock_range
                .map(|r| parsed("--lock-range", &list(r, "--lock-range")?, args::lock_range))
                .transpose()?,
            json: true,
            svg: None,
        };
        let outcome = py.detach(|| plan::plan(&self.model, &args)).or_raise()?;
        convert::report(py, &outcome.report)
    }

    /// `swingarm trace --json`: the hand along a straight line from the hand at `start` to
    /// `to` with joint `failed` `"locked"` or `"free"` (Sec. 3), optionally with the
    /// dynamics along it (free-swinging: Eqs. 13–14 and Eq. 9 simulated per duration).
    #[pyo3(signature = (failed, mode, start, to, *, duration=None, steps=None, dynamics=false, durations=None))]
    #[allow(clippy::too_many_arguments)]
    fn trace<'py>(
        &self,
        py: Python<'py>,
        failed: &Bound<'py, PyAny>,
        mode: &str,
        start: &Bound<'py, PyAny>,
        to: &Bound<'py, PyAny>,
        duration: Option<&Bound<'py, PyAny>>,
        steps: Option<&Bound<'py, PyAny>>,
        dynamics: bool,
        durations: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let mode = match mode {
            "free" => trace::TraceMode::Free,
            "locked" => trace::TraceMode::Locked,
            other => {
                return Err(argument(format!(
                    "invalid value '{other}' for '--mode <MODE>' [possible values: free, locked]"
                )));
            }
        };
        if durations.is_some() && !dynamics {
            return Err(argument(
                "the argument '--durations <T1,T2,…>' requires '--dynamics'",
            ));
        }
        let args = trace::TraceArgs {
            file: no_file(),
            chain: DescriptionArgs::default(),
            failed: whole(failed, "--failed")?,
            mode,
            start: angles(start, "--start")?,
            to: parsed("--to", &list(to, "--to")?, args::point)?,
            duration: parsed("--duration", &or(duration, "8")?, args::duration)?,
            steps: match steps {
                Some(steps) => parsed(
                    "--steps",
                    &whole(steps, "--steps")?.to_string(),
                    args::steps,
                )?,
                None => 200,
            },
            json: true,
            svg: None,
            dynamics,
            durations: durations
                .map(|d| parsed("--durations", &list(d, "--durations")?, args::durations))
                .transpose()?,
            csv: None,
        };
        let outcome = py.detach(|| trace::trace(&self.model, &args)).or_raise()?;
        convert::report(py, &outcome.report)
    }

    /// `swingarm settle --json`: the settling figures of free-swinging joint `joint` at
    /// `q` (Eqs. 13–15), with a still-engaged motor's inertia and friction.
    #[pyo3(signature = (joint, q, *, motor_inertia=None, motor_friction=None))]
    fn settle<'py>(
        &self,
        py: Python<'py>,
        joint: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        motor_inertia: Option<&Bound<'py, PyAny>>,
        motor_friction: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let args = self.settle_args(joint, q, motor_inertia, motor_friction)?;
        let report = py
            .detach(|| settle::settle(&self.model, &args))
            .or_raise()?;
        convert::report(py, &report)
    }

    /// `swingarm release --json`: joint `joint` let go `offset_deg` from its equilibrium
    /// at `q` and simulated for `duration` s, nonlinear and linearised (Fig. 3).
    #[pyo3(signature = (joint, q, *, offset_deg=None, duration=None, motor_inertia=None, motor_friction=None))]
    #[allow(clippy::too_many_arguments)]
    fn release<'py>(
        &self,
        py: Python<'py>,
        joint: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        offset_deg: Option<&Bound<'py, PyAny>>,
        duration: Option<&Bound<'py, PyAny>>,
        motor_inertia: Option<&Bound<'py, PyAny>>,
        motor_friction: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let args = settle::ReleaseArgs {
            settle: self.settle_args(joint, q, motor_inertia, motor_friction)?,
            offset_deg: parsed("--offset-deg", &or(offset_deg, "25")?, args::offset_deg)?,
            duration: parsed("--duration", &or(duration, "10")?, args::duration)?,
            svg: None,
            csv: None,
        };
        let report = py
            .detach(|| settle::release_joint(&self.model, &args))
            .or_raise()?;
        convert::report(py, &report)
    }

    /// `swingarm workspace --json`: the guaranteed post-failure workspaces — areas of a
    /// planar arm (Fig. 4), or with `voxel` (m; always for a spatial arm) volumes on the
    /// voxel lattice, with `convergence` also at `voxel/2` and `voxel/4`.
    #[pyo3(signature = (*, voxel=None, convergence=false))]
    fn workspace<'py>(
        &self,
        py: Python<'py>,
        voxel: Option<&Bound<'py, PyAny>>,
        convergence: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let voxel = voxel
            .map(|v| parsed("--voxel", &convert::entry(v)?, spatial::voxel))
            .transpose()?;
        let model = &self.model;
        let planar = spatial::planar(model).or_raise()?;
        if voxel.is_some() || convergence || !planar {
            let step = voxel.unwrap_or(spatial::DEFAULT_VOXEL);
            let (report, _) = py
                .detach(|| spatial::compute(model, step, planar, convergence))
                .or_raise()?;
            convert::report(py, &report)
        } else {
            let report = py.detach(|| workspace::compute(model, false)).or_raise()?;
            convert::report(py, &report)
        }
    }

    /// `swingarm formulas`: each joint's swing angle and gradient as formulas (Eqs. 6, 8),
    /// of `joint` only when given, in LaTeX when `latex` is set.
    #[pyo3(signature = (joint=None, *, latex=false))]
    fn formulas(
        &self,
        py: Python<'_>,
        joint: Option<&Bound<'_, PyAny>>,
        latex: bool,
    ) -> PyResult<String> {
        let joint = joint.map(|j| whole(j, "--joint")).transpose()?;
        py.detach(|| formulas::render(&self.model, joint, latex))
            .or_raise()
    }

    /// `swingarm scenario NAME --json`: a bundled scenario of this arm, run on its
    /// generated code.
    fn scenario<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        let own = scenario::NAMES.contains(&name);
        if !own {
            return Err(argument(format!(
                "`{name}` is no scenario; the bundled ones are {}",
                scenario::NAMES.join(", ")
            )));
        }
        let owned = name.to_owned();
        let outcome = py.detach(move || scenario::run(&owned)).or_raise()?;
        if outcome.report.robot != self.model.name {
            return Err(argument(format!(
                "scenario `{name}` runs on {}, not on {}",
                outcome.report.robot, self.model.name
            )));
        }
        convert::report(py, &outcome.report)
    }
}

impl Arm {
    /// The description file, as the command line's messages name it.
    fn file(&self) -> PathBuf {
        match &self.origin {
            Origin::Bundled(name) => Bundled::named(name)
                .map(|arm| Path::new("robots").join(arm.file))
                .unwrap_or_default(),
            Origin::File { path, .. } => path.clone(),
        }
    }

    /// The arguments of `settle` and `release`.
    fn settle_args(
        &self,
        joint: &Bound<'_, PyAny>,
        q: &Bound<'_, PyAny>,
        motor_inertia: Option<&Bound<'_, PyAny>>,
        motor_friction: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<settle::SettleArgs> {
        Ok(settle::SettleArgs {
            file: self.file(),
            chain: DescriptionArgs::default(),
            joint: whole(joint, "--joint")?,
            q: angles(q, "--q")?,
            motor_inertia: parsed("--motor-inertia", &or(motor_inertia, "0")?, args::motor)?,
            motor_friction: parsed("--motor-friction", &or(motor_friction, "0")?, args::motor)?,
            json: true,
        })
    }
}
