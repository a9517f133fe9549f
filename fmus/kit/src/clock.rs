//! Exact tick times of a periodic FMU: tick n is at t_start + (n p)/q, rounded once, with
//! T = p/q the simplest fraction that rounds to the period T. That is the double the master's
//! rational clock gives (k·50/6000 rounds as k/120 does); a T with no such fraction (q ≤ 10⁶)
//! falls back to t_start + n·T.

/// The simplest fraction p/q (q ≤ 10⁶, a continued-fraction convergent) whose quotient
/// `p as f64 / q as f64` is exactly `x`: 1/120 for 1.0/120.0, 1/125 for 0.008.
pub fn exact_fraction(x: f64) -> Option<(u64, u64)> {
    const MAX_DEN: u64 = 1_000_000;
    if !(x.is_finite() && x > 0.0) {
        return None;
    }
    // Convergents h/k: h_{-2}/k_{-2} = 0/1, h_{-1}/k_{-1} = 1/0.
    let (mut h0, mut h1, mut k0, mut k1) = (0u64, 1u64, 1u64, 0u64);
    let mut r = x;
    for _ in 0..64 {
        let a = r.floor();
        if a > MAX_DEN as f64 * 1e6 {
            return None;
        }
        let a = a as u64;
        let h = a.checked_mul(h1)?.checked_add(h0)?;
        let k = a.checked_mul(k1)?.checked_add(k0)?;
        if k > MAX_DEN {
            return None;
        }
        if h as f64 / k as f64 == x {
            return Some((h, k));
        }
        (h0, h1, k0, k1) = (h1, h, k1, k);
        let rest = r - a as f64;
        if rest <= 0.0 {
            return None;
        }
        r = 1.0 / rest;
    }
    None
}

/// The time of tick n of a period T from `t_start` (set it at initialisation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickClock {
    /// The time of tick 0 (s).
    pub t_start: f64,
    period: f64,
    /// T = p/q exactly, when a fraction with q ≤ 10⁶ rounds to T.
    fraction: Option<(u64, u64)>,
}

impl TickClock {
    /// A clock of period `period` (s) starting at 0.
    pub fn new(period: f64) -> Self {
        TickClock {
            t_start: 0.0,
            period,
            fraction: exact_fraction(period),
        }
    }

    /// The period T (s).
    pub fn period(&self) -> f64 {
        self.period
    }

    /// T = p/q, if [`exact_fraction`] found one.
    pub fn fraction(&self) -> Option<(u64, u64)> {
        self.fraction
    }

    /// t_start + (n p)/q, rounded once (else t_start + n T).
    pub fn time(&self, n: u64) -> f64 {
        self.t_start
            + match self.fraction {
                Some((p, q)) => (n * p) as f64 / q as f64,
                None => n as f64 * self.period,
            }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_fraction_recovers_the_simple_periods() {
        assert_eq!(exact_fraction(1.0 / 120.0), Some((1, 120)));
        assert_eq!(exact_fraction(0.008), Some((1, 125)));
        assert_eq!(exact_fraction(0.0005), Some((1, 2000)));
        assert_eq!(exact_fraction(0.003), Some((3, 1000)));
        assert_eq!(exact_fraction(2.5), Some((5, 2)));
        assert_eq!(exact_fraction(std::f64::consts::PI), None);
        assert_eq!(exact_fraction(0.0), None);
        // n p/q is the master's k/R: tick n of 1/125 s on the 1/2000 s grid is k = 16 n.
        for n in 0..2000u64 {
            assert_eq!(n as f64 / 125.0, (16 * n) as f64 / 2000.0);
        }
    }

    #[test]
    fn tick_times_are_rounded_once() {
        let mut clock = TickClock::new(1.0 / 120.0);
        clock.t_start = 0.5;
        assert_eq!(clock.time(7), 0.5 + 7.0 / 120.0);
        let pi = TickClock::new(std::f64::consts::PI);
        assert_eq!(
            (pi.fraction(), pi.time(3)),
            (None, 3.0 * std::f64::consts::PI)
        );
    }
}
