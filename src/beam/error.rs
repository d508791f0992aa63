use thiserror::Error;

/// Why a shape could not be computed. Every variant names the offending value and says
/// what would be accepted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ShapeError {
    #[error("{name} = {value} is not a finite number: give a finite value")]
    NonFinite { name: &'static str, value: f64 },
    #[error("length = {0} must be greater than 0")]
    NonPositiveLength(f64),
    #[error(
        "phi = {phi} rad is out of range: beam models need |phi| < pi/2 (the free end's \
         tangent may not turn back past the vertical); use a smaller |phi|"
    )]
    SlopeOutOfRange { phi: f64 },
    #[error(
        "delta = {delta} is unreachable for an inextensible object of length {length}: the \
         free end can deflect at most |delta| < length; reduce |delta| or make the object \
         extensible"
    )]
    DeflectionUnreachable { delta: f64, length: f64 },
    #[error(
        "the shape's size ({size:e}) is beyond what double precision can integrate; rescale \
         so lengths and deflections stay between 1e-100 and 1e100"
    )]
    OutOfScale { size: f64 },
    #[error("samples = {0} is too few: a curve needs at least 2 sample points")]
    TooFewSamples(usize),
    #[error(
        "the span solve for delta = {delta}, phi = {phi} did not converge in {iterations} \
         iterations (residual {residual:e}); please report this input"
    )]
    SpanSolveFailed {
        delta: f64,
        phi: f64,
        iterations: usize,
        residual: f64,
    },
    #[error(
        "the elastica is an inextensible rod: set `extensible = false` (or drop --extensible), or use a beam model"
    )]
    ExtensibleElastica,
    #[error("{0}")]
    Elastica(Box<elastica::ElasticaError>),
    #[error(
        "polyline points {index} and {next} coincide: the turning angle there is undefined",
        next = index + 1
    )]
    DegeneratePolyline { index: usize },
    #[error(
        "the equilibrium is unstable (a conjugate point at arc length {conjugate_point:.6}): \
         the object would snap to another shape; choose other end conditions (or, for an \
         object held at one end, drop require_stable)"
    )]
    Unstable { conjugate_point: f64 },
    #[error(
        "the curve touches itself: its parts at arc lengths {first:.6} and {second:.6} come \
         {distance:.6} apart, within twice the radius {radius}; choose end conditions that \
         keep the loop open, or drop forbid_self_contact"
    )]
    SelfContact {
        first: f64,
        second: f64,
        distance: f64,
        radius: f64,
    },
    #[error("the robot's chain: {0}")]
    Chain(String),
    #[error(
        "the robot's joint {joint} bends {angle:.6} rad, beyond its limit of {limit} rad: \
         choose a gentler deformation, more modules or a wider joint_limit"
    )]
    JointLimit {
        joint: usize,
        angle: f64,
        limit: f64,
    },
    #[error(
        "motions of {model} cannot be certified (no displacement bound is derived for \
         it): use motion_check = \"discrete\" (or --motion-check discrete)"
    )]
    Uncertifiable { model: &'static str },
    /// The contact model's sampler (a sample count it cannot take).
    #[error("the shape of an object that may rest on pegs: {0}")]
    ContactShape(String),
    #[error("the object cannot rest on contact obstacle {obstacle}: {why}")]
    Contact { obstacle: usize, why: String },
    #[error(
        "resting on contact obstacle {obstacle} would need it to pull (reaction {reaction:e} \
         per unit EI): the object lifts off there, so this configuration has no equilibrium"
    )]
    ContactPulls { obstacle: usize, reaction: f64 },
    #[error(
        "resting on contact obstacle {obstacle}, the object still enters it ({depth:e} deep) \
         elsewhere: it would wrap around the peg, which is not modelled"
    )]
    ContactPenetrates { obstacle: usize, depth: f64 },
    #[error(
        "the object would rest on contact obstacles {first} and {second} at once: one contact \
         at a time is modelled"
    )]
    TwoContacts { first: usize, second: usize },
}

impl From<elastica::ElasticaError> for ShapeError {
    fn from(e: elastica::ElasticaError) -> ShapeError {
        ShapeError::Elastica(Box::new(e))
    }
}
