//! Taylor-series integration of the planar elastica and of its variational equations.
//!
//! On the unit-length rod (arc length `s` in `[0, 1]`, unit `EI`) with base-wrench
//! coordinates `a = (a1, a2, a3)` the shape obeys (NOTES.md, "Equilibrium")
//!
//! ```text
//! x' = c,  y' = s_,  theta' = k,  c' = -k s_,  s_' = k c,  k' = a3 c - a2 s_,
//! x(0) = y(0) = theta(0) = 0,  c(0) = 1,  s_(0) = 0,  k(0) = a1,
//! ```
//!
//! with `c = cos theta`, `s_ = sin theta` carried as states: the right-hand side is then a
//! polynomial, whose Taylor coefficients follow from Cauchy products without any
//! transcendental function. The variations with respect to one coordinate `a_j`,
//! `(dtheta, dk, dx, dy)`, obey the linearised system
//!
//! ```text
//! dtheta' = dk,  dk' = -mu2 dtheta + [j = 3] c - [j = 2] s_,  dx' = -s_ dtheta,  dy' = c dtheta,
//! ```
//!
//! with `mu2 = a2 c + a3 s_`, `dk(0) = [j = 1]` and the rest zero at `s = 0`.
//!
//! Each step expands every state to order [`ORDER`] about the step's start and picks the
//! step from the size of the last two coefficients (Jorba and Zou's rule), so that the
//! truncation error per step is about [`TOLERANCE`] relative to the unit scale of `c` and
//! `s_`. The polynomials are kept: they are the dense output.

use crate::error::ElasticaError;

/// Order of the Taylor expansion.
pub(crate) const ORDER: usize = 16;
/// Coefficients per series.
pub(crate) const NCOEF: usize = ORDER + 1;
/// Target local truncation error per step of an accurate integration.
pub(crate) const TOLERANCE: f64 = 1e-13;
/// The same for the coarse integrations of Newton's early iterations (about twice
/// the step).
pub(crate) const COARSE_TOLERANCE: f64 = 1e-8;
/// Largest load coordinate accepted (dimensionless).
pub(crate) const MAX_LOAD: f64 = 1e6;
const MAX_STEPS: usize = 20_000;

/// One Taylor series, coefficient `n` multiplying `(s - s0)^n`.
pub(crate) type Series = [f64; NCOEF];

/// Indices of the base states.
pub(crate) const X: usize = 0;
pub(crate) const Y: usize = 1;
pub(crate) const C: usize = 2;
pub(crate) const S: usize = 3;
pub(crate) const K: usize = 4;
pub(crate) const T: usize = 5;
/// Indices of a variation column.
pub(crate) const DT: usize = 0;
pub(crate) const DK: usize = 1;
pub(crate) const DX: usize = 2;
pub(crate) const DY: usize = 3;

const INV: [f64; NCOEF] = {
    let mut t = [0.0; NCOEF];
    let mut n = 0;
    while n < NCOEF {
        t[n] = 1.0 / (n as f64 + 1.0);
        n += 1;
    }
    t
};

/// One step's expansion, handed to an [`Observer`].
pub(crate) struct StepData<'a, const M: usize> {
    pub s0: f64,
    pub h: f64,
    pub base: &'a [Series; 6],
    pub var: &'a [[Series; 4]; M],
}

/// Receives every step of an integration.
pub(crate) trait Observer<const M: usize> {
    fn step(&mut self, data: &StepData<'_, M>);
}

/// The end of an integration: base state `[x, y, c, s, k, theta]` and, per column,
/// `[dtheta, dk, dx, dy]`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct End<const M: usize> {
    pub base: [f64; 6],
    pub var: [[f64; 4]; M],
}

#[inline(always)]
pub(crate) fn horner(c: &Series, t: f64) -> f64 {
    let mut v = c[ORDER];
    for n in (0..ORDER).rev() {
        v = v * t + c[n];
    }
    v
}

/// A step's series at `t` by Estrin's scheme (powers `t^2, t^4, t^8, t^16`): the same
/// polynomial as [`horner`] with a quarter of its latency, for the state carried from
/// step to step (the integrator's critical path). [`end_state`](crate::free_end) reads
/// the recorded end with it, bit for bit.
#[inline(always)]
pub(crate) fn estrin(c: &Series, t: f64) -> f64 {
    const _: () = assert!(ORDER == 16);
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    let p = |i: usize| c[i] + c[i + 1] * t;
    let q0 = p(0) + p(2) * t2;
    let q1 = p(4) + p(6) * t2;
    let q2 = p(8) + p(10) * t2;
    let q3 = p(12) + p(14) * t2;
    let r0 = q0 + q1 * t4;
    let r1 = q2 + q3 * t4;
    (r0 + r1 * t8) + c[16] * (t8 * t8)
}

/// [`estrin`] of a series whose coefficients above `top` are zero (the truncated
/// variational columns): the same expression tree with the terms that are exactly zero
/// left out (`x + 0 * t = x`), so the same value, at a fraction of the work when
/// `top < ORDER` (`top` is a constant at every call: the branches fold away).
#[inline(always)]
pub(crate) fn estrin_top(c: &Series, t: f64, top: usize) -> f64 {
    const _: () = assert!(ORDER == 16);
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    // `None`: a sub-polynomial whose coefficients are all zero.
    let p = |i: usize| {
        if i > top {
            None
        } else if i == top {
            Some(c[i])
        } else {
            Some(c[i] + c[i + 1] * t)
        }
    };
    let join = |lo: Option<f64>, hi: Option<f64>, w: f64| match (lo, hi) {
        (Some(lo), Some(hi)) => Some(lo + hi * w),
        (lo, None) => lo,
        (None, hi) => hi.map(|hi| 0.0 + hi * w),
    };
    let q0 = join(p(0), p(2), t2);
    let q1 = join(p(4), p(6), t2);
    let q2 = join(p(8), p(10), t2);
    let q3 = join(p(12), p(14), t2);
    let r0 = join(q0, q1, t4);
    let r1 = join(q2, q3, t4);
    let top16 = (top >= 16).then(|| c[16]);
    join(join(r0, r1, t8), top16, t8 * t8).unwrap_or(0.0)
}

/// Hands every step to two observers.
pub(crate) struct Tee<'a, A, B>(pub &'a mut A, pub &'a mut B);
impl<const M: usize, A: Observer<M>, B: Observer<M>> Observer<M> for Tee<'_, A, B> {
    #[inline]
    fn step(&mut self, d: &StepData<'_, M>) {
        self.0.step(d);
        self.1.step(d);
    }
}

/// Keeps nothing (coarse integrations, whose shape is never output).
pub(crate) struct Discard;
impl<const M: usize> Observer<M> for Discard {
    #[inline]
    fn step(&mut self, _: &StepData<'_, M>) {}
}

/// Integrates from `s = 0` to `s = 1` with wrench `a`; column `j` differentiates with
/// respect to `a[params[j]]` (0: a1, 1: a2, 2: a3). Without `WITH_DX` the columns'
/// `dx` stays zero (the free-end Newton does not need it). The columns are expanded to
/// order `VAR_ORDER <= ORDER` only (their higher coefficients are zero): a cheaper,
/// less accurate Jacobian for Newton's method.
///
/// # Errors
/// [`ElasticaError::OutOfRange`] for non-finite or huge loads (beyond [`MAX_LOAD`]) or an
/// integration that would need more than 20 000 steps.
pub(crate) fn integrate<const M: usize, const WITH_DX: bool, const VAR_ORDER: usize>(
    a: [f64; 3],
    params: [usize; M],
    observer: &mut impl Observer<M>,
) -> Result<End<M>, ElasticaError> {
    integrate_with::<M, WITH_DX, VAR_ORDER>(a, params, observer, TOLERANCE)
}

/// A shooting integration with the given tolerance: recorded into `rec` when it is the
/// accurate [`TOLERANCE`], else not recorded (a coarse shot is never output).
pub(crate) fn shoot_with<const M: usize, const WITH_DX: bool, const VAR_ORDER: usize>(
    a: [f64; 3],
    params: [usize; M],
    rec: &mut Recorder,
    tolerance: f64,
) -> Result<End<M>, ElasticaError> {
    if tolerance != TOLERANCE {
        integrate_with::<M, WITH_DX, VAR_ORDER>(a, params, &mut Discard, tolerance)
    } else {
        integrate_with::<M, WITH_DX, VAR_ORDER>(a, params, rec, TOLERANCE)
    }
}

/// [`integrate`] with a given local truncation tolerance per step.
pub(crate) fn integrate_with<const M: usize, const WITH_DX: bool, const VAR_ORDER: usize>(
    a: [f64; 3],
    params: [usize; M],
    observer: &mut impl Observer<M>,
    tolerance: f64,
) -> Result<End<M>, ElasticaError> {
    for (i, &v) in a.iter().enumerate() {
        if !v.is_finite() || v.abs() > MAX_LOAD {
            return Err(ElasticaError::OutOfRange {
                name: ["a1", "a2", "a3"][i],
                value: v,
                accepted: "load coordinates of magnitude at most 1e6 EI/length^2",
            });
        }
    }
    let [_, a2, a3] = a;
    let mut state = [0.0, 0.0, 1.0, 0.0, a[0], 0.0];
    let mut var = [[0.0; 4]; M];
    for (j, &p) in params.iter().enumerate() {
        if p == 0 {
            var[j][DK] = 1.0;
        }
    }
    let mut base = [[0.0; NCOEF]; 6];
    let mut vs = [[[0.0; NCOEF]; 4]; M];
    let mut work = Work::<M> {
        sc_rev: [[0.0; 2]; NCOEF],
        mcs_rev: [[0.0; 4]; NCOEF],
        dt: [[0.0; M]; NCOEF],
    };
    let ln_tolerance = tolerance.ln();
    let mut s0 = 0.0;
    for _ in 0..MAX_STEPS {
        for (b, &v) in base.iter_mut().zip(&state) {
            b[0] = v;
        }
        for (col, v) in vs.iter_mut().zip(&var) {
            for (c, &x) in col.iter_mut().zip(v) {
                c[0] = x;
            }
        }
        // The orders one by one, unrolled (constant `n` in each copy: constant slice
        // lengths and indices, no loop-carried memory round trips on the recursion).
        macro_rules! orders {
            ($($n:literal)*) => {
                $(order::<M, WITH_DX, VAR_ORDER>($n, a2, a3, &params, &mut base, &mut vs, &mut work);)*
            };
        }
        const _: () = assert!(ORDER == 16);
        orders!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
        let h_free = step_size(&base, ln_tolerance);
        let remaining = 1.0 - s0;
        let last = h_free >= remaining * (1.0 - 1e-12);
        let h = if last { remaining } else { h_free };
        observer.step(&StepData {
            s0,
            h,
            base: &base,
            var: &vs,
        });
        for (v, b) in state.iter_mut().zip(&base) {
            *v = estrin(b, h);
        }
        for (v, col) in var.iter_mut().zip(&vs) {
            for (x, c) in v.iter_mut().zip(col) {
                *x = estrin_top(c, h, VAR_ORDER);
            }
        }
        if !state.iter().all(|v| v.is_finite()) {
            break;
        }
        if last {
            return Ok(End { base: state, var });
        }
        s0 += h;
    }
    Err(ElasticaError::OutOfRange {
        name: "load magnitude |a|",
        value: a.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        accepted: "loads the integrator resolves in at most 20 000 Taylor steps",
    })
}

/// Coefficient-major working copies of one step's series, stored in reverse
/// (`rev[ORDER - m]` holds order `m`) so that every Cauchy product is a forward dot
/// product of `base[K]` (or the columns' `dtheta`) with a slice of them.
struct Work<const M: usize> {
    /// `[s_, c]`.
    sc_rev: [[f64; 2]; NCOEF],
    /// `[mu2, c, s_, 0]`, `mu2 = a2 c + a3 s_`.
    mcs_rev: [[f64; 4]; NCOEF],
    /// `dtheta` of every column (forward order).
    dt: [[f64; M]; NCOEF],
}

/// Coefficients of order `n + 1` of the base and of the columns from those up to `n`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn order<const M: usize, const WITH_DX: bool, const VAR_ORDER: usize>(
    n: usize,
    a2: f64,
    a3: f64,
    params: &[usize; M],
    base: &mut [Series; 6],
    vs: &mut [[Series; 4]; M],
    work: &mut Work<M>,
) {
    let Work {
        sc_rev,
        mcs_rev,
        dt,
    } = work;
    let inv = INV[n];
    let (cn, sn, kn) = (base[C][n], base[S][n], base[K][n]);
    sc_rev[ORDER - n] = [sn, cn];
    let with_var = n < VAR_ORDER;
    if with_var {
        mcs_rev[ORDER - n] = [a2 * cn + a3 * sn, cn, sn, 0.0];
        for (d, col) in dt[n].iter_mut().zip(vs.iter()) {
            *d = col[DT][n];
        }
    }
    // (k * s_)_n and (k * c)_n on [s_, c] pairs. The latency of the coefficient
    // recursion is what limits the speed, so the terms are summed oldest first: term j
    // uses the coefficients of orders j and n - j, so the pairs (j, n - j) are added
    // from the middle out and the two terms with the newest coefficients (j = 0, n) last.
    let kk = &base[K][..=n];
    let rr = &sc_rev[ORDER - n..];
    let term = |j: usize| [kk[j] * rr[j][0], kk[j] * rr[j][1]];
    let pair = |j: usize| {
        let (a, b) = (term(j), term(n - j));
        [a[0] + b[0], a[1] + b[1]]
    };
    let (mut sum, top) = if n.is_multiple_of(2) {
        (term(n / 2), n / 2)
    } else {
        (pair(n / 2), n / 2)
    };
    for j in (0..top).rev() {
        let p = pair(j);
        sum = [sum[0] + p[0], sum[1] + p[1]];
    }
    let [ks, kc] = sum;
    base[X][n + 1] = cn * inv;
    base[Y][n + 1] = sn * inv;
    base[T][n + 1] = kn * inv;
    base[C][n + 1] = -ks * inv;
    base[S][n + 1] = kc * inv;
    base[K][n + 1] = (a3 * cn - a2 * sn) * inv;
    if !with_var {
        return;
    }
    // Per column: (mu2 * dtheta)_n, (c * dtheta)_n, (s_ * dtheta)_n, the newest
    // terms (j = 0 and j = n) last.
    let dd = &dt[..=n];
    let rr = &mcs_rev[ORDER - n..];
    let mut acc = [[0.0f64; 4]; M];
    let add = |d: &[f64; M], r: &[f64; 4], acc: &mut [[f64; 4]; M]| {
        for (a, &dj) in acc.iter_mut().zip(d) {
            a[0] += dj * r[0];
            a[1] += dj * r[1];
            if WITH_DX {
                a[2] += dj * r[2];
            }
        }
    };
    if n > 0 {
        for (d, r) in dd[1..n].iter().zip(&rr[1..n]) {
            add(d, r, &mut acc);
        }
        let mut newest = [[0.0f64; 4]; M];
        add(&dd[n], &rr[n], &mut newest);
        add(&dd[0], &rr[0], &mut newest);
        for (a, e) in acc.iter_mut().zip(&newest) {
            for l in 0..3 {
                a[l] += e[l];
            }
        }
    } else {
        add(&dd[0], &rr[0], &mut acc);
    }
    for ((col, &p), a) in vs.iter_mut().zip(params).zip(&acc) {
        let forcing = match p {
            2 => cn,
            1 => -sn,
            _ => 0.0,
        };
        col[DT][n + 1] = col[DK][n] * inv;
        col[DK][n + 1] = (forcing - a[0]) * inv;
        col[DX][n + 1] = -a[2] * inv;
        col[DY][n + 1] = a[1] * inv;
    }
}

/// Jorba-Zou step: `min over n in {ORDER-1, ORDER} of (tolerance / |x_n|)^(1/n)`, with
/// `|x_n|` the largest coefficient of `c`, `s_` and `k / (1 + |k0|)`, evaluated as
/// `exp(min (ln(tolerance) - ln |x_n|) / n)` (one `exp` and no division instead of two
/// `powf` on the integrator's critical path).
#[inline]
fn step_size(base: &[Series; 6], ln_tolerance: f64) -> f64 {
    let kscale = 1.0 / (1.0 + base[K][0].abs());
    let mut e = f64::INFINITY;
    for n in [ORDER - 1, ORDER] {
        let m = base[C][n]
            .abs()
            .max(base[S][n].abs())
            .max(base[K][n].abs() * kscale);
        if m > 0.0 {
            e = e.min((ln_tolerance - m.ln()) * INV[n - 1]);
        }
    }
    e.exp()
}

/// One recorded step of the base shape: `[x, y, theta, k]` series.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DenseStep {
    pub s0: f64,
    pub h: f64,
    pub series: [Series; 4],
}

/// Records the base polynomials (the dense output).
#[derive(Debug, Clone)]
pub(crate) struct Recorder {
    pub steps: Vec<DenseStep>,
}

impl Default for Recorder {
    /// Room for a typical integration (held solves take 20 to 30 steps), so that a
    /// solve allocates once instead of growing the vector step by step.
    fn default() -> Self {
        Recorder {
            steps: Vec::with_capacity(32),
        }
    }
}

impl<const M: usize> Observer<M> for Recorder {
    #[inline]
    fn step(&mut self, d: &StepData<'_, M>) {
        self.steps.push(DenseStep {
            s0: d.s0,
            h: d.h,
            series: [d.base[X], d.base[Y], d.base[T], d.base[K]],
        });
    }
}

/// One recorded step: start, length, base series, variation series.
pub(crate) type FullStep<const M: usize> = (f64, f64, [Series; 6], [[Series; 4]; M]);

/// Records base and variation polynomials (for stability and sensitivities).
#[derive(Debug, Clone)]
pub(crate) struct FullRecorder<const M: usize> {
    pub steps: Vec<FullStep<M>>,
}

impl<const M: usize> Observer<M> for FullRecorder<M> {
    fn step(&mut self, d: &StepData<'_, M>) {
        self.steps.push((d.s0, d.h, *d.base, *d.var));
    }
}
