//! Exact periods and times: non-negative rationals in lowest terms.
//!
//! mrsim keeps time as integer ticks of one resolution per run (architecture.md, "mrsim");
//! the resolution is derived from the periods, which are rationals such as 1/120 s.

use std::fmt;

/// A rational number `num/den` in lowest terms with `den > 0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rational {
    num: i64,
    den: i64,
}

/// Why a text or a float could not be turned into a [`Rational`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RationalError {
    /// The text is not `a`, `a/b` or a decimal number.
    #[error("`{0}` is not a number or a fraction a/b")]
    Syntax(String),
    /// Denominator zero.
    #[error("`{0}` has a zero denominator")]
    ZeroDenominator(String),
    /// The float is NaN or infinite.
    #[error("{0} is not finite")]
    NotFinite(f64),
    /// The reduced fraction does not fit in 64-bit integers.
    #[error("`{0}` does not fit in 64-bit integers")]
    Overflow(String),
    /// No fraction with a denominator up to the limit is within the tolerance.
    #[error("{0:e} has no exact fraction with a denominator up to {1}")]
    NoFraction(f64, i64),
}

/// Greatest common divisor of `|a|` and `|b|` (0 when both are 0): the one integer gcd of mrsim,
/// used here and by the schedule.
pub fn gcd_i128(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Rational {
    /// `num/den`, reduced. Panics never; a zero denominator is an error.
    pub fn new(num: i64, den: i64) -> Result<Self, RationalError> {
        if den == 0 {
            return Err(RationalError::ZeroDenominator(format!("{num}/{den}")));
        }
        Self::reduced(i128::from(num), i128::from(den))
            .ok_or_else(|| RationalError::Overflow(format!("{num}/{den}")))
    }

    /// `num/den` reduced, `None` when `den` is zero or the reduced fraction does not fit in i64.
    fn reduced(num: i128, den: i128) -> Option<Self> {
        if den == 0 {
            return None;
        }
        let g = gcd_i128(num, den).max(1);
        let s = if den < 0 { -1 } else { 1 };
        Some(Self {
            num: i64::try_from(s * num / g).ok()?,
            den: i64::try_from(s * den / g).ok()?,
        })
    }

    /// `self + other`, `None` on overflow.
    pub fn checked_add(self, other: Self) -> Option<Self> {
        let (a, b, c, d) = self.wide(other);
        Self::reduced(a * d + c * b, b * d)
    }

    /// `self - other`, `None` on overflow.
    pub fn checked_sub(self, other: Self) -> Option<Self> {
        let (a, b, c, d) = self.wide(other);
        Self::reduced(a * d - c * b, b * d)
    }

    /// `self * other`, `None` on overflow.
    pub fn checked_mul(self, other: Self) -> Option<Self> {
        let (a, b, c, d) = self.wide(other);
        Self::reduced(a * c, b * d)
    }

    /// `self / other`, `None` on overflow or when `other` is zero.
    pub fn checked_div(self, other: Self) -> Option<Self> {
        let (a, b, c, d) = self.wide(other);
        Self::reduced(a * d, b * c)
    }

    /// Both fractions as i128 parts: products of two i64 cannot overflow, and sums of two such
    /// products neither.
    fn wide(self, other: Self) -> (i128, i128, i128, i128) {
        (
            i128::from(self.num),
            i128::from(self.den),
            i128::from(other.num),
            i128::from(other.den),
        )
    }

    /// The integer `n`.
    pub const fn integer(n: i64) -> Self {
        Self { num: n, den: 1 }
    }

    /// Numerator (sign carrier).
    pub const fn num(self) -> i64 {
        self.num
    }

    /// Denominator, always positive.
    pub const fn den(self) -> i64 {
        self.den
    }

    /// The nearest f64.
    pub fn to_f64(self) -> f64 {
        self.num as f64 / self.den as f64
    }

    /// Parses `a`, `a/b` or a decimal such as `0.0005` (decimals are exact: 0.0005 = 1/2000).
    pub fn parse(text: &str) -> Result<Self, RationalError> {
        let t = text.trim();
        let syntax = || RationalError::Syntax(text.to_string());
        if let Some((a, b)) = t.split_once('/') {
            let a: i64 = a.trim().parse().map_err(|_| syntax())?;
            let b: i64 = b.trim().parse().map_err(|_| syntax())?;
            if b == 0 {
                return Err(RationalError::ZeroDenominator(text.to_string()));
            }
            return Self::new(a, b);
        }
        // Decimal: digits, optional fraction, optional exponent; exact while it fits in i64.
        let (mantissa, exp) = match t.find(['e', 'E']) {
            Some(i) => (&t[..i], t[i + 1..].parse::<i32>().map_err(|_| syntax())?),
            None => (t, 0),
        };
        let (neg, mantissa) = match mantissa.strip_prefix('-') {
            Some(m) => (true, m),
            None => (false, mantissa.strip_prefix('+').unwrap_or(mantissa)),
        };
        let (int_part, frac_part) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        if int_part.is_empty() && frac_part.is_empty()
            || !int_part
                .chars()
                .chain(frac_part.chars())
                .all(|c| c.is_ascii_digit())
        {
            return Err(syntax());
        }
        let digits = format!("{int_part}{frac_part}");
        let mut num: i64 = digits.parse().map_err(|_| syntax())?;
        let mut scale = exp - frac_part.len() as i32;
        let mut den: i64 = 1;
        while scale > 0 {
            num = num.checked_mul(10).ok_or_else(syntax)?;
            scale -= 1;
        }
        while scale < 0 {
            den = den.checked_mul(10).ok_or_else(syntax)?;
            scale += 1;
        }
        Self::new(if neg { -num } else { num }, den)
    }

    /// Recovers the simplest fraction p/q (q <= `max_den`) whose nearest f64 is `x`, by continued
    /// fractions: 0.008333333333333333 -> 1/120, 0.0005 -> 1/2000.
    pub fn from_f64(x: f64, max_den: i64) -> Result<Self, RationalError> {
        if !x.is_finite() {
            return Err(RationalError::NotFinite(x));
        }
        let tol = x.abs() * 4.0 * f64::EPSILON;
        let (mut h0, mut h1) = (0i64, 1i64); // numerators
        let (mut k0, mut k1) = (1i64, 0i64); // denominators
        let mut rest = x.abs();
        for _ in 0..64 {
            let a = rest.floor();
            if a > i64::MAX as f64 / 4.0 {
                break;
            }
            let a = a as i64;
            let (Some(h2), Some(k2)) = (
                a.checked_mul(h1).and_then(|v| v.checked_add(h0)),
                a.checked_mul(k1).and_then(|v| v.checked_add(k0)),
            ) else {
                break;
            };
            if k2 > max_den {
                break;
            }
            (h0, h1, k0, k1) = (h1, h2, k1, k2);
            if (h1 as f64 / k1 as f64 - x.abs()).abs() <= tol {
                return Self::new(if x < 0.0 { -h1 } else { h1 }, k1);
            }
            let frac = rest - a as f64;
            if frac == 0.0 {
                break;
            }
            rest = 1.0 / frac;
        }
        Err(RationalError::NoFraction(x, max_den))
    }

    /// Least common multiple of two positive rationals: the smallest value that is an integer
    /// multiple of both (1/2000 and 1/120 -> 1/40). `None` on overflow.
    pub fn lcm(self, other: Self) -> Option<Self> {
        // lcm(a/b, c/d) = lcm(a, c) / gcd(b, d) for fractions in lowest terms.
        let (a, b, c, d) = self.wide(other);
        let g = gcd_i128(a, c).max(1);
        Self::reduced((a / g * c).abs(), gcd_i128(b, d))
    }

    /// Greatest common divisor of two positive rationals: the largest value of which both are
    /// integer multiples (1/2000 and 1/120 -> 1/6000). `None` on overflow.
    pub fn gcd(self, other: Self) -> Option<Self> {
        // gcd(a/b, c/d) = gcd(a, c) / lcm(b, d).
        let (a, b, c, d) = self.wide(other);
        let g = gcd_i128(b, d).max(1);
        Self::reduced(gcd_i128(a, c), b / g * d)
    }

    /// `self / other` as an exact integer, when it is one.
    pub fn ratio_integer(self, other: Self) -> Option<i64> {
        let n = (self.num as i128) * (other.den as i128);
        let d = (self.den as i128) * (other.num as i128);
        if d == 0 || n % d != 0 {
            return None;
        }
        i64::try_from(n / d).ok()
    }
}

impl Ord for Rational {
    /// Exact: `a/b < c/d` iff `a*d < c*b` (denominators are positive), in i128.
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        let (a, b, c, d) = self.wide(*other);
        (a * d).cmp(&(c * b))
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den == 1 {
            write!(f, "{}", self.num)
        } else {
            write!(f, "{}/{}", self.num, self.den)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn parses_fractions_and_decimals_exactly() {
        assert_eq!(Rational::parse("1/120").unwrap(), r(1, 120));
        assert_eq!(Rational::parse("0.0005").unwrap(), r(1, 2000));
        assert_eq!(Rational::parse("5e-4").unwrap(), r(1, 2000));
        assert_eq!(Rational::parse("3").unwrap(), r(3, 1));
        assert_eq!(Rational::parse(" 2/4 ").unwrap(), r(1, 2));
        assert!(matches!(
            Rational::parse("1/0"),
            Err(RationalError::ZeroDenominator(_))
        ));
        assert!(matches!(
            Rational::parse("abc"),
            Err(RationalError::Syntax(_))
        ));
        assert!(matches!(
            Rational::parse("."),
            Err(RationalError::Syntax(_))
        ));
    }

    #[test]
    fn continued_fractions_recover_periods_from_floats() {
        assert_eq!(
            Rational::from_f64(1.0 / 120.0, 1_000_000).unwrap(),
            r(1, 120)
        );
        assert_eq!(
            Rational::from_f64(0.008333333333333333, 1_000_000).unwrap(),
            r(1, 120)
        );
        assert_eq!(Rational::from_f64(0.0005, 1_000_000).unwrap(), r(1, 2000));
        assert_eq!(Rational::from_f64(0.001, 1_000_000).unwrap(), r(1, 1000));
        assert_eq!(Rational::from_f64(2.5, 1_000_000).unwrap(), r(5, 2));
        assert!(Rational::from_f64(f64::NAN, 100).is_err());
        assert!(Rational::from_f64(std::f64::consts::PI, 1000).is_err());
    }

    #[test]
    fn gcd_and_lcm_of_the_robotenis_rates() {
        let joint = r(1, 2000);
        let camera = r(1, 120);
        assert_eq!(joint.gcd(camera).unwrap(), r(1, 6000));
        assert_eq!(joint.lcm(camera).unwrap(), r(1, 40));
        assert_eq!(camera.ratio_integer(r(1, 6000)), Some(50));
        assert_eq!(joint.ratio_integer(r(1, 6000)), Some(3));
        assert_eq!(joint.ratio_integer(camera), None);
    }

    #[test]
    fn order_is_exact_for_negative_and_huge_values() {
        assert!(r(1, 120) < r(1, 100));
        assert!(r(-1, 2) < r(-1, 3));
        assert!(r(-1, 3) < r(0, 1));
        assert_eq!(r(2, 4).cmp(&r(1, 2)), std::cmp::Ordering::Equal);
        // Cross products near 2^126: i64 would overflow, f64 would call them equal.
        let big = r(i64::MAX, i64::MAX - 1);
        let bigger = r(i64::MAX - 1, i64::MAX - 2);
        assert_ne!(
            big.to_f64().partial_cmp(&bigger.to_f64()),
            Some(std::cmp::Ordering::Less)
        );
        assert!(big < bigger);
        assert!(r(i64::MIN + 1, 1) < r(i64::MAX, 1));
        assert!(r(-i64::MAX, i64::MAX - 1) < r(-1, 1));
        let mut v = vec![r(1, 2), r(-3, 4), r(1, 3), r(i64::MAX, 1), r(0, 1)];
        v.sort();
        assert_eq!(v, [r(-3, 4), r(0, 1), r(1, 3), r(1, 2), r(i64::MAX, 1)]);
        assert_eq!(
            [r(1, 120), r(1, 2000), r(1, 1000)].into_iter().min(),
            Some(r(1, 2000))
        );
    }

    #[test]
    fn arithmetic_is_exact_and_overflow_is_none() {
        assert_eq!(r(1, 120).checked_add(r(1, 2000)), Some(r(53, 6000)));
        assert_eq!(r(10, 1).checked_sub(r(1, 4)), Some(r(39, 4)));
        assert_eq!(r(0, 1).checked_sub(r(1, 3)), Some(r(-1, 3)));
        assert_eq!(r(3, 4).checked_mul(r(2, 3)), Some(r(1, 2)));
        assert_eq!(r(10, 1).checked_div(r(500, 1)), Some(r(1, 50)));
        assert_eq!(r(1, 2).checked_div(r(0, 1)), None);
        let max = Rational::integer(i64::MAX);
        assert_eq!(max.checked_add(Rational::integer(1)), None);
        assert_eq!(max.checked_mul(Rational::integer(2)), None);
        assert_eq!(Rational::integer(i64::MIN + 1).checked_sub(max), None);
        assert_eq!(r(1, i64::MAX).checked_div(Rational::integer(2)), None);
        // Overflow of the unreduced product is fine when the result fits.
        assert_eq!(max.checked_mul(r(1, i64::MAX)), Some(r(1, 1)));
        assert_eq!(max.checked_sub(max), Some(r(0, 1)));
        assert_eq!(r(1, i64::MAX).lcm(r(1, i64::MAX - 1)), Some(r(1, 1)));
        assert_eq!(r(1, i64::MAX).gcd(r(1, i64::MAX - 1)), None);
    }
}
