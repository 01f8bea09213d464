//! The gravity torque's regressor in closed form (issue 19, §4): `τ_g(q) = Y(q) · π`, the
//! torque holding the arm still against gravity, linear in every link's mass and first
//! moment `π_l = (m_l, m_l c_lx, m_l c_ly, m_l c_lz)` (`c_l` in frame `l`).
//!
//! At joint `i` the holding torque is `ẑ · (s*_{i−1} × g) = −u_i1` (Eq. 4) with `g` the
//! upward gravity vector in its physical length, and `s*` (Eq. 3) is linear in the
//! offsets of its recursion. So column `(l, k)` of `Y` is `−u_i1` of the chain whose only
//! body is a unit of that moment: a unit mass on link `l` (it adds `p_{j→j+1}` to the
//! offset of every link `j ≤ l`), or a unit first moment along axis `k` (it adds `e_k` to
//! link `l`'s offset). Every column is one run of the same recursion in one arena, so
//! what columns share (the rotations of the same vectors) is computed once.

use crate::expr::{Arena, Code, Expr, Id, Names, Segment, schedule};
use crate::kinematics::{self, link_offset};
use crate::model::Model;

/// `Y(q)` as straight-line code, row-major: entry `4 N i + 4 l + k` is joint `i`'s
/// coefficient of link `l`'s moment `k` (zero-based; `k` 0 for the mass, 1–3 for the
/// first moment's x, y, z).
pub struct Regressor {
    /// The code of every entry that is not identically zero.
    pub code: Code,
    /// Each entry's value, `None` where it is identically zero (every `l < i`, and the
    /// moments the geometry makes no torque with).
    pub values: Vec<Option<Expr>>,
    /// The joints (rows); the columns are `4` per link.
    pub joints: usize,
}

/// The regressor of `model`'s geometry and gravity (its masses are not read).
pub fn regressor(model: &Model) -> Regressor {
    let n = model.dof();
    let columns = 4 * n;
    let levers: Vec<[f64; 3]> = (0..n).map(|j| link_offset(model, j)).collect();
    // The offsets of column `(l, k)` at link `j`.
    let unit = |l: usize, k: usize, j: usize| -> [f64; 3] {
        match k {
            0 if j <= l => levers[j],
            0 => [0.0; 3],
            _ if j == l => core::array::from_fn(|r| if r + 1 == k { 1.0 } else { 0.0 }),
            _ => [0.0; 3],
        }
    };
    let mut arena = Arena::new();
    let minus = arena.number(-1.0);
    let mut entries: Vec<(usize, Id)> = Vec::new();
    for l in 0..n {
        for k in 0..4 {
            let terms = kinematics::swing_terms_with(model, &mut arena, &mut |arena, j| {
                unit(l, k, j).map(|x| arena.number(x))
            });
            for (i, t) in terms.iter().enumerate() {
                let torque = arena.product(&[t.u1, minus]);
                if arena.constant(torque) != Some(0.0) {
                    entries.push((columns * i + 4 * l + k, torque));
                }
            }
        }
    }
    entries.sort_by_key(|&(slot, _)| slot);
    let roots = entries.iter().map(|&(_, id)| id).collect();
    let code = schedule(&arena, &[Segment::outside(roots)], &Names::new());
    let mut values: Vec<Option<Expr>> = vec![None; n * columns];
    for (&(slot, _), value) in entries.iter().zip(&code.roots[0]) {
        values[slot] = Some(value.clone());
    }
    Regressor {
        code,
        values,
        joints: n,
    }
}
