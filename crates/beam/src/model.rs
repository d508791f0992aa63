//! The two analytic shape families and their dimensionless basis functions.
//!
//! Both models write the deflection as `v(x) = delta * f1(u) + s * L * f2(u)` with
//! `u = x / L` and `s = tan(phi)`, where `f1` carries the end deflection and `f2` the end
//! slope: `f1(0) = f1'(0) = 0, f1(1) = 1, f1'(1) = 0` and
//! `f2(0) = f2'(0) = 0, f2(1) = 0, f2'(1) = 1` (primes are d/du). Everything the solver
//! needs (points, slope, curvature, quadrature tables) is built from these six functions.
//!
//! The Koh-Liu family has one more member that meets all four end conditions at zero:
//! the null-space shape `w(u) = 1 - cos(2 pi u)` (`w(0) = w'(0) = w(1) = w'(1) = 0`), the
//! `cos` term of the moment `a0 + a1 sin(2 pi u) + a2 cos(2 pi u)` of the paper's Eq. 13.
//! [`BeamModel::null_space`] gives it; the cubic has none.

use std::f64::consts::{PI, TAU};
use std::fmt;
use std::str::FromStr;

/// Which closed-form shape the object takes for given end conditions.
///
/// * `KohLiu`: the paper's optimal beam, Eq. (18) (Eq. 13 with `lambda* = 0`): the
///   bending moment is `a0 + a1 sin(2 pi x / L)`. Optimal only within that Fourier family
///   (ERRATA item 3).
/// * `Cubic`: `v = a x^2 + b x^3`, the exact minimiser of the small-deflection energy
///   `integral of v''^2` under the same four end conditions (the closed form of Eq. 32).
///
/// With the `serde` feature it (de)serialises by its [name](BeamModel::name).
///
/// # Example
/// ```
/// use beam::BeamModel;
/// let model: BeamModel = "koh-liu".parse().unwrap();
/// assert_eq!(model, BeamModel::KohLiu);
/// assert_eq!(BeamModel::Cubic.to_string(), "cubic");
/// let b = model.basis(1.0);
/// assert_eq!((b.deflection[1], b.slope[1]), (0.0, 1.0)); // f1'(1) = 0, f2'(1) = 1
/// assert!("spline".parse::<BeamModel>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum BeamModel {
    /// Koh and Liu's optimal beam (Eq. 18): `f1 = u - sin(2 pi u) / (2 pi)`,
    /// `f2 = u^2 / 2 - u / 2 + sin(2 pi u) / (4 pi)`.
    #[default]
    KohLiu,
    /// The small-deflection cubic: `f1 = 3u^2 - 2u^3`, `f2 = u^3 - u^2`.
    Cubic,
}

/// Values of the two basis functions and their first two u-derivatives at one `u`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Basis {
    /// `[f1, f1', f1'']`
    pub deflection: [f64; 3],
    /// `[f2, f2', f2'']`
    pub slope: [f64; 3],
}

impl BeamModel {
    /// Every model, in the order the command line lists them.
    pub const ALL: [BeamModel; 2] = [BeamModel::KohLiu, BeamModel::Cubic];

    /// The name used in scene files and on the command line: `"koh-liu"` or `"cubic"`.
    pub fn name(self) -> &'static str {
        match self {
            BeamModel::KohLiu => "koh-liu",
            BeamModel::Cubic => "cubic",
        }
    }

    /// Basis functions at `u` in `[0, 1]`.
    ///
    /// Koh-Liu (derived from `v'' = a0 + a1 sin(2 pi u)` and the four end conditions):
    /// `f1 = u - sin(2 pi u) / (2 pi)`, `f2 = u^2 / 2 - u / 2 + sin(2 pi u) / (4 pi)`.
    /// Cubic: `f1 = 3u^2 - 2u^3`, `f2 = u^3 - u^2`.
    #[inline]
    pub fn basis(self, u: f64) -> Basis {
        match self {
            BeamModel::KohLiu => {
                let (sin, cos) = (TAU * u).sin_cos();
                Basis {
                    deflection: [u - sin / TAU, 1.0 - cos, TAU * sin],
                    slope: [
                        0.5 * u * u - 0.5 * u + sin / (2.0 * TAU),
                        u - 0.5 + 0.5 * cos,
                        1.0 - PI * sin,
                    ],
                }
            }
            BeamModel::Cubic => Basis {
                deflection: [u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u), 6.0 - 12.0 * u],
                slope: [u * u * (u - 1.0), u * (3.0 * u - 2.0), 6.0 * u - 2.0],
            },
        }
    }

    /// `[f1''', f2''']` at `u` (the shear of the small-deflection beam).
    pub fn third_derivatives(self, u: f64) -> [f64; 2] {
        match self {
            BeamModel::KohLiu => {
                let cos = (TAU * u).cos();
                [TAU * TAU * cos, -0.5 * TAU * TAU * cos]
            }
            BeamModel::Cubic => [-12.0, 6.0],
        }
    }

    /// `[w, w', w'']` at `u` of the null-space shape: Koh-Liu `w = 1 - cos(2 pi u)`
    /// (`w' = 2 pi sin(2 pi u)`, `w'' = (2 pi)^2 cos(2 pi u)`), zero in value and slope at
    /// both ends, so that `v + lambda L w` meets the same end conditions for every
    /// `lambda`; the cubic has no such term (all zero).
    #[inline]
    pub fn null_space(self, u: f64) -> [f64; 3] {
        match self {
            BeamModel::KohLiu => {
                let (sin, cos) = (TAU * u).sin_cos();
                [1.0 - cos, TAU * sin, TAU * TAU * cos]
            }
            BeamModel::Cubic => [0.0; 3],
        }
    }

    /// Upper bounds of `max |f2|` and of `integral_0^1 |f2'| du` over `[0, 1]` (`max |f1|`
    /// and `integral |f1'|` are 1 for both models: `f1` rises monotonically from 0 to 1).
    /// Cubic: `f2 = u^3 - u^2` reaches -4/27 at u = 2/3, so `integral |f2'| = 8/27`. Koh-Liu:
    /// measured by dense sampling and rounded up (this crate's tests check both).
    pub fn slope_basis_bounds(self) -> (f64, f64) {
        match self {
            BeamModel::KohLiu => (0.181, 0.366),
            BeamModel::Cubic => (0.148_15, 0.296_3),
        }
    }

    /// `max over u in [0, 1] of |f1'(u)|` (Koh-Liu: `1 - cos` peaks at 2; cubic:
    /// `6u(1 - u)` peaks at 1.5). `max |f2'|` is 1 for both (at `u = 1`).
    pub fn max_deflection_basis_slope(self) -> f64 {
        match self {
            BeamModel::KohLiu => 2.0,
            BeamModel::Cubic => 1.5,
        }
    }

    /// `max over u in [0, 1] of |d f1''(u) + s f2''(u)|`: how fast the slope `v'` of a
    /// shape with `d = delta / L`, `s = tan(phi)` changes per unit `u`, in closed form
    /// (Koh-Liu: `s + pi (2d - s) sin(2 pi u)`; cubic: linear in u, extreme at the ends).
    /// It sets how finely the quadrature must resolve the curve.
    #[inline]
    pub fn max_slope_rate(self, d: f64, s: f64) -> f64 {
        match self {
            BeamModel::KohLiu => s.abs() + PI * (2.0 * d - s).abs(),
            BeamModel::Cubic => (6.0 * d - 2.0 * s).abs().max((4.0 * s - 6.0 * d).abs()),
        }
    }

    /// `max over u of |w''(u)|` of the null-space shape (`(2 pi)^2` for Koh-Liu, 0 for the
    /// cubic): what a null-space amplitude `lambda` adds to [`BeamModel::max_slope_rate`].
    pub fn max_null_space_rate(self) -> f64 {
        match self {
            BeamModel::KohLiu => TAU * TAU,
            BeamModel::Cubic => 0.0,
        }
    }
}

impl fmt::Display for BeamModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error for a model name that is not one of [`BeamModel::ALL`] (the name given).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown beam model '{0}': use \"koh-liu\" or \"cubic\"")]
pub struct UnknownModel(pub String);

impl FromStr for BeamModel {
    type Err = UnknownModel;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        BeamModel::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownModel(s.to_string()))
    }
}

/// How a tangent angle becomes the graph's end slope `v'(L)`.
///
/// # Example
/// ```
/// use beam::SlopeConvention;
/// assert_eq!(SlopeConvention::Angle.slope(0.5), 0.5);
/// assert_eq!(SlopeConvention::Tangent.slope(0.5), 0.5_f64.tan());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SlopeConvention {
    /// `v'(L) = tan(phi)`: the true slope (beamplan's convention).
    #[default]
    Tangent,
    /// `v'(L) = phi`: the angle used as the slope (the paper's small-angle reading).
    Angle,
}

impl SlopeConvention {
    /// The end slope `v'(L)` for the end angle `phi` (radians).
    pub fn slope(self, phi: f64) -> f64 {
        match self {
            SlopeConvention::Tangent => phi.tan(),
            SlopeConvention::Angle => phi,
        }
    }
}
