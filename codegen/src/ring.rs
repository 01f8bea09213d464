//! The algebra the kinematic recursions are written over.
//!
//! Every quantity the compiler derives — `s*_{i−1}` (Eq. 3), `u_i1`, `u_i2` (Eqs. 4–5),
//! frames, hand pose, Jacobian — is a polynomial in the cosines and sines of the joint
//! angles with real coefficients. [`crate::kinematics`] writes the recursions once over a
//! [`Ring`]; the expression arena ([`crate::expr`]) instantiates it to build the DAG that
//! is emitted, and the trig-polynomial form ([`crate::trig`]) to decide identities and to
//! print formulas. One recursion, two forms of its result.

/// A commutative ring of expressions in `cos q_k` and `sin q_k` (joints zero-based here).
pub trait Ring {
    /// An expression of this ring.
    type Expr: Clone;

    /// The constant `value` (finite).
    fn num(&mut self, value: f64) -> Self::Expr;

    /// `cos q_{joint+1}`.
    fn cos(&mut self, joint: usize) -> Self::Expr;

    /// `sin q_{joint+1}`.
    fn sin(&mut self, joint: usize) -> Self::Expr;

    /// `a + b`.
    fn add(&mut self, a: &Self::Expr, b: &Self::Expr) -> Self::Expr;

    /// `a · b`.
    fn mul(&mut self, a: &Self::Expr, b: &Self::Expr) -> Self::Expr;

    /// `−a`.
    fn neg(&mut self, a: &Self::Expr) -> Self::Expr {
        let minus_one = self.num(-1.0);
        self.mul(&minus_one, a)
    }

    /// `a − b`.
    fn sub(&mut self, a: &Self::Expr, b: &Self::Expr) -> Self::Expr {
        let minus_b = self.neg(b);
        self.add(a, &minus_b)
    }

    /// `∂a/∂q_{joint+1}`.
    fn diff(&mut self, a: &Self::Expr, joint: usize) -> Self::Expr;

    /// `c · a` for a constant `c`; exact zeros and ones vanish.
    fn scale(&mut self, c: f64, a: &Self::Expr) -> Self::Expr {
        let c = self.num(c);
        self.mul(&c, a)
    }
}
