//! Numbers in messages, written as Rust's `{}` writes an `f64` ("0.1", "-0", "1000000",
//! "0.0000001", "NaN", "inf"), from ryu's shortest round-trip digits: the same text, except
//! that where two shortest digit strings are equally near (…353.625 as …353.62 or …353.63)
//! ryu rounds to even and std up; both read back as the same number. std's float
//! formatting (Grisu with a Dragon fallback and their tables) is about 9 KB of the page's
//! gzipped wasm; ryu with its small tables is a fraction of that, and every error the page
//! shows names a number.

use std::fmt::{self, Write};

/// `x` as `{x}` writes it, without std's float formatting: `Decimal(0.1).to_string() == "0.1"`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decimal(pub f64);

/// The most digits ryu writes for an `f64` (17) and room to spare.
const MAX_DIGITS: usize = 24;

impl fmt::Display for Decimal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            return f.write_str("NaN");
        }
        if x.is_sign_negative() {
            f.write_char('-')?;
        }
        if x.is_infinite() {
            return f.write_str("inf");
        }
        let mut buffer = ryu::Buffer::new();
        // "d.ddde±x", "0.000ddd" or "ddd.ddd": the digits, and where the point falls among them.
        let text = buffer.format_finite(x.abs());
        let (mantissa, exponent) = text
            .split_once('e')
            .map_or((text, 0), |(mantissa, exponent)| {
                (mantissa, parse_exponent(exponent))
            });
        let mut digits = [0u8; MAX_DIGITS];
        let mut len = 0;
        let mut point = None;
        for byte in mantissa.bytes() {
            if byte == b'.' {
                point = Some(len);
            } else if len < MAX_DIGITS {
                digits[len] = byte;
                len += 1;
            }
        }
        let leading_zeros = digits[..len].iter().take_while(|&&d| d == b'0').count();
        let significant = &digits[leading_zeros..len];
        let significant = &significant[..significant
            .iter()
            .rposition(|&d| d != b'0')
            .map_or(0, |last| last + 1)];
        if significant.is_empty() {
            return f.write_char('0');
        }
        // Digits before the point, counted from the first significant one.
        #[allow(clippy::cast_possible_wrap, clippy::cast_possible_truncation)] // at most MAX_DIGITS
        let whole = point.unwrap_or(len) as i32 - leading_zeros as i32 + exponent;
        let write_digits = |f: &mut fmt::Formatter<'_>, digits: &[u8]| {
            digits.iter().try_for_each(|&d| f.write_char(char::from(d)))
        };
        let write_zeros =
            |f: &mut fmt::Formatter<'_>, count: i32| (0..count).try_for_each(|_| f.write_char('0'));
        #[allow(clippy::cast_possible_wrap, clippy::cast_possible_truncation)] // at most MAX_DIGITS
        let count = significant.len() as i32;
        if whole <= 0 {
            f.write_str("0.")?;
            write_zeros(f, -whole)?;
            write_digits(f, significant)
        } else if whole >= count {
            write_digits(f, significant)?;
            write_zeros(f, whole - count)
        } else {
            #[allow(clippy::cast_sign_loss)] // 0 < whole < count
            let (before, after) = significant.split_at(whole as usize);
            write_digits(f, before)?;
            f.write_char('.')?;
            write_digits(f, after)
        }
    }
}

/// ryu's exponent ("-7", "21"): always a small signed integer.
fn parse_exponent(text: &str) -> i32 {
    let (sign, digits) = match text.strip_prefix('-') {
        Some(digits) => (-1, digits),
        None => (1, text),
    };
    sign * digits.bytes().fold(0, |n, d| n * 10 + i32::from(d - b'0'))
}

#[cfg(test)]
mod tests {
    use super::Decimal;
    use proptest::prelude::*;

    #[test]
    fn writes_what_display_writes_for_the_edges() {
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.5,
            0.1,
            1e-7,
            1.5e-7,
            1e15,
            1e16,
            1e17,
            1e21,
            1.234_5e21,
            123_456_789.012_345_68,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            f64::MIN,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            9.8,
            44.0_f64.to_radians(),
        ] {
            assert_eq!(Decimal(x).to_string(), format!("{x}"), "{x:e}");
        }
    }

    /// The text reads back as `x` and is as long as Display's; it is Display's text but where
    /// the last digit was a tie between two equally near shortest strings.
    fn check(x: f64) -> Result<(), TestCaseError> {
        let ours = Decimal(x).to_string();
        let std = format!("{x}");
        let back: f64 = ours
            .parse()
            .map_err(|e| TestCaseError::fail(format!("{ours}: {e}")))?;
        prop_assert!(
            back.to_bits() == x.to_bits() || (x.is_nan() && back.is_nan()),
            "{} read back as {}",
            ours,
            back
        );
        prop_assert_eq!(ours.len(), std.len(), "{} against {}", ours, std);
        let common = ours.len() - 1;
        prop_assert_eq!(&ours[..common], &std[..common], "{} against {}", ours, std);
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]
        #[test]
        fn reads_back_as_display_for_any_bits(bits in any::<u64>()) {
            check(f64::from_bits(bits))?;
        }

        #[test]
        fn reads_back_as_display_for_any_number(x in any::<f64>()) {
            check(x)?;
        }
    }

    #[test]
    fn a_tie_rounds_to_even() {
        // 127674625572353.625 exactly: .62 and .63 are equally near and both read back as it.
        let x = 127_674_625_572_353.0 + 0.625;
        assert_eq!(Decimal(x).to_string(), "127674625572353.62");
        assert_eq!(format!("{x}"), "127674625572353.63");
    }
}
