//! Cartesian trajectory planner with sinusoidal jerk (physics.md §5, eqs. (52)–(58), Fig. 8).
//!
//! Every visual period the planner starts one [`Segment`] of duration T at `t0 = t_k` from the
//! *reference* state at `t_k` (so the reference is continuous in p, v, a and j), aimed at the
//! visual controller's target `p_f`. Each axis has its own peak acceleration `a_m`, clamped by the
//! Fig. 8 saturation to the velocity, acceleration and jerk limits; all axes share the timing.
//!
//! Evaluation outside `[t0, t0 + T]` (a design decision, physics.md §5 is silent): before `t0` the
//! segment extrapolates at constant `v_i`, after its end at constant `v(1)`, both with a = j = 0.
//! Because a(0) = a(1) = j(0) = j(1) = 0 this is C³-continuous, and a planner that is not updated
//! keeps moving at its last reference velocity instead of jumping.

use nalgebra::Vector3;
use std::f64::consts::PI;
use thiserror::Error;

/// Visual (planner) period T = 1/120 s, physics.md §1.
pub const T_VISUAL: f64 = 1.0 / 120.0;

/// Bad planner input.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlannerError {
    /// A segment duration that is not finite and positive.
    #[error("planner: segment duration T must be finite and > 0, got {0}")]
    BadDuration(f64),
    /// A limit that is not finite and positive.
    #[error("planner: limit {name} must be finite and > 0, got {value}")]
    BadLimit {
        /// Limit name (`v_max`, `a_lim`, `j_lim`).
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A NaN or infinite input vector or time.
    #[error("planner: {what} is not finite ({value}) at t = {t}")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The first offending component.
        value: f64,
        /// Simulation time of the call.
        t: f64,
    },
}

/// Per-axis end-effector limits MVS, MAS, MJS (physics.md §2.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Max velocity per axis v_max (m/s), default 4.
    pub v_max: f64,
    /// Max acceleration per axis a_lim (m/s²), default 20.
    pub a_lim: f64,
    /// Max jerk per axis j_lim (m/s³), default 8000.
    pub j_lim: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            v_max: 4.0,
            a_lim: 20.0,
            j_lim: 8000.0,
        }
    }
}

impl Limits {
    /// Checks that every limit is finite and positive.
    pub fn validate(&self) -> Result<(), PlannerError> {
        for (name, value) in [
            ("v_max", self.v_max),
            ("a_lim", self.a_lim),
            ("j_lim", self.j_lim),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(PlannerError::BadLimit { name, value });
            }
        }
        Ok(())
    }
}

/// How the three per-axis peak accelerations are saturated (physics.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SaturationMode {
    /// Fig. 8: clamp each axis independently (default).
    #[default]
    PerAxis,
    /// Scale all three `a_m*` by one common factor ≤ 1 so the direction is preserved. Axes whose
    /// admissible interval excludes 0 (only when |v_i| > v_max) are then clamped per axis.
    Isotropic,
}

/// Reference state p, v, a, j at one instant (each per Cartesian axis, SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefState {
    /// Position (m).
    pub p: Vector3<f64>,
    /// Velocity (m/s).
    pub v: Vector3<f64>,
    /// Acceleration (m/s²).
    pub a: Vector3<f64>,
    /// Jerk (m/s³).
    pub j: Vector3<f64>,
}

/// One sinusoidal-jerk segment, a plain value: physics.md §5, eqs. (52)–(56).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start time t0 (s).
    pub t0: f64,
    /// Duration T (s), > 0.
    pub duration: f64,
    /// Initial position p_i (m).
    pub p_i: Vector3<f64>,
    /// Initial velocity v_i (m/s).
    pub v_i: Vector3<f64>,
    /// Peak acceleration a_m = a(½) per axis (m/s²), eq. (56).
    pub a_m: Vector3<f64>,
}

impl Segment {
    /// A segment at rest at `p` (v_i = 0, a_m = 0): the initial reference of physics.md §5.
    pub fn rest(t0: f64, duration: f64, p: Vector3<f64>) -> Self {
        Self {
            t0,
            duration,
            p_i: p,
            v_i: Vector3::zeros(),
            a_m: Vector3::zeros(),
        }
    }

    /// Peak jerk j_m = π a_m / T, reached at τ = ¼: physics.md §5, eq. (56).
    pub fn j_m(&self) -> Vector3<f64> {
        self.a_m * (PI / self.duration)
    }

    /// End time t0 + T.
    pub fn t_end(&self) -> f64 {
        self.t0 + self.duration
    }

    /// State at phase τ ∈ [0, 1]: physics.md §5, eqs. (52)–(55) with j_m = π a_m / T.
    /// Outside [0, 1] the constant-velocity extrapolation of the module doc is used.
    pub fn at_phase(&self, tau: f64) -> RefState {
        let t = self.duration;
        if tau < 0.0 {
            return RefState {
                p: self.p_i + self.v_i * (t * tau),
                v: self.v_i,
                a: Vector3::zeros(),
                j: Vector3::zeros(),
            };
        }
        if tau > 1.0 {
            let end = self.at_phase(1.0);
            return RefState {
                p: end.p + end.v * (t * (tau - 1.0)),
                v: end.v,
                a: Vector3::zeros(),
                j: Vector3::zeros(),
            };
        }
        let w = 2.0 * PI * tau;
        let (s, c) = w.sin_cos();
        // With j_m = π a_m / T: T j_m / 2π = a_m / 2, T² j_m / 2π = a_m T / 2, T³ j_m / 2π = a_m T² / 2.
        RefState {
            j: self.j_m() * s,
            a: self.a_m * (0.5 * (1.0 - c)),
            v: self.v_i + self.a_m * (0.5 * t * (tau - s / (2.0 * PI))),
            p: self.p_i
                + self.v_i * (t * tau)
                + self.a_m * (0.5 * t * t * (0.5 * tau * tau + (c - 1.0) / (4.0 * PI * PI))),
        }
    }

    /// State at time `t`, with τ = (t − t0)/T (physics.md §5); see [`Segment::at_phase`].
    pub fn eval(&self, t: f64) -> RefState {
        self.at_phase((t - self.t0) / self.duration)
    }

    /// End state: p(1) = p_i + v_i T + a_m T²/4 (eq. (57)), v(1) = v_i + a_m T/2 (eq. (58)),
    /// a(1) = j(1) = 0 (exact, not evaluated through the sine).
    pub fn end(&self) -> RefState {
        let t = self.duration;
        RefState {
            p: self.p_i + self.v_i * t + self.a_m * (0.25 * t * t),
            v: self.v_i + self.a_m * (0.5 * t),
            a: Vector3::zeros(),
            j: Vector3::zeros(),
        }
    }
}

/// Admissible interval [lo, hi] of a_m for one axis: physics.md §5, Fig. 8 bounds
/// `lo = max(−a_lim, −j_lim T/π, 2(−v_max − v_i)/T)`, `hi = min(a_lim, j_lim T/π, 2(v_max − v_i)/T)`.
pub fn accel_bounds(v_i: f64, duration: f64, limits: &Limits) -> (f64, f64) {
    let a_j = limits.j_lim * duration / PI;
    let lo = (-limits.a_lim)
        .max(-a_j)
        .max(2.0 * (-limits.v_max - v_i) / duration);
    let hi = limits
        .a_lim
        .min(a_j)
        .min(2.0 * (limits.v_max - v_i) / duration);
    (lo, hi)
}

/// Clamps `a` to [lo, hi]; if lo > hi (only when |v_i| > v_max) returns the bound nearer to `a`
/// (physics.md §5).
fn clamp_fig8(a: f64, lo: f64, hi: f64) -> f64 {
    if lo > hi {
        if (a - lo).abs() <= (a - hi).abs() {
            lo
        } else {
            hi
        }
    } else {
        a.clamp(lo, hi)
    }
}

/// A planned segment with its saturation record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Planned {
    /// The segment actually executed.
    pub segment: Segment,
    /// Unsaturated demand a_m* = 4 (p_f − p_i − v_i T)/T², eq. (57).
    pub a_m_star: Vector3<f64>,
    /// Per axis: a_m differs from a_m* (the target p_f is not reached this period).
    pub saturated: [bool; 3],
}

impl Planned {
    /// True if any axis was saturated.
    pub fn any_saturated(&self) -> bool {
        self.saturated.iter().any(|&s| s)
    }
}

fn check_finite(what: &'static str, v: &Vector3<f64>, t: f64) -> Result<(), PlannerError> {
    match v.iter().find(|x| !x.is_finite()) {
        Some(&value) => Err(PlannerError::NonFinite { what, value, t }),
        None => Ok(()),
    }
}

/// Plans one segment from (p_i, v_i) at `t0` towards `p_f`: physics.md §5, eq. (57) for a_m*, then
/// the Fig. 8 saturation. If clamped, the segment ends at p_f' = p_i + v_i T + a_m T²/4 instead.
///
/// # Example
/// From rest with a target 0.1 m away, MAS binds (physics.md §8 T-P2):
/// ```
/// use models::planner::{Limits, SaturationMode, T_VISUAL, plan_segment};
/// use nalgebra::Vector3;
/// let p_i = Vector3::new(0.0, 0.0, -0.75);
/// let p_f = p_i + Vector3::new(0.1, 0.0, 0.0);
/// let planned = plan_segment(0.0, T_VISUAL, p_i, Vector3::zeros(), p_f, &Limits::default(),
///     SaturationMode::PerAxis)?;
/// approx::assert_relative_eq!(planned.segment.a_m.x, 20.0);
/// approx::assert_relative_eq!(planned.segment.end().p.x - p_i.x, 3.4722e-4, max_relative = 1e-4);
/// # Ok::<(), models::planner::PlannerError>(())
/// ```
pub fn plan_segment(
    t0: f64,
    duration: f64,
    p_i: Vector3<f64>,
    v_i: Vector3<f64>,
    p_f: Vector3<f64>,
    limits: &Limits,
    mode: SaturationMode,
) -> Result<Planned, PlannerError> {
    if !(duration.is_finite() && duration > 0.0) {
        return Err(PlannerError::BadDuration(duration));
    }
    limits.validate()?;
    if !t0.is_finite() {
        return Err(PlannerError::NonFinite {
            what: "t0",
            value: t0,
            t: t0,
        });
    }
    check_finite("p_i", &p_i, t0)?;
    check_finite("v_i", &v_i, t0)?;
    check_finite("p_f", &p_f, t0)?;

    let a_star = (p_f - p_i - v_i * duration) * (4.0 / (duration * duration));
    let bounds: [(f64, f64); 3] = std::array::from_fn(|i| accel_bounds(v_i[i], duration, limits));
    let mut a_m = a_star;
    if mode == SaturationMode::Isotropic {
        let mut s = 1.0_f64;
        for i in 0..3 {
            let (lo, hi) = bounds[i];
            if lo <= 0.0 && hi >= 0.0 {
                if a_star[i] > hi {
                    s = s.min(hi / a_star[i]);
                } else if a_star[i] < lo {
                    s = s.min(lo / a_star[i]);
                }
            }
        }
        a_m *= s;
    }
    for i in 0..3 {
        a_m[i] = clamp_fig8(a_m[i], bounds[i].0, bounds[i].1);
    }
    let saturated = std::array::from_fn(|i| a_m[i] != a_star[i]);
    Ok(Planned {
        segment: Segment {
            t0,
            duration,
            p_i,
            v_i,
            a_m,
        },
        a_m_star: a_star,
        saturated,
    })
}

/// Planner settings (physics.md §5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannerConfig {
    /// Segment duration T (s), default 1/120.
    pub period: f64,
    /// Velocity, acceleration and jerk limits.
    pub limits: Limits,
    /// Per-axis (Fig. 8, default) or isotropic saturation.
    pub mode: SaturationMode,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            period: T_VISUAL,
            limits: Limits::default(),
            mode: SaturationMode::PerAxis,
        }
    }
}

/// The trajectory planner's state: the current segment, chained from the reference state
/// (physics.md §5: initially the measured P at rest).
#[derive(Debug, Clone, PartialEq)]
pub struct Planner {
    config: PlannerConfig,
    last: Planned,
}

impl Planner {
    /// Starts at rest at the measured platform position `p_measured` at time `t0`.
    pub fn new(
        config: PlannerConfig,
        t0: f64,
        p_measured: Vector3<f64>,
    ) -> Result<Self, PlannerError> {
        if !(config.period.is_finite() && config.period > 0.0) {
            return Err(PlannerError::BadDuration(config.period));
        }
        config.limits.validate()?;
        check_finite("p_measured", &p_measured, t0)?;
        let segment = Segment::rest(t0, config.period, p_measured);
        Ok(Self {
            config,
            last: Planned {
                segment,
                a_m_star: Vector3::zeros(),
                saturated: [false; 3],
            },
        })
    }

    /// The settings.
    pub fn config(&self) -> &PlannerConfig {
        &self.config
    }

    /// The current segment.
    pub fn segment(&self) -> &Segment {
        &self.last.segment
    }

    /// The last planning result (segment, a_m*, saturation flags).
    pub fn last(&self) -> &Planned {
        &self.last
    }

    /// Reference state at `t` from the current segment (extrapolated past its end).
    pub fn reference(&self, t: f64) -> RefState {
        self.last.segment.eval(t)
    }

    /// Starts a new segment at `t_k` from the reference state at `t_k` towards `p_f`
    /// (physics.md §5, eq. (57) and Fig. 8).
    pub fn update(&mut self, t_k: f64, p_f: Vector3<f64>) -> Result<&Planned, PlannerError> {
        let r = self.reference(t_k);
        self.last = plan_segment(
            t_k,
            self.config.period,
            r.p,
            r.v,
            p_f,
            &self.config.limits,
            self.config.mode,
        )?;
        Ok(&self.last)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Tiny seeded generator for test inputs (splitmix64).
    struct Seq(u64);
    impl Seq {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }
        fn sym(&mut self, s: f64) -> Vector3<f64> {
            Vector3::new(
                s * (2.0 * self.next() - 1.0),
                s * (2.0 * self.next() - 1.0),
                s * (2.0 * self.next() - 1.0),
            )
        }
    }

    #[test]
    fn t_p1_segment_identities() {
        let t = T_VISUAL;
        let j_lim = Limits::default().j_lim;
        let mut rng = Seq(7);
        let mut max_deriv_rel = 0.0_f64;
        for _ in 0..50 {
            let seg = Segment {
                t0: 0.3,
                duration: t,
                p_i: rng.sym(0.3),
                v_i: rng.sym(3.0),
                a_m: rng.sym(20.0),
            };
            let s0 = seg.at_phase(0.0);
            let s1 = seg.at_phase(1.0);
            for i in 0..3 {
                assert!(s0.a[i].abs() < 1e-12 && s1.a[i].abs() < 1e-12);
                assert!(s0.j[i].abs() < 1e-12 * j_lim && s1.j[i].abs() < 1e-12 * j_lim);
            }
            let p1 = seg.p_i + seg.v_i * t + seg.a_m * (t * t / 4.0);
            let v1 = seg.v_i + seg.a_m * (t / 2.0);
            assert!((s1.p - p1).amax() < 1e-12);
            assert!((s1.v - v1).amax() < 1e-12);
            assert!((seg.end().p - s1.p).amax() < 1e-12);
            // Peaks: a at τ = ½ equals a_m, j at τ = ¼ equals π a_m / T, and sampled maxima agree.
            assert!((seg.at_phase(0.5).a - seg.a_m).amax() < 1e-12);
            let jq = seg.at_phase(0.25).j;
            for i in 0..3 {
                assert_relative_eq!(jq[i], PI * seg.a_m[i] / t, max_relative = 1e-12);
                let (mut amax, mut jmax) = (0.0_f64, 0.0_f64);
                for s in 0..=1000 {
                    let st = seg.at_phase(s as f64 / 1000.0);
                    amax = amax.max(st.a[i].abs());
                    jmax = jmax.max(st.j[i].abs());
                }
                assert_relative_eq!(amax, seg.a_m[i].abs(), max_relative = 1e-12);
                assert_relative_eq!(jmax, (PI * seg.a_m[i] / t).abs(), max_relative = 1e-12);
            }
            // Central differences in time: d/dt p = v, d/dt v = a, d/dt a = j.
            let eps = 1e-7;
            for &tau in &[0.1, 0.33, 0.5, 0.77, 0.9] {
                let tc = seg.t0 + tau * t;
                let (m, c, p) = (seg.eval(tc - eps), seg.eval(tc), seg.eval(tc + eps));
                for (num, ana, scale) in [
                    ((p.p - m.p) / (2.0 * eps), c.v, 3.0),
                    ((p.v - m.v) / (2.0 * eps), c.a, 20.0),
                    ((p.a - m.a) / (2.0 * eps), c.j, 20.0 * PI / t),
                ] {
                    let rel = (num - ana).amax() / scale;
                    max_deriv_rel = max_deriv_rel.max(rel);
                }
            }
        }
        println!("T-P1: max derivative mismatch (relative to scale) = {max_deriv_rel:.2e}");
        assert!(max_deriv_rel < 1e-6);
    }

    #[test]
    fn t_p2_saturation() {
        let t = T_VISUAL;
        let lim = Limits::default();
        // From rest, 0.1 m away: MAS binds.
        let p_i = Vector3::new(0.0, 0.0, -0.75);
        let pl = plan_segment(
            0.0,
            t,
            p_i,
            Vector3::zeros(),
            p_i + Vector3::new(0.1, 0.0, 0.0),
            &lim,
            SaturationMode::PerAxis,
        )
        .expect("valid inputs");
        let dp = pl.segment.end().p - p_i;
        println!(
            "T-P2: a_m = {:.6}, p_f' - p_i = {:.6e} m",
            pl.segment.a_m.x, dp.x
        );
        assert_relative_eq!(pl.segment.a_m.x, 20.0, max_relative = 1e-12);
        assert_relative_eq!(dp.x, 20.0 * t * t / 4.0, max_relative = 1e-12);
        assert_relative_eq!(dp.x, 3.4722e-4, max_relative = 1e-4);
        assert_eq!(pl.saturated, [true, false, false]);
        // Near the velocity limit: a_m = 2 (4 − 3.95)/T = 12 and v(1) = 4.
        let v_i = Vector3::new(3.95, 0.0, 0.0);
        let pl = plan_segment(
            0.0,
            t,
            p_i,
            v_i,
            p_i + Vector3::new(0.1, 0.0, 0.0),
            &lim,
            SaturationMode::PerAxis,
        )
        .expect("valid inputs");
        println!(
            "T-P2: a_m = {:.6}, v(1) = {:.6}",
            pl.segment.a_m.x,
            pl.segment.end().v.x
        );
        assert_relative_eq!(pl.segment.a_m.x, 12.0, max_relative = 1e-9);
        assert_relative_eq!(pl.segment.end().v.x, 4.0, max_relative = 1e-12);
        // Jerk-limited: |a_m| ≤ 5000 T/π = 13.26.
        let lim_j = Limits {
            j_lim: 5000.0,
            ..lim
        };
        let pl = plan_segment(
            0.0,
            t,
            p_i,
            Vector3::zeros(),
            p_i - Vector3::new(0.1, 0.1, 0.1),
            &lim_j,
            SaturationMode::PerAxis,
        )
        .expect("valid inputs");
        println!("T-P2: jerk-limited a_m = {:.4}", pl.segment.a_m.x);
        assert_relative_eq!(pl.segment.a_m.x, -5000.0 * t / PI, max_relative = 1e-12);
        assert_relative_eq!(pl.segment.a_m.x, -13.26, max_relative = 1e-3);
        // Isotropic: direction kept, the largest axis on its bound.
        let d = Vector3::new(0.1, -0.05, 0.02);
        let pl = plan_segment(
            0.0,
            t,
            p_i,
            Vector3::zeros(),
            p_i + d,
            &lim,
            SaturationMode::Isotropic,
        )
        .expect("valid inputs");
        assert_relative_eq!(pl.segment.a_m.x, 20.0, max_relative = 1e-12);
        assert_relative_eq!(pl.segment.a_m.normalize(), d.normalize(), epsilon = 1e-12);
        // |v_i| > v_max: lo > hi, the bound nearer to a_m* is taken and v comes back under v_max.
        let pl = plan_segment(
            0.0,
            t,
            p_i,
            Vector3::new(4.5, 0.0, 0.0),
            p_i + Vector3::new(0.0375, 0.0, 0.0),
            &lim,
            SaturationMode::PerAxis,
        )
        .expect("valid inputs");
        assert_relative_eq!(pl.segment.a_m.x, -20.0, max_relative = 1e-12);
    }

    #[test]
    fn t_p3_continuity_over_chain() {
        let lim = Limits::default();
        let t = T_VISUAL;
        let mut rng = Seq(11);
        let mut pl = Planner::new(PlannerConfig::default(), 0.0, Vector3::new(0.0, 0.0, -0.75))
            .expect("valid config");
        let (mut jump, mut jump_j) = (0.0_f64, 0.0_f64);
        let (mut vmax, mut amax, mut jmax) = (0.0_f64, 0.0_f64, 0.0_f64);
        let mut prev = *pl.segment();
        for k in 1..=100 {
            let tk = k as f64 * t;
            let r = pl.reference(tk);
            // Random targets, some far (saturating), some near.
            let p_f = r.p + r.v * t + rng.sym(if k % 3 == 0 { 0.05 } else { 5e-4 });
            let seg = pl.update(tk, p_f).expect("finite target").segment;
            let (a, b) = (prev.eval(tk), seg.eval(tk));
            jump = jump
                .max((a.p - b.p).amax())
                .max((a.v - b.v).amax())
                .max((a.a - b.a).amax());
            jump_j = jump_j.max((a.j - b.j).amax());
            for s in 0..1000 {
                let st = seg.at_phase(s as f64 / 1000.0);
                vmax = vmax.max(st.v.amax());
                amax = amax.max(st.a.amax());
                jmax = jmax.max(st.j.amax());
            }
            prev = seg;
        }
        println!(
            "T-P3: max jump p/v/a {jump:.2e}, j {jump_j:.2e}; max |v| {vmax:.3} |a| {amax:.3} |j| {jmax:.1}"
        );
        assert!(jump < 1e-12);
        assert!(jump_j < 1e-12 * lim.j_lim);
        assert!(vmax <= lim.v_max * (1.0 + 1e-12));
        assert!(amax <= lim.a_lim * (1.0 + 1e-12));
        assert!(jmax <= lim.j_lim * (1.0 + 1e-12));
    }

    #[test]
    fn extrapolation_and_bad_input() {
        let seg = Segment {
            t0: 1.0,
            duration: T_VISUAL,
            p_i: Vector3::new(0.1, 0.2, -0.7),
            v_i: Vector3::new(1.0, 0.0, -1.0),
            a_m: Vector3::new(10.0, -5.0, 0.0),
        };
        let end = seg.end();
        let after = seg.eval(seg.t_end() + 0.01);
        assert!((after.p - (end.p + end.v * 0.01)).amax() < 1e-12);
        assert_eq!(after.v, end.v);
        let before = seg.eval(0.99);
        assert!((before.p - (seg.p_i - seg.v_i * 0.01)).amax() < 1e-12);
        let lim = Limits::default();
        let z = Vector3::zeros();
        let nan = Vector3::new(0.0, f64::NAN, 0.0);
        assert!(matches!(
            plan_segment(0.0, T_VISUAL, z, z, nan, &lim, SaturationMode::PerAxis),
            Err(PlannerError::NonFinite { what: "p_f", .. })
        ));
        assert!(matches!(
            plan_segment(0.0, 0.0, z, z, z, &lim, SaturationMode::PerAxis),
            Err(PlannerError::BadDuration(_))
        ));
        let bad = Limits { a_lim: -1.0, ..lim };
        assert!(matches!(
            plan_segment(0.0, T_VISUAL, z, z, z, &bad, SaturationMode::PerAxis),
            Err(PlannerError::BadLimit { name: "a_lim", .. })
        ));
    }
}
