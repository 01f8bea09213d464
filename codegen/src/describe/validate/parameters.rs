//! The run-time parameters of a description checked: the `payload` table (mass, centre
//! of mass, optional inertia, each number in its admissible range) and the names of
//! `parameters` (`link{i}_mass`, `link{i}_com` of a link that exists, each once).

use super::Checker;
use crate::describe::bounds::Quantity;
use crate::describe::raw::{Located, RawPayload};
use crate::describe::tree::shortened;
use crate::model::{LinkParameters, Parameters, Payload};

const PAYLOAD_COM_HINT: &str = "the payload's centre of mass in the hand frame (frame n) in m";
const NAMES_HINT: &str = "name a link's mass or centre of mass, e.g. \"link7_mass\" or \
                          \"link7_com\"; the payload's are parameters whenever `payload` is \
                          given";

impl<L: Clone> Checker<L> {
    /// The parameters of an arm of `n` links (`None` when the count is not known, as
    /// for a description pointing to a URDF before it is read); `None` on an error.
    pub(super) fn parameters(
        &mut self,
        payload: Option<&RawPayload<L>>,
        names: Option<&Located<Vec<Located<String, L>>, L>>,
        n: Option<usize>,
    ) -> Option<Parameters> {
        let payload = match payload {
            None => Some(None),
            Some(raw) => self.payload(raw).map(Some),
        };
        let links = match (names, n) {
            (Some(names), Some(n)) => self.parameter_names(names, n),
            _ => Some(Vec::new()),
        };
        Some(Parameters {
            payload: payload?,
            links: links?,
        })
    }

    fn payload(&mut self, raw: &RawPayload<L>) -> Option<Payload> {
        let ctx = "payload: ";
        let mass = self.required(&raw.mass, &raw.at, ctx, "mass", "kg, a number >= 0");
        let mass = mass.and_then(|m| self.non_negative(m, Quantity::Mass, ctx, "mass", "kg"));
        let com = self.required(&raw.com, &raw.at, ctx, "com", PAYLOAD_COM_HINT);
        let com = com.and_then(|com| self.position(com, ctx, "com", PAYLOAD_COM_HINT));
        let inertia = match &raw.inertia {
            None => Some(None),
            Some(inertia) => self.inertia(inertia, ctx).map(Some),
        };
        Some(Payload {
            mass: mass?,
            com: com?,
            inertia: inertia?,
        })
    }

    /// `link{i}_mass` and `link{i}_com` for `1 ≤ i ≤ n`, each once.
    pub(super) fn parameter_names(
        &mut self,
        names: &Located<Vec<Located<String, L>>, L>,
        n: usize,
    ) -> Option<Vec<LinkParameters>> {
        let mut links: Vec<LinkParameters> = Vec::new();
        let mut ok = true;
        for name in &names.value {
            let Some((link, mass)) = self.parameter_name(name, n) else {
                ok = false;
                continue;
            };
            let entry = match links.iter_mut().find(|l| l.link == link) {
                Some(entry) => entry,
                None => {
                    links.push(LinkParameters {
                        link,
                        mass: false,
                        com: false,
                    });
                    links.last_mut()?
                }
            };
            let flag = if mass {
                &mut entry.mass
            } else {
                &mut entry.com
            };
            if std::mem::replace(flag, true) {
                let message = format!(
                    "`parameters`: {:?} is listed twice; list each parameter once",
                    shortened(&name.value)
                );
                self.error(&name.at, message);
                ok = false;
            }
        }
        links.sort_by_key(|l| l.link);
        ok.then_some(links)
    }

    /// The zero-based link and whether the mass (else the centre of mass) is named.
    fn parameter_name(&mut self, name: &Located<String, L>, n: usize) -> Option<(usize, bool)> {
        let text = name.value.as_str();
        let shown = shortened(text);
        if text.starts_with("payload") {
            let message = format!(
                "`parameters`: {shown:?} need not be listed: the payload's mass and centre of \
                 mass are parameters whenever `payload` is given; remove it"
            );
            self.error(&name.at, message);
            return None;
        }
        let parsed = text.strip_prefix("link").and_then(|rest| {
            let (number, quantity) = rest.split_once('_')?;
            let mass = match quantity {
                "mass" => true,
                "com" => false,
                _ => return None,
            };
            let digits = !number.is_empty() && number.bytes().all(|b| b.is_ascii_digit());
            digits.then(|| number.parse::<usize>().ok().map(|i| (i, mass)))?
        });
        let Some((i, mass)) = parsed else {
            let message = format!("`parameters`: {shown:?} is not a parameter; {NAMES_HINT}");
            self.error(&name.at, message);
            return None;
        };
        if i == 0 || i > n {
            let message =
                format!("`parameters`: {shown:?} names link {i}, but the arm's links are 1 to {n}");
            self.error(&name.at, message);
            return None;
        }
        Some((i - 1, mass))
    }
}
