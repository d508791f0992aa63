use std::path::PathBuf;

use thiserror::Error;

/// What is wrong with one value of a scene file.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Problem {
    #[error("must be a finite number, not {0}")]
    NonFinite(f64),
    #[error("must be greater than 0, not {0}")]
    NotPositive(f64),
    #[error("must be at least 0, not {0}")]
    Negative(f64),
    #[error("must be at least {min}, not {value}")]
    TooSmall { value: f64, min: f64 },
    #[error(
        "{value} is beyond the accepted magnitude {limit:e}: rescale the scene so its coordinates and sizes stay within it"
    )]
    OutOfScale { value: f64, limit: f64 },
    #[error("must have exactly {expected} numbers, not {found}")]
    Length { expected: usize, found: usize },
    #[error("must be from {min} to {max}, not {value}")]
    CountOutOfRange { value: i64, min: i64, max: i64 },
    #[error("a range [min, max] needs min <= max, not [{0}, {1}]")]
    InvertedRange(f64, f64),
    #[error(
        "the bounds [[{0}, {1}], [{2}, {3}]] enclose no area: the max corner must exceed the min corner in x and y"
    )]
    EmptyBounds(f64, f64, f64, f64),
    #[error("a polygon needs at least 3 vertices, not {0}")]
    TooFewVertices(usize),
    #[error(
        "the polygon intersects itself: edge {0} (from vertex {0}) meets edge {1}; give the vertices in order around a simple polygon"
    )]
    SelfIntersecting(usize, usize),
    #[error("the polygon has no area (its vertices are collinear or repeated)")]
    Degenerate,
    #[error("an obstacle needs exactly one of `circle`, `rectangle` or `polygon`, not {0}")]
    ShapeCount(usize),
    #[error("{value} is outside the scene's {range} range [{min}, {max}]")]
    OutsideRange {
        value: f64,
        range: &'static str,
        min: f64,
        max: f64,
    },
    #[error("{0}")]
    Shape(#[from] crate::model::ShapeError),
    #[error(
        "needs model = \"elastica\": only the exact rod has a stability test (the beams are minimisers of their own energy)"
    )]
    StabilityNeedsElastica,
    #[error(
        "unknown value \"{0}\": use \"one\" (clamped at one end, the other free) or \"both\" (two grippers)"
    )]
    UnknownHeld(String),
    #[error(
        "held = \"both\" needs model = \"elastica\" (inextensible): the object held by two grippers is the exact held rod"
    )]
    HeldNeedsElastica,
    #[error(
        "unknown value \"{0}\": use \"upper\" (the bulge to the first gripper's left, followed continuously), \"lower\" (to its right) or \"least-energy\" (the lower-energy bulge, which switches sides at phi = 0)"
    )]
    UnknownBranch(String),
    #[error(
        "is outside what branch = \"upper\" (the default) or \"lower\" can follow: their held shape is seeded by the analytic held beam, a graph over the span with a finite end slope, which needs span > 0 and |phi| < pi/2 ({0}); narrow the range, or set branch = \"least-energy\""
    )]
    BranchDomain(String),
    #[error(
        "held = \"both\" cannot be combined with a [robot] table: a robot is held at its base only"
    )]
    HeldRobot,
    #[error(
        "applies only to an object held at both ends: add held = \"both\" (and model = \"elastica\") or remove it"
    )]
    NeedsHeldBoth,
    #[error(
        "is required when held = \"both\": give span = [min, max], the far gripper's range along the first gripper's axis"
    )]
    SpanRequired,
    #[error(
        "cannot be false when held = \"both\": an object held at both ends is always required to be stable (remove the key)"
    )]
    HeldIsStable,
    #[error(
        "the seeds {seed} and on for {runs} runs pass the largest seed (18446744073709551615); use a smaller --seed or fewer --runs"
    )]
    SeedOverflow { seed: u64, runs: u64 },
    #[error(
        "is modelled for circles (round pegs) and rectangles (blocks) only: put contact = true on one of those (or remove it)"
    )]
    ContactNeedsCircle,
    #[error(
        "on a rectangle needs object.radius > 0: the object then keeps its radius from the block, whose outline has round corners where the object's tangent is defined"
    )]
    ContactNeedsRadius,
    #[error(
        "needs object.model = \"cubic\", not \"{0}\": an object rests on pegs as the cubic (the exact small-deflection optimum), which a support with zero reaction leaves unchanged, so contact is made and released continuously"
    )]
    ContactNeedsCubic(&'static str),
    #[error("cannot be combined with {0}: only a free object (held at one end) rests on pegs")]
    ContactWith(&'static str),
    #[error("{0}")]
    UnknownModel(#[from] crate::model::UnknownModel),
    #[error("{0}")]
    UnknownName(#[from] crate::settings::UnknownName),
}

impl Problem {
    /// `value` itself when it is finite and greater than 0.
    ///
    /// # Errors
    /// [`Problem::NonFinite`] or [`Problem::NotPositive`].
    pub fn positive(value: f64) -> Result<f64, Problem> {
        if !value.is_finite() {
            Err(Problem::NonFinite(value))
        } else if value <= 0.0 {
            Err(Problem::NotPositive(value))
        } else {
            Ok(value)
        }
    }
}

/// A scene file that cannot be used, with where and why.
#[derive(Debug, Error)]
pub enum SceneError {
    #[error("cannot read the scene file {path}: {source}")]
    Read {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// The TOML itself, a missing key, an unknown key or a wrong type (toml's message
    /// names the line, column and key).
    #[error("{path}: {message}")]
    Syntax { path: PathBuf, message: String },
    #[error("{path}:{line}:{column}: `{key}` {problem}")]
    Invalid {
        path: PathBuf,
        line: usize,
        column: usize,
        key: String,
        problem: Box<Problem>,
    },
}
