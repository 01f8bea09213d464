//! The bundled arms: their descriptions, compiled into the module (so an installed package
//! needs no file of the repository), and their generated code (`swingarm-generated`),
//! whose flat entry points evaluate a batch.

use swingarm_codegen::Model;
use swingarm_codegen::describe::{Unread, described};
use swingarm_generated::{K1207i, Panda, Planar3R, UR5, XArm7};

use crate::batch::{Evaluator, Order, Outputs, conditioning_of, state_code};

/// One bundled arm: its name, its description's file and text, and the URDF it points to.
pub struct Bundled {
    /// The arm's name, as its description and its generated type give it.
    pub name: &'static str,
    /// The description's file name under `robots/`.
    pub file: &'static str,
    /// Its text.
    text: &'static str,
    /// The URDF it points to: file name and text.
    urdf: Option<(&'static str, &'static str)>,
    /// Its generated code.
    pub evaluator: fn() -> Box<dyn Evaluator>,
}

/// Every bundled arm, in the order `swingarm.arms` lists them.
pub const BUNDLED: [Bundled; 5] = [
    Bundled {
        name: "Planar3R",
        file: "planar3r.toml",
        text: include_str!("../../robots/planar3r.toml"),
        urdf: None,
        evaluator: || Box::new(Generated(Planar3R)),
    },
    Bundled {
        name: "K1207i",
        file: "k1207i.toml",
        text: include_str!("../../robots/k1207i.toml"),
        urdf: None,
        evaluator: || Box::new(Generated(K1207i)),
    },
    Bundled {
        name: "Panda",
        file: "panda.toml",
        text: include_str!("../../robots/panda.toml"),
        urdf: Some(("panda.urdf", include_str!("../../robots/panda.urdf"))),
        evaluator: || Box::new(Generated(Panda)),
    },
    Bundled {
        name: "UR5",
        file: "ur5.toml",
        text: include_str!("../../robots/ur5.toml"),
        urdf: Some(("ur5.urdf", include_str!("../../robots/ur5.urdf"))),
        evaluator: || Box::new(Generated(UR5)),
    },
    Bundled {
        name: "XArm7",
        file: "xarm7.toml",
        text: include_str!("../../robots/xarm7.toml"),
        urdf: Some(("xarm7.urdf", include_str!("../../robots/xarm7.urdf"))),
        evaluator: || Box::new(Generated(XArm7)),
    },
];

impl Bundled {
    /// The bundled arm named `name`.
    pub fn named(name: &str) -> Option<&'static Bundled> {
        BUNDLED.iter().find(|arm| arm.name == name)
    }

    /// Its model, read from the compiled-in texts as the command line reads the files.
    pub fn model(&self) -> Result<Model, swingarm_codegen::Errors> {
        let shown = format!("robots/{}", self.file);
        let urdf = self.urdf;
        let mut resolve = |written: &str| match urdf {
            Some((file, text)) if written == file => {
                Ok((text.to_owned(), format!("robots/{file}")))
            }
            _ => Err(Unread::Failed(std::io::Error::new(
                std::io::ErrorKind::NotFound,
                format!("{written} is not bundled"),
            ))),
        };
        Ok(described(self.text, &shown, &mut resolve)?.model)
    }
}

/// A generated arm, evaluated by its flat entry points.
struct Generated<A>(A);

/// The flat entry points of one generated type, `$n` joints, into the batch's arrays.
macro_rules! flat {
    ($arm:ty, $n:literal) => {
        impl Evaluator for Generated<$arm> {
            fn dof(&self) -> usize {
                $n
            }

            fn evaluate(&self, q: &[f64], order: Order, out: &mut Outputs) {
                const N: usize = $n;
                let rows = q.chunks_exact(N).zip(out.theta.chunks_exact_mut(N));
                let states = out.state.chunks_exact_mut(N);
                match order {
                    Order::Value => {
                        for ((q, theta), state) in rows.zip(states) {
                            if let (Ok(q), Ok(theta)) = (q.try_into(), theta.try_into()) {
                                codes(<$arm>::values_into(q, theta), state);
                            }
                        }
                    }
                    Order::Gradient => {
                        let gradients = out.gradient.chunks_exact_mut(N * N);
                        for (((q, theta), state), gradient) in rows.zip(states).zip(gradients) {
                            if let (Ok(q), Ok(theta), Ok(gradient)) =
                                (q.try_into(), theta.try_into(), gradient.try_into())
                            {
                                codes(<$arm>::gradients_into(q, theta, gradient), state);
                            }
                        }
                    }
                    Order::Hessian => {
                        let derivatives = out
                            .gradient
                            .chunks_exact_mut(N * N)
                            .zip(out.hessian.chunks_exact_mut(N * N * N));
                        for (((q, theta), state), (gradient, hessian)) in
                            rows.zip(states).zip(derivatives)
                        {
                            if let (Ok(q), Ok(theta), Ok(gradient), Ok(hessian)) = (
                                q.try_into(),
                                theta.try_into(),
                                gradient.try_into(),
                                hessian.try_into(),
                            ) {
                                let states = <$arm>::hessians_into(q, theta, gradient, hessian);
                                codes(states, state);
                            }
                        }
                    }
                }
            }

            fn conditioning(&self, q: &[f64], out: &mut [f64]) {
                conditioning_of::<$arm, $n>(&self.0, q, out);
            }
        }
    };
}

flat!(Planar3R, 3);
flat!(K1207i, 7);
flat!(Panda, 7);
flat!(UR5, 6);
flat!(XArm7, 7);

/// The states a flat entry point returned, as codes.
fn codes<const N: usize>(states: [swingarm::SwingState; N], out: &mut [u8]) {
    for (state, out) in states.into_iter().zip(out) {
        *out = state_code(state);
    }
}
