//! Numbers in messages (every crate of the workspace prints its messages' numbers with
//! it): the shortest form that reads back as the same `f64`, with an
//! exponent for very large and very small magnitudes, so that a user's `1e308` is echoed
//! as `1e308` and not as 309 digits.
//!
//! Rust's `{}` prints the shortest round-trip digits but never an exponent, `{:e}` always
//! one; [`Num`] picks positional notation for magnitudes in `[1e-4, 1e16)` (and zero),
//! where both are short, and the exponent outside it.
//!
//! ```
//! use beam::num::Num;
//! assert_eq!(Num(1e308).to_string(), "1e308");
//! assert_eq!(Num(0.1).to_string(), "0.1");
//! assert_eq!(Num(1.0).to_string(), "1");
//! assert_eq!(Num(1e-9).to_string(), "1e-9");
//! assert_eq!(Num(-2.5e-300).to_string(), "-2.5e-300");
//! ```

use std::fmt;

/// Smallest magnitude printed without an exponent.
const SMALLEST_POSITIONAL: f64 = 1e-4;
/// Magnitudes from here on are printed with an exponent.
const LARGEST_POSITIONAL: f64 = 1e16;

/// An `f64` displayed in shortest round-trip form, with an exponent for magnitudes
/// below `1e-4` or from `1e16` on; NaN, the infinities and zeros as `{}` prints them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let magnitude = v.abs();
        if !v.is_finite()
            || v == 0.0
            || (SMALLEST_POSITIONAL..LARGEST_POSITIONAL).contains(&magnitude)
        {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

/// A list of numbers, each as [`Num`], as `[a, b, c]`.
#[derive(Debug, Clone, Copy)]
pub struct Nums<'a>(pub &'a [f64]);

impl fmt::Display for Nums<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[")?;
        for (i, &v) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{}", Num(v))?;
        }
        f.write_str("]")
    }
}

#[cfg(test)]
mod tests {
    use super::{Num, Nums};

    #[test]
    fn numbers_print_short_and_read_back() {
        for (v, text) in [
            (1e308, "1e308"),
            (-1e308, "-1e308"),
            (0.1, "0.1"),
            (1.0, "1"),
            (-1.5, "-1.5"),
            (1e-9, "1e-9"),
            (1e-300, "1e-300"),
            (0.0001, "0.0001"),
            (0.00001, "1e-5"),
            (123456.789, "123456.789"),
            (1e15, "1000000000000000"),
            (1e16, "1e16"),
            (9223372036854775807.0, "9.223372036854776e18"),
            (f64::MAX, "1.7976931348623157e308"),
            (f64::MIN_POSITIVE, "2.2250738585072014e-308"),
            (5e-324, "5e-324"),
            (0.0, "0"),
            (-0.0, "-0"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            let shown = Num(v).to_string();
            assert_eq!(shown, text);
            if v.is_finite() {
                assert_eq!(shown.parse::<f64>().unwrap().to_bits(), v.to_bits());
            }
        }
        assert_eq!(Nums(&[0.0, 1e308, 0.5]).to_string(), "[0, 1e308, 0.5]");
    }
}
