//! The crate's one error type.

use beam::num::Num;
use thiserror::Error;

/// Most sample points a [`Sampler`](crate::Sampler) takes (2^24).
pub const MAX_SAMPLES: usize = 1 << 24;

/// Why a contact shape could not be computed. Every variant names the offending value
/// and says what would be accepted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ContactError {
    /// An input is NaN or infinite.
    #[error("{name} = {} is not a finite number: give a finite value", Num(*.value))]
    NonFinite {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The object length (or surface radius) is zero or negative.
    #[error("{name} = {} must be greater than 0", Num(*.value))]
    NonPositive {
        /// Which input (`length` or `radius`).
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// `|phi| >= pi/2`.
    #[error(
        "phi = {} rad is out of range: the models are graphs over the local x axis and \
         need |phi| < pi/2; use a smaller |phi|",
        Num(*.phi)
    )]
    SlopeOutOfRange {
        /// The end angle given.
        phi: f64,
    },
    /// `|delta| >= length` for an inextensible object.
    #[error(
        "delta = {} is unreachable for an inextensible object of length {}: \
         |delta| must be below the length; reduce |delta| or make the object extensible",
        Num(*.delta), Num(*.length)
    )]
    DeflectionUnreachable {
        /// The end deflection given.
        delta: f64,
        /// The object's arc length.
        length: f64,
    },
    /// A size beyond what double precision handles.
    #[error(
        "the shape's size ({size:e}) is outside [1e-100, 1e100]; rescale the scene so \
         lengths, deflections and support coordinates stay within that range"
    )]
    OutOfScale {
        /// The offending size.
        size: f64,
    },
    /// A roller support outside the open interval `(0, L)`.
    #[error(
        "support {index} at x = {} is outside the span: supports need 0 < x < L = {} \
         in the local frame (x along the clamped tangent)",
        Num(*.x), Num(*.span)
    )]
    SupportOutsideSpan {
        /// Index in the sorted support list.
        index: usize,
        /// Its local x.
        x: f64,
        /// The span `L` (for an inextensible object: the length, an upper bound of `L`).
        span: f64,
    },
    /// Two supports at the same x.
    #[error(
        "two supports at the same x = {}: a graph passes a vertical line once; give each \
         support its own x (merge duplicates)",
        Num(*.x)
    )]
    DuplicateSupport {
        /// The repeated x.
        x: f64,
    },
    /// Two supports (or a support and an end) closer than the model resolves.
    #[error(
        "support at x = {} is {gap:e} from {neighbour} at x = {}: the model \
         needs at least {min_gap:e} (relative {relative:e} of the span); move it away or \
         drop it",
        Num(*.x), Num(*.neighbour_x)
    )]
    SupportsTooClose {
        /// The support's x.
        x: f64,
        /// What it is too close to ("the clamp", "the free end", "another support").
        neighbour: &'static str,
        /// The neighbour's x.
        neighbour_x: f64,
        /// Their distance.
        gap: f64,
        /// The least distance accepted.
        min_gap: f64,
        /// `min_gap / L`.
        relative: f64,
    },
    /// The Fourier family needs at least one support.
    #[error(
        "the Fourier (Eq. 21) family needs at least one support: with none, its moment \
         a1 sin + a2 cos integrates to zero over the span, so it can only reach tan(phi) = 0 \
         and even then not uniquely; add a support or use the spline family (whose free \
         curve is the cubic)"
    )]
    NoSupports,
    /// The linear system is numerically singular.
    #[error(
        "the support system is ill-conditioned (reciprocal condition number {rcond:e}, \
         least accepted {min_rcond:e}): the supports are too close to each other, to an \
         end, or (Fourier family) in a configuration the family cannot resolve; move them"
    )]
    IllConditioned {
        /// Estimated reciprocal 1-norm condition number of the column-scaled system.
        rcond: f64,
        /// Threshold.
        min_rcond: f64,
    },
    /// Fewer than two sample points asked for.
    #[error("samples = {0} is too few: a curve needs at least 2 sample points")]
    TooFewSamples(usize),
    /// More sample points than the sampler accepts.
    #[error("samples = {0} is too many: at most {max} sample points", max = MAX_SAMPLES)]
    TooManySamples(usize),
    /// A segment index past the last segment.
    #[error("segment {segment} does not exist: the shape has segments 0..={last}")]
    NoSuchSegment {
        /// The index asked for.
        segment: usize,
        /// The last segment's index (the number of supports).
        last: usize,
    },
    /// Inextensible: no span keeps every support before the free end.
    #[error(
        "no span L > {} (the last support's x) gives arc length {}: the \
         curve through the supports is already longer than the object, so the solved span \
         would leave a support beyond the free end; shorten the supports' reach, change \
         delta/phi, or make the object extensible",
        Num(*.last_support), Num(*.length)
    )]
    SpanUnreachable {
        /// The largest support x.
        last_support: f64,
        /// The object's arc length.
        length: f64,
    },
    /// Inextensible on a surface: no span gives the object's arc length.
    #[error(
        "no span gives arc length {} with these end conditions on the surface (the \
         wrapped and free parts are longer than the object at every admissible span); \
         change delta/phi, the surface, or make the object extensible",
        Num(*.length)
    )]
    SurfaceSpanUnreachable {
        /// The object's arc length.
        length: f64,
    },
    /// The span solve did not converge (never observed).
    #[error(
        "the span solve did not converge in {iterations} iterations (residual {residual:e}); \
         please report this input"
    )]
    SpanSolveFailed {
        /// Iterations used.
        iterations: usize,
        /// Last arc-length residual.
        residual: f64,
    },
    /// One obstacle side per support is needed.
    #[error("{sides} obstacle sides given for {supports} supports: give exactly one per support")]
    SideCountMismatch {
        /// Number of supports.
        supports: usize,
        /// Number of sides given.
        sides: usize,
    },
    /// Surface contact: the free end lies inside the obstacle.
    #[error(
        "the free end (L = {}, delta = {}) is inside the surface's obstacle: with \
         the obstacle {side}, the end must lie on the free side; flip the side or move the end",
        Num(*.span), Num(*.delta)
    )]
    EndInsideObstacle {
        /// The span.
        span: f64,
        /// The end deflection.
        delta: f64,
        /// "below" or "above".
        side: &'static str,
    },
    /// A forced tangent point outside the admissible range.
    #[error(
        "contact point x_B = {} is outside [0, {}]: it must leave a free \
         span and, on a circle, a wrap angle below the maximum",
        Num(*.x_b), Num(*.max_contact)
    )]
    ContactOutOfRange {
        /// The x_B given.
        x_b: f64,
        /// The largest admissible x_B.
        max_contact: f64,
    },
    /// Surface contact: no tangent point keeps the object on the free side.
    #[error(
        "no tangent point B in [0, {}] keeps the object on the free side of the \
         surface for delta = {}, tan(phi) = {}: the end conditions would press \
         the object into the obstacle; change delta/phi or the surface",
        Num(*.max_contact), Num(*.delta), Num(*.slope)
    )]
    NoFeasibleContact {
        /// Largest contact abscissa tried.
        max_contact: f64,
        /// End deflection.
        delta: f64,
        /// End slope.
        slope: f64,
    },
    /// Peg contact: the peg's outline has no part between the ends of the span.
    #[error(
        "the peg at local x = {} (half-width {}) has no point between the ends of the span \
         {} (a contact must keep 2 % of the span from the clamp and the free end): move \
         the peg or the object",
        Num(*.x), Num(*.radius), Num(*.span)
    )]
    PegOutOfReach {
        /// The peg centre's local x.
        x: f64,
        /// Its radius (with the object's half-thickness).
        radius: f64,
        /// The span.
        span: f64,
    },
    /// A polygon peg whose corners are not a strictly convex counter-clockwise polygon of
    /// 3 to [`crate::MAX_CORE_VERTICES`] corners.
    #[error(
        "a polygon peg needs 3 to 8 corners forming a strictly convex polygon in \
         counter-clockwise order ({corners} corners given)"
    )]
    PegCorners {
        /// How many corners were given.
        corners: usize,
    },
    /// Peg contact: no point of the peg's circle in `[lo, hi]` has the curve through it
    /// tangent to the circle.
    #[error(
        "no point of the peg's outline with local x in [{}, {}] has the curve through \
         it tangent to the outline: the object cannot rest on it with these end conditions",
        Num(*.lo), Num(*.hi)
    )]
    NoTangentPoint {
        /// Smallest contact abscissa tried.
        lo: f64,
        /// Largest contact abscissa tried.
        hi: f64,
    },
}
