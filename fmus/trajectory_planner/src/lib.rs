//! trajectory_planner: the sinusoidal-jerk Cartesian planner (physics.md §5, eqs. (52)–(58)).
//!
//! - Inputs: `p_f[1..3]` the target of the visual controller (m); `P_meas[1..3]` the measured
//!   platform position (m), used only before the first step, for the initial reference.
//! - Outputs at the communication point t_k: the segment started at t_k, `t0` (s), `duration`
//!   (s), `p_i[1..3]` (m), `v_i[1..3]` (m/s), `a_m[1..3]` (m/s²) and `saturated` (depend on p_f
//!   and, before the first step, P_meas); the reference of the previous segment at t_k,
//!   `p_ref[1..3]` (m), `v_ref[1..3]` (m/s), which the visual controller reads (depend on P_meas
//!   only, through the initial reference).
//! - Periodic: `period` T (s, default 1/120 = `T_VISUAL`; fmi2DoStep accepts only that step).
//!
//! Initialise (§5): the reference is at rest at P_meas. Output at t_k, with S the segment in
//! force before t_k: `(p_ref, v_ref) = S(t_k)`, and the new segment from `(p_i, v_i) = S(t_k)`
//! with `a_m* = 4 (p_f − p_i − v_i T)/T²` clamped by the Fig. 8 limits (per axis, or one common
//! factor when `isotropic`), `saturated` = some axis clamped (`models::planner::plan_segment`,
//! as `Planner::update` in `models::closed_loop`). Update: the new segment is in force.
//! Time: the segment planned in fmi2DoStep starts at the master's communication point t_k; the
//! point an output read belongs to is t_start + n T, computed as t_start + (n p)/q with T = p/q the
//! simplest fraction that rounds to T (1/120, 1/125 = 0.008 …), the double of the master's
//! rational clock (n·50/6000 rounds as n/120 does); a T with no such fraction (q ≤ 10⁶) uses n·T.
//! Errors: v_max, a_lim or j_lim ≤ 0, period ≤ 0.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variability, Variable,
    export_fmi2,
};
use models::planner::{Limits, Planned, RefState, SaturationMode, Segment, T_VISUAL, plan_segment};
use nalgebra::Vector3;

const V_MAX: u32 = 0;
const A_LIM: u32 = 1;
const J_LIM: u32 = 2;
const ISOTROPIC: u32 = 3;
const P_F: [u32; 3] = [4, 5, 6];
const P_MEAS: [u32; 3] = [7, 8, 9];
const T0: u32 = 10;
const DURATION: u32 = 11;
const P_I: [u32; 3] = [12, 13, 14];
const V_I: [u32; 3] = [15, 16, 17];
const A_M: [u32; 3] = [18, 19, 20];
const SATURATED: u32 = 21;
const P_REF: [u32; 3] = [22, 23, 24];
const V_REF: [u32; 3] = [25, 26, 27];
const PERIOD: u32 = 28;

/// The default period T = NUM/DEN s (= `T_VISUAL`).
const NUM: u64 = 1;
const DEN: u64 = 120;

/// The simplest fraction p/q (q ≤ 10⁶, a continued-fraction convergent) whose quotient
/// `p as f64 / q as f64` is exactly `x`: 1/120 for 1.0/120.0, 1/125 for 0.008.
fn exact_fraction(x: f64) -> Option<(u64, u64)> {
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

const SEG: &[&str] = &[
    "p_f[1]",
    "p_f[2]",
    "p_f[3]",
    "P_meas[1]",
    "P_meas[2]",
    "P_meas[3]",
];
const INIT: &[&str] = &["P_meas[1]", "P_meas[2]", "P_meas[3]"];

/// The planner: limits, the segment in force, and what the current communication point shows.
#[derive(Clone, Debug)]
pub struct TrajectoryPlanner {
    limits: Limits,
    mode: SaturationMode,
    /// The period T (s).
    period: f64,
    /// T = p/q exactly, when a fraction with q ≤ 10⁶ rounds to T.
    fraction: Option<(u64, u64)>,
    t_start: f64,
    steps: u64,
    /// The segment in force; `None` before the first step (then: at rest at P_meas).
    segment: Option<Segment>,
    out: Option<(RefState, Planned)>,
}

impl TrajectoryPlanner {
    /// The reference at t from the segment in force, and the segment planned at t (§5).
    fn plan(&self, v: &Values, t: f64) -> Result<(RefState, Planned), ModelError> {
        let rest = || Segment::rest(t, self.period, Vector3::from(v.reals(P_MEAS)));
        let r = self.segment.unwrap_or_else(rest).eval(t);
        let p_f = Vector3::from(v.reals(P_F));
        let planned = plan_segment(t, self.period, r.p, r.v, p_f, &self.limits, self.mode)
            .map_err(|e| ModelError::new(e.to_string()))?;
        Ok((r, planned))
    }
}

fn pick(vr: u32, vrs: [u32; 3], x: &Vector3<f64>) -> Option<f64> {
    vrs.iter().position(|&r| r == vr).map(|i| x[i])
}

impl Model for TrajectoryPlanner {
    const INFO: ModelInfo = ModelInfo::periodic(
        "trajectory_planner",
        "Sinusoidal-jerk trajectory planner with MVS/MAS/MJS saturation (physics.md §5).",
        NUM,
        DEN,
    )
    .stop_time(1.0);

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = &[
        Variable::real("v_max", V_MAX).parameter().start(4.0).unit("m/s").desc("Velocity limit per axis MVS (> 0)"),
        Variable::real("a_lim", A_LIM).parameter().start(20.0).unit("m/s2").desc("Acceleration limit per axis MAS (> 0)"),
        Variable::real("j_lim", J_LIM).parameter().start(8000.0).unit("m/s3").desc("Jerk limit per axis MJS (> 0)"),
        Variable::boolean("isotropic", ISOTROPIC).parameter().start_bool(false).desc("Scale the three a_m by one factor (keeps the direction) instead of Fig. 8 per axis"),
        Variable::real("period", PERIOD).parameter().start(T_VISUAL).unit("s").desc("Planner period T (> 0), the segment duration; the only accepted step size"),
        Variable::real("p_f[1]", P_F[0]).input().start(0.0).unit("m").desc("Target x from the visual controller"),
        Variable::real("p_f[2]", P_F[1]).input().start(0.0).unit("m").desc("Target y"),
        Variable::real("p_f[3]", P_F[2]).input().start(-0.75).unit("m").desc("Target z"),
        Variable::real("P_meas[1]", P_MEAS[0]).input().start(0.0).unit("m").desc("Measured platform x (initial reference only)"),
        Variable::real("P_meas[2]", P_MEAS[1]).input().start(0.0).unit("m").desc("Measured platform y"),
        Variable::real("P_meas[3]", P_MEAS[2]).input().start(-0.75).unit("m").desc("Measured platform z"),
        Variable::real("t0", T0).output().depends_on(SEG).variability(Variability::Discrete).unit("s").desc("Start time of the segment started now"),
        Variable::real("duration", DURATION).output().depends_on(SEG).variability(Variability::Discrete).unit("s").desc("Segment duration T"),
        Variable::real("p_i[1]", P_I[0]).output().depends_on(SEG).variability(Variability::Discrete).unit("m").desc("Segment initial position x"),
        Variable::real("p_i[2]", P_I[1]).output().depends_on(SEG).variability(Variability::Discrete).unit("m").desc("Segment initial position y"),
        Variable::real("p_i[3]", P_I[2]).output().depends_on(SEG).variability(Variability::Discrete).unit("m").desc("Segment initial position z"),
        Variable::real("v_i[1]", V_I[0]).output().depends_on(SEG).variability(Variability::Discrete).unit("m/s").desc("Segment initial velocity x"),
        Variable::real("v_i[2]", V_I[1]).output().depends_on(SEG).variability(Variability::Discrete).unit("m/s").desc("Segment initial velocity y"),
        Variable::real("v_i[3]", V_I[2]).output().depends_on(SEG).variability(Variability::Discrete).unit("m/s").desc("Segment initial velocity z"),
        Variable::real("a_m[1]", A_M[0]).output().depends_on(SEG).variability(Variability::Discrete).unit("m/s2").desc("Segment peak acceleration x"),
        Variable::real("a_m[2]", A_M[1]).output().depends_on(SEG).variability(Variability::Discrete).unit("m/s2").desc("Segment peak acceleration y"),
        Variable::real("a_m[3]", A_M[2]).output().depends_on(SEG).variability(Variability::Discrete).unit("m/s2").desc("Segment peak acceleration z"),
        Variable::boolean("saturated", SATURATED).output().depends_on(SEG).desc("Some axis was clamped: p_f is not reached this period"),
        Variable::real("p_ref[1]", P_REF[0]).output().depends_on(INIT).variability(Variability::Discrete).unit("m").desc("Reference position x now (previous segment)"),
        Variable::real("p_ref[2]", P_REF[1]).output().depends_on(INIT).variability(Variability::Discrete).unit("m").desc("Reference position y now"),
        Variable::real("p_ref[3]", P_REF[2]).output().depends_on(INIT).variability(Variability::Discrete).unit("m").desc("Reference position z now"),
        Variable::real("v_ref[1]", V_REF[0]).output().depends_on(INIT).variability(Variability::Discrete).unit("m/s").desc("Reference velocity x now (previous segment)"),
        Variable::real("v_ref[2]", V_REF[1]).output().depends_on(INIT).variability(Variability::Discrete).unit("m/s").desc("Reference velocity y now"),
        Variable::real("v_ref[3]", V_REF[2]).output().depends_on(INIT).variability(Variability::Discrete).unit("m/s").desc("Reference velocity z now"),
    ];

    fn new(v: &Values) -> Result<Self, ModelError> {
        let limits = Limits {
            v_max: v.real(V_MAX),
            a_lim: v.real(A_LIM),
            j_lim: v.real(J_LIM),
        };
        limits
            .validate()
            .map_err(|e| ModelError::new(e.to_string()))?;
        let period = v.real(PERIOD);
        if !(period.is_finite() && period > 0.0) {
            return Err(ModelError::new(format!(
                "parameter period = {period} is invalid: it must be finite and > 0 s"
            )));
        }
        let mode = if v.boolean(ISOTROPIC) {
            SaturationMode::Isotropic
        } else {
            SaturationMode::PerAxis
        };
        Ok(TrajectoryPlanner {
            limits,
            mode,
            period,
            fraction: exact_fraction(period),
            t_start: 0.0,
            steps: 0,
            segment: None,
            out: None,
        })
    }

    fn initialize(&mut self, _: &Values, t0: f64) -> Result<(), ModelError> {
        self.t_start = t0;
        Ok(())
    }

    fn outputs(&mut self, v: &Values) -> Result<(), ModelError> {
        // The master's time k/R of this point exactly: n p/q is rounded once, as k/R is.
        let t = self.t_start
            + match self.fraction {
                Some((p, q)) => (self.steps * p) as f64 / q as f64,
                None => self.steps as f64 * self.period,
            };
        self.out = Some(self.plan(v, t)?);
        Ok(())
    }

    fn step(&mut self, v: &Values, t: f64, _: f64) -> Result<(), ModelError> {
        self.segment = Some(self.plan(v, t)?.1.segment);
        self.steps += 1;
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let (r, planned) = self.out.as_ref()?;
        let s = &planned.segment;
        match vr {
            T0 => Some(s.t0),
            DURATION => Some(s.duration),
            _ => pick(vr, P_I, &s.p_i)
                .or_else(|| pick(vr, V_I, &s.v_i))
                .or_else(|| pick(vr, A_M, &s.a_m))
                .or_else(|| pick(vr, P_REF, &r.p))
                .or_else(|| pick(vr, V_REF, &r.v)),
        }
    }

    fn get_boolean(&self, vr: u32) -> Option<bool> {
        let (_, planned) = self.out.as_ref()?;
        (vr == SATURATED).then_some(planned.any_saturated())
    }

    fn period(&self) -> Option<f64> {
        Some(self.period)
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.t_start);
        w.u64(self.steps);
        w.bool(self.segment.is_some());
        if let Some(s) = &self.segment {
            w.f64s(&[s.t0, s.duration]);
            [s.p_i, s.v_i, s.a_m]
                .iter()
                .for_each(|x| w.f64s(x.as_slice()));
        }
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        (self.t_start, self.steps) = (r.f64()?, r.u64()?);
        self.segment = None;
        if r.bool()? {
            let mut times = [0.0; 2];
            r.f64s_into(&mut times)?;
            let mut x = [Vector3::zeros(); 3];
            for xi in &mut x {
                r.f64s_into(xi.as_mut_slice())?;
            }
            let [p_i, v_i, a_m] = x;
            self.segment = Some(Segment {
                t0: times[0],
                duration: times[1],
                p_i,
                v_i,
                a_m,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use models::planner::PlannerConfig;

    #[test]
    fn start_values_are_the_models_defaults() {
        let m = TrajectoryPlanner::new(&Values::from_starts(TrajectoryPlanner::VARIABLES))
            .expect("defaults are valid");
        let d = PlannerConfig::default();
        assert_eq!((m.limits, m.mode, m.period), (d.limits, d.mode, d.period));
        assert_eq!(m.fraction, Some((NUM, DEN)));
    }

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
}

export_fmi2!(TrajectoryPlanner);
