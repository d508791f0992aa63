use std::path::PathBuf;

use thiserror::Error;

use super::input::{FileKind, InputError};
use crate::num::Num;

/// What is wrong with one value of a scene file (or of a command-line flag).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BadValue {
    /// A number that must be finite is not (the value).
    #[error("must be a finite number, not {}", Num(*.0))]
    NonFinite(f64),
    /// A size that must be positive is not (the value).
    #[error("must be greater than 0, not {}", Num(*.0))]
    NotPositive(f64),
    /// A size that must not be negative is (the value).
    #[error("must be at least 0, not {}", Num(*.0))]
    Negative(f64),
    /// A number below its least accepted value.
    #[error("must be at least {}, not {}", Num(*.min), Num(*.value))]
    TooSmall {
        /// The value.
        value: f64,
        /// The least accepted.
        min: f64,
    },
    /// A coordinate or size beyond the accepted magnitude.
    #[error(
        "{} is beyond the accepted magnitude {limit:e}: rescale the scene so its coordinates and sizes stay within it",
        Num(*.value)
    )]
    OutOfScale {
        /// The value.
        value: f64,
        /// The largest accepted magnitude.
        limit: f64,
    },
    /// An array of the wrong length.
    #[error("must have exactly {expected} numbers, not {found}")]
    Length {
        /// How many it must have.
        expected: usize,
        /// How many it has.
        found: usize,
    },
    /// A count outside its accepted range.
    #[error("must be from {min} to {max}, not {value}")]
    CountOutOfRange {
        /// The count.
        value: i64,
        /// The least accepted.
        min: i64,
        /// The most accepted.
        max: i64,
    },
    /// A range whose minimum exceeds its maximum.
    #[error("a range [min, max] needs min <= max, not [{}, {}]", Num(*.0), Num(*.1))]
    InvertedRange(f64, f64),
    /// Workspace bounds with no area (min x, min y, max x, max y).
    #[error(
        "the bounds [[{}, {}], [{}, {}]] enclose no area: the max corner must exceed the min corner in x and y",
        Num(*.0), Num(*.1), Num(*.2), Num(*.3)
    )]
    EmptyBounds(f64, f64, f64, f64),
    /// A polygon that is not a usable obstacle.
    #[error(transparent)]
    Polygon(#[from] crate::validity::PolygonFault),
    /// An obstacle table with no shape key, or several (how many).
    #[error("an obstacle needs exactly one of `circle`, `rectangle` or `polygon`, not {0}")]
    ShapeCount(usize),
    /// A value outside the range it must lie in.
    #[error("{} is outside the scene's {range} range [{}, {}]", Num(*.value), Num(*.min), Num(*.max))]
    OutsideRange {
        /// The value.
        value: f64,
        /// Which range.
        range: &'static str,
        /// Its minimum.
        min: f64,
        /// Its maximum.
        max: f64,
    },
    /// The object's model cannot be built, or cannot take the deformation ranges.
    #[error("{0}")]
    Shape(#[from] crate::model::ShapeError),
    /// `require_stable` on a model without a stability test.
    #[error(
        "needs model = \"elastica\": only the exact rod has a stability test (the beams are minimisers of their own energy)"
    )]
    StabilityNeedsElastica,
    /// An `object.held` that is not a known name.
    #[error(
        "unknown value \"{0}\": use \"one\" (clamped at one end, the other free) or \"both\" (two grippers)"
    )]
    UnknownHeld(String),
    /// `held = "both"` with a model other than the inextensible elastica.
    #[error(
        "held = \"both\" needs model = \"elastica\" (inextensible): the object held by two grippers is the exact held rod"
    )]
    HeldNeedsElastica,
    /// An `object.branch` that is not a known name.
    #[error(
        "unknown value \"{0}\": use \"upper\" (the bulge to the first gripper's left, followed continuously), \"lower\" (to its right) or \"least-energy\" (the lower-energy bulge, which switches sides at phi = 0)"
    )]
    UnknownBranch(String),
    /// Ranges the chosen held branch's seed cannot follow (why).
    #[error(
        "is outside what branch = \"upper\" (the default) or \"lower\" can follow: their held shape is seeded by the analytic held beam, a graph over the span with a finite end slope, which needs span > 0 and |phi| < pi/2 ({0}); narrow the range, or set branch = \"least-energy\""
    )]
    BranchDomain(String),
    /// `held = "both"` with a robot.
    #[error(
        "held = \"both\" cannot be combined with a [robot] table: a robot is held at its base only"
    )]
    HeldRobot,
    /// A key that applies only to an object held at both ends.
    #[error(
        "applies only to an object held at both ends: add held = \"both\" (and model = \"elastica\") or remove it"
    )]
    NeedsHeldBoth,
    /// `held = "both"` without a span range.
    #[error(
        "is required when held = \"both\": give span = [min, max], the far gripper's range along the first gripper's axis"
    )]
    SpanRequired,
    /// `require_stable = false` for an object held at both ends.
    #[error(
        "cannot be false when held = \"both\": an object held at both ends is always required to be stable (remove the key)"
    )]
    HeldIsStable,
    /// Seeds that would pass the largest seed.
    #[error(
        "the seeds {seed} and on for {runs} runs pass the largest seed (18446744073709551615); use a smaller --seed or fewer --runs"
    )]
    SeedOverflow {
        /// The first seed.
        seed: u64,
        /// How many runs.
        runs: u64,
    },
    /// `contact = true` on a polygon.
    #[error(
        "is modelled for circles (round pegs) and rectangles (blocks) only: put contact = true on one of those (or remove it)"
    )]
    ContactNeedsCircle,
    /// `contact = true` on a rectangle with an object of radius 0.
    #[error(
        "on a rectangle needs object.radius > 0: the object then keeps its radius from the block, whose outline has round corners where the object's tangent is defined"
    )]
    ContactNeedsRadius,
    /// `contact = true` with a model other than the cubic (its name).
    #[error(
        "needs object.model = \"cubic\", not \"{0}\": an object rests on pegs as the cubic (the exact small-deflection optimum), which a support with zero reaction leaves unchanged, so contact is made and released continuously"
    )]
    ContactNeedsCubic(&'static str),
    /// `contact = true` with a robot or an object held at both ends (which).
    #[error("cannot be combined with {0}: only a free object (held at one end) rests on pegs")]
    ContactWith(&'static str),
    /// A motion check that certifies, for a model that bounds no motion.
    #[error("cannot be \"{mode}\": {why}: use motion_check = \"discrete\"")]
    Uncertifiable {
        /// The mode asked for.
        mode: &'static str,
        /// Why the model bounds no motion.
        why: &'static str,
    },
    /// An `object.model` that is not a known name.
    #[error("{0}")]
    UnknownModel(#[from] crate::model::UnknownModel),
    /// A planner or motion check that is not a known name.
    #[error("{0}")]
    UnknownName(#[from] crate::planning::UnknownName),
}

impl BadValue {
    /// `value` itself when it is finite and greater than 0.
    ///
    /// # Errors
    /// [`BadValue::NonFinite`] or [`BadValue::NotPositive`].
    pub fn positive(value: f64) -> Result<f64, BadValue> {
        if !value.is_finite() {
            Err(BadValue::NonFinite(value))
        } else if value <= 0.0 {
            Err(BadValue::NotPositive(value))
        } else {
            Ok(value)
        }
    }
}

/// A scene file that cannot be used, with where and why.
#[derive(Debug, Error)]
pub enum SceneError {
    /// The file cannot be read.
    #[error("cannot read the scene file {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The path names no regular file (a directory, a FIFO, a device, ...): refused from
    /// its metadata, before it is opened.
    #[error(
        "cannot read the scene file {path}: it is {kind}, not a regular file; give the path of a scene file (TOML)"
    )]
    NotRegular {
        /// The file.
        path: PathBuf,
        /// What it is.
        kind: FileKind,
    },
    /// The file is larger than the cap on input files ([`super::MAX_INPUT_BYTES`]).
    #[error(
        "cannot read the scene file {path}: it is larger than the {cap} bytes (64 MiB) a scene file may have ({size} bytes or more)"
    )]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Its size, or what was read of it when the cap stopped the read.
        size: u64,
        /// The cap.
        cap: u64,
    },
    /// The TOML itself, a missing key, an unknown key or a wrong type (toml's message
    /// names the line, column and key).
    #[error("{path}: {message}")]
    Syntax {
        /// The file.
        path: PathBuf,
        /// toml's message.
        message: String,
    },
    /// A value that cannot be used.
    #[error("{path}:{line}:{column}: `{key}` {problem}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// Where the value is (from 1).
        line: usize,
        /// Where on its line (from 1).
        column: usize,
        /// The key, e.g. `object.length` or `obstacles[2].circle.radius`.
        key: String,
        /// What is wrong with it.
        problem: Box<BadValue>,
    },
}

impl SceneError {
    /// The error of reading the scene file `path`.
    pub fn unread(path: &std::path::Path, error: InputError) -> SceneError {
        let path = path.to_path_buf();
        match error {
            InputError::Io(source) => SceneError::Read { path, source },
            InputError::NotRegular(kind) => SceneError::NotRegular { path, kind },
            InputError::TooLarge { size, cap } => SceneError::TooLarge { path, size, cap },
        }
    }
}
