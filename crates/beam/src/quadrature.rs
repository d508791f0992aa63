//! Gauss-Legendre quadrature: the one node and weight computation of the workspace, the
//! 16-node unit rule, composite rules over equal panels, and the per-model tables the span
//! solve and the energies use.
//!
//! The integrands (arc length, curvature energy) are smooth but, for strongly bent
//! shapes, have complex singularities close to `[0, 1]` at a distance of about
//! `1 / max|w'|` (w the slope). A composite rule of `2^level` panels of
//! [`NODES_PER_PANEL`] nodes keeps the error near machine precision as long as a panel is
//! short against that distance; [`arc_length_level`] and [`energy_level`] pick the level.
//!
//! Every rule here is built from [`gauss_legendre`]: the unit rule maps its nodes `xi` to
//! `(1 + xi) / 2` and halves its weights (both exact operations), and a composite rule
//! scales the unit rule's nodes and weights by the panel width.

use std::sync::LazyLock;

use crate::model::BeamModel;

/// Gauss-Legendre nodes per panel.
pub const NODES_PER_PANEL: usize = 16;
/// The finest composite rule has `2^MAX_LEVEL` panels.
pub const MAX_LEVEL: usize = 8;
/// Largest slope rate `max|w'|` per panel that keeps the arc length near 1e-14
/// (calibrated by beamplan's `examples/quadrature_calibration.rs` against the finest
/// rule, checked by its `tests/beam_models.rs` against an independent adaptive rule).
const ARC_RATE_PER_PANEL: f64 = 2.4;
/// The same for the curvature energy.
const ENERGY_RATE_PER_PANEL: f64 = 1.4;

/// Nodes and weights of the n-point Gauss-Legendre rule on `[-1, 1]` (nodes increasing),
/// by Newton's method on the three-term Legendre recurrence from Tricomi's estimate of
/// each node (nodes accurate to a few ulp).
///
/// # Example
/// ```
/// let (nodes, weights) = beam::quadrature::gauss_legendre(5);
/// // Exact for polynomials of degree 2n - 1 = 9.
/// let integral: f64 = nodes.iter().zip(&weights).map(|(x, w)| w * x.powi(8)).sum();
/// assert!((integral - 2.0 / 9.0).abs() < 1e-15);
/// ```
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (p, derivative) = legendre(n, x);
            let step = p / derivative;
            x -= step;
            if step.abs() <= 1e-16 {
                break;
            }
        }
        let d = legendre(n, x).1;
        let w = 2.0 / ((1.0 - x * x) * d * d);
        nodes[i] = -x;
        nodes[n - 1 - i] = x;
        weights[i] = w;
        weights[n - 1 - i] = w;
    }
    (nodes, weights)
}

/// `(P_n(x), P_n'(x))` for `|x| < 1` and `n >= 1`: the recurrence
/// `j P_j = (2j - 1) x P_{j-1} - (j - 1) P_{j-2}` and
/// `P_n' = n (x P_n - P_{n-1}) / (x^2 - 1)`.
///
/// # Example
/// ```
/// let (p, dp) = beam::quadrature::legendre(2, 0.5);
/// assert!((p - (-0.125)).abs() < 1e-16 && (dp - 1.5).abs() < 1e-15); // P2 = (3x^2 - 1) / 2
/// ```
pub fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p_prev, mut p) = (1.0, x);
    for j in 2..=n {
        let j = j as f64;
        let next = ((2.0 * j - 1.0) * x * p - (j - 1.0) * p_prev) / j;
        p_prev = p;
        p = next;
    }
    (p, n as f64 * (x * p - p_prev) / (x * x - 1.0))
}

static PANEL: LazyLock<(Vec<f64>, Vec<f64>)> = LazyLock::new(|| gauss_legendre(NODES_PER_PANEL));

/// The 16-node rule on `[0, 1]`: nodes `(1 + xi) / 2`, weights halved (summing to 1).
static UNIT: LazyLock<([f64; NODES_PER_PANEL], [f64; NODES_PER_PANEL])> = LazyLock::new(|| {
    let (x, w) = &*PANEL;
    let mut nodes = [0.0; NODES_PER_PANEL];
    let mut weights = [0.0; NODES_PER_PANEL];
    for i in 0..NODES_PER_PANEL {
        nodes[i] = 0.5 * (1.0 + x[i]);
        weights[i] = 0.5 * w[i];
    }
    (nodes, weights)
});

/// The one-panel rule on `[-1, 1]`: `(nodes, weights)` of [`gauss_legendre`]`(16)`.
pub fn panel_rule() -> (&'static [f64], &'static [f64]) {
    (&PANEL.0, &PANEL.1)
}

/// The 16-node rule on `[0, 1]`: `(nodes, weights)`, nodes increasing and symmetric about
/// 1/2, weights summing to 1.
pub fn unit_rule() -> (
    &'static [f64; NODES_PER_PANEL],
    &'static [f64; NODES_PER_PANEL],
) {
    (&UNIT.0, &UNIT.1)
}

/// Calls `f(x, w)` for every node `x` and weight `w` of the composite 16-node rule with
/// `panels` equal panels on `[a, b]`: on panel `p`, `x = (a + h p) + h x_k` and
/// `w = h w_k` for the unit rule's `(x_k, w_k)` and `h = (b - a) / panels`. Summing
/// `w f(x)` in this order is one running sum (see [`integrate`] for per-panel sums).
///
/// # Example
/// ```
/// let mut sum = 0.0;
/// beam::quadrature::for_each_node(0.0, 2.0, 3, |x, w| sum += w * x * x);
/// assert!((sum - 8.0 / 3.0).abs() < 1e-15);
/// ```
#[inline]
pub fn for_each_node(a: f64, b: f64, panels: usize, mut f: impl FnMut(f64, f64)) {
    let (x, w) = unit_rule();
    let h = (b - a) / panels as f64;
    for p in 0..panels {
        let start = a + h * p as f64;
        for (&x, &w) in x.iter().zip(w) {
            f(start + h * x, h * w);
        }
    }
}

/// `integral_a^b f` by the composite 16-node rule with `panels` equal panels (at least
/// one): the nodes of [`for_each_node`], each panel's weighted sum `sum w_k f(x)` scaled
/// by `h` and added to the total (a fixed order: the same bits on every machine).
///
/// # Example
/// ```
/// let p = beam::quadrature::integrate(0.0, 1.0, 1, |x| x.powi(31));
/// assert!((p - 1.0 / 32.0).abs() < 1e-15);
/// ```
#[inline]
pub fn integrate(a: f64, b: f64, panels: usize, mut f: impl FnMut(f64) -> f64) -> f64 {
    let (nodes, weights) = unit_rule();
    let h = (b - a) / panels as f64;
    let mut total = 0.0;
    for p in 0..panels {
        let start = a + h * p as f64;
        let mut sum = 0.0;
        for (&x, &w) in nodes.iter().zip(weights) {
            sum += w * f(start + h * x);
        }
        total += h * sum;
    }
    total
}

/// A composite rule on `[0, 1]` with the model's basis derivatives at its nodes (panel
/// `p` of `2^level`: nodes `h (p + x_k)`, weights `h w_k`, `h = 2^-level`).
#[derive(Debug, Clone)]
pub struct Rule {
    /// The weights (summing to 1).
    pub weights: Vec<f64>,
    /// `f1'(u_k)`
    pub d1: Vec<f64>,
    /// `f2'(u_k)`
    pub d2: Vec<f64>,
    /// `f1''(u_k)`
    pub dd1: Vec<f64>,
    /// `f2''(u_k)`
    pub dd2: Vec<f64>,
}

/// The model's basis derivatives at one node: `f1', f2', f1'', f2''`.
#[derive(Debug, Clone, Copy)]
pub struct Node {
    /// `f1'`
    pub d1: f64,
    /// `f2'`
    pub d2: f64,
    /// `f1''`
    pub dd1: f64,
    /// `f2''`
    pub dd2: f64,
}

impl Rule {
    /// `(sum w_k a(node_k), sum w_k b(node_k))` for `f(node) = (a, b)`.
    ///
    /// Four interleaved partial sums in a fixed order, so that the loop vectorises and the
    /// result is the same on every machine.
    ///
    /// # Example
    /// ```
    /// use beam::{BeamModel, quadrature};
    /// let rule = quadrature::rule(BeamModel::Cubic, 0);
    /// // integral of f1' = f1(1) - f1(0) = 1, of f2' = 0.
    /// let (a, b) = rule.integrate2(|n| (n.d1, n.d2));
    /// assert!((a - 1.0).abs() < 1e-15 && b.abs() < 1e-15);
    /// ```
    #[inline(always)]
    pub fn integrate2(&self, f: impl Fn(Node) -> (f64, f64)) -> (f64, f64) {
        let mut a = [0.0; 4];
        let mut b = [0.0; 4];
        let lanes = self
            .weights
            .chunks_exact(4)
            .zip(self.d1.chunks_exact(4))
            .zip(self.d2.chunks_exact(4))
            .zip(self.dd1.chunks_exact(4).zip(self.dd2.chunks_exact(4)));
        for (((w, d1), d2), (dd1, dd2)) in lanes {
            for j in 0..4 {
                let (x, y) = f(Node {
                    d1: d1[j],
                    d2: d2[j],
                    dd1: dd1[j],
                    dd2: dd2[j],
                });
                a[j] += w[j] * x;
                b[j] += w[j] * y;
            }
        }
        ((a[0] + a[1]) + (a[2] + a[3]), (b[0] + b[1]) + (b[2] + b[3]))
    }

    /// `sum w_k f(node_k)`, as [`Rule::integrate2`].
    #[inline(always)]
    pub fn integrate(&self, f: impl Fn(Node) -> f64) -> f64 {
        self.integrate2(|node| (f(node), 0.0)).0
    }

    fn new(model: BeamModel, panels: usize) -> Rule {
        let (xi, w) = unit_rule();
        let n = panels * NODES_PER_PANEL;
        let mut rule = Rule {
            weights: Vec::with_capacity(n),
            d1: Vec::with_capacity(n),
            d2: Vec::with_capacity(n),
            dd1: Vec::with_capacity(n),
            dd2: Vec::with_capacity(n),
        };
        let h = 1.0 / panels as f64;
        for p in 0..panels {
            for (&xi, &w) in xi.iter().zip(w) {
                let u = h * (p as f64 + xi);
                let b = model.basis(u);
                rule.weights.push(h * w);
                rule.d1.push(b.deflection[1]);
                rule.d2.push(b.slope[1]);
                rule.dd1.push(b.deflection[2]);
                rule.dd2.push(b.slope[2]);
            }
        }
        rule
    }
}

struct ModelRules {
    levels: Vec<Rule>,
    /// `[int f1'^2, int f1' f2', int f2'^2]` over `[0, 1]`.
    slope_gram: [f64; 3],
}

fn build(model: BeamModel) -> ModelRules {
    let levels: Vec<Rule> = (0..=MAX_LEVEL).map(|l| Rule::new(model, 1 << l)).collect();
    let r = &levels[0];
    let slope_gram = [
        r.integrate(|n| n.d1 * n.d1),
        r.integrate(|n| n.d1 * n.d2),
        r.integrate(|n| n.d2 * n.d2),
    ];
    ModelRules { levels, slope_gram }
}

static KOH_LIU: LazyLock<ModelRules> = LazyLock::new(|| build(BeamModel::KohLiu));
static CUBIC: LazyLock<ModelRules> = LazyLock::new(|| build(BeamModel::Cubic));

fn rules(model: BeamModel) -> &'static ModelRules {
    match model {
        BeamModel::KohLiu => &KOH_LIU,
        BeamModel::Cubic => &CUBIC,
    }
}

/// The model's composite rule with `2^level` panels (levels above `MAX_LEVEL` give the
/// finest rule). The first call for a model builds all its levels.
pub fn rule(model: BeamModel, level: usize) -> &'static Rule {
    &rules(model).levels[level.min(MAX_LEVEL)]
}

/// `[int f1'^2, int f1' f2', int f2'^2]` over `[0, 1]`: the small-slope arc length.
pub fn slope_gram(model: BeamModel) -> [f64; 3] {
    rules(model).slope_gram
}

/// The level whose rule integrates the arc length to about 1e-14 (relative) for a slope
/// changing at most at `rate = max|w'|` per unit u: one panel per 2.4 units of rate, and
/// at least two panels above rate 1.2 (the ends need them).
///
/// # Example
/// ```
/// use beam::quadrature::{MAX_LEVEL, arc_length_level};
/// assert_eq!(arc_length_level(1.0), 0);
/// assert_eq!(arc_length_level(2.0), 1);
/// assert_eq!(arc_length_level(10.0), 3); // 10 / 2.4 = 4.2 panels: 8
/// assert_eq!(arc_length_level(1e9), MAX_LEVEL);
/// ```
pub fn arc_length_level(rate: f64) -> usize {
    let level = level_for(rate / ARC_RATE_PER_PANEL);
    if rate > 1.2 { level.max(1) } else { level }
}

/// As [`arc_length_level`] for the curvature energy, whose integrand
/// `v''^2 / (1 + v'^2)^(5/2)` needs about one level more: one panel per 1.4 units of
/// rate, at least two panels.
pub fn energy_level(rate: f64) -> usize {
    level_for(rate / ENERGY_RATE_PER_PANEL).max(1)
}

/// The smallest level with at least `panels` panels (capped at `MAX_LEVEL`).
fn level_for(panels: f64) -> usize {
    if panels <= 1.0 {
        0
    } else if panels >= (1u64 << MAX_LEVEL) as f64 {
        MAX_LEVEL
    } else {
        (panels.ceil() as u64).next_power_of_two().trailing_zeros() as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rules integrate polynomials up to degree 2n - 1 exactly (to rounding), and the
    /// unit and composite forms agree with the rule on `[-1, 1]`.
    #[test]
    fn rules_are_exact_for_polynomials() {
        for n in [1, 2, 5, 10, 16, 31] {
            let (x, w) = gauss_legendre(n);
            assert!(
                x.windows(2).all(|p| p[0] < p[1]),
                "{n}: nodes not increasing"
            );
            for degree in 0..2 * n {
                let sum: f64 = x
                    .iter()
                    .zip(&w)
                    .map(|(x, w)| w * x.powi(degree as i32))
                    .sum();
                let exact = if degree % 2 == 1 {
                    0.0
                } else {
                    2.0 / (degree as f64 + 1.0)
                };
                assert!(
                    (sum - exact).abs() < 4e-15,
                    "{n}, x^{degree}: {sum} vs {exact}"
                );
            }
        }
        let (nodes, weights) = unit_rule();
        assert!((weights.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        for i in 0..NODES_PER_PANEL {
            assert!((nodes[i] + nodes[NODES_PER_PANEL - 1 - i] - 1.0).abs() <= f64::EPSILON);
        }
        let t = integrate(0.0, 1.0, 1, |x| (std::f64::consts::TAU * x).sin().powi(2));
        assert!((t - 0.5).abs() < 1e-15);
        let e = integrate(0.0, 1.0, 4, f64::sin);
        assert!((e - (1.0 - 1.0_f64.cos())).abs() < 1e-15);
        let mut running = 0.0;
        for_each_node(0.5, 2.0, 7, |x, w| running += w * x.exp());
        assert!((running - (2.0_f64.exp() - 0.5_f64.exp())).abs() < 1e-14);
    }

    /// The unit rule is the rule on `[-1, 1]` mapped by `(1 + xi) / 2` with halved weights
    /// (bit for bit), and a model's composite rule has its nodes at `h (p + x_k)` and the
    /// model's basis there.
    #[test]
    fn unit_and_model_rules_come_from_the_one_rule() {
        let (xi, wi) = panel_rule();
        let (x, w) = unit_rule();
        for k in 0..NODES_PER_PANEL {
            assert_eq!(x[k].to_bits(), (0.5 * (1.0 + xi[k])).to_bits());
            assert_eq!(w[k].to_bits(), (0.5 * wi[k]).to_bits());
        }
        for model in BeamModel::ALL {
            for level in 0..=MAX_LEVEL {
                let r = rule(model, level);
                let panels = 1 << level;
                assert_eq!(r.weights.len(), panels * NODES_PER_PANEL);
                assert!((r.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
                let h = 1.0 / panels as f64;
                let k = r.weights.len() / 2 + 3;
                let u = h * ((k / NODES_PER_PANEL) as f64 + x[k % NODES_PER_PANEL]);
                let b = model.basis(u);
                assert_eq!(
                    [r.d1[k], r.d2[k], r.dd1[k], r.dd2[k]],
                    [b.deflection[1], b.slope[1], b.deflection[2], b.slope[2]]
                );
            }
            // integral of f1'^2 etc. by a fine independent composite rule.
            let gram = slope_gram(model);
            let fine = |f: &dyn Fn(f64) -> f64| integrate(0.0, 1.0, 64, f);
            let b = |u: f64| model.basis(u);
            let expect = [
                fine(&|u| b(u).deflection[1].powi(2)),
                fine(&|u| b(u).deflection[1] * b(u).slope[1]),
                fine(&|u| b(u).slope[1].powi(2)),
            ];
            for (g, e) in gram.iter().zip(expect) {
                assert!((g - e).abs() < 1e-14, "{model}: {g} vs {e}");
            }
        }
        assert!(std::ptr::eq(
            rule(BeamModel::KohLiu, 99),
            rule(BeamModel::KohLiu, MAX_LEVEL)
        ));
    }

    #[test]
    fn levels_grow_with_the_rate() {
        assert_eq!(arc_length_level(0.0), 0);
        assert_eq!(arc_length_level(1.3), 1);
        assert_eq!(arc_length_level(4.8), 1);
        assert_eq!(arc_length_level(4.9), 2);
        assert_eq!(energy_level(0.0), 1);
        assert_eq!(energy_level(5.0), 2);
        assert_eq!(energy_level(f64::INFINITY), MAX_LEVEL);
        let mut last = 0;
        for i in 0..2000 {
            let level = arc_length_level(i as f64 * 0.37);
            assert!(level >= last);
            last = level;
        }
    }
}
