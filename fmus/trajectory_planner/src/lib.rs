//! trajectory_planner: the sinusoidal-jerk Cartesian planner (physics.md §5, eqs. (52)–(58)).
//!
//! - Inputs: `p_f[1..3]` the target of the visual controller (m); `P_meas[1..3]` the measured
//!   platform position (m), used only before the first step, for the initial reference.
//! - Outputs at the communication point t_k: the segment started at t_k, `t0` (s), `duration`
//!   (s), `p_i[1..3]` (m), `v_i[1..3]` (m/s), `a_m[1..3]` (m/s²) and `saturated` (depend on p_f
//!   and, before the first step, P_meas); the reference of the previous segment at t_k,
//!   `p_ref[1..3]` (m), `v_ref[1..3]` (m/s), which the visual controller reads (depend on P_meas
//!   only, through the initial reference).
//! - Periodic: `period` T (s, default 1/120 = `T_VISUAL`; its own tick clock; any communication step, fmu-kit).
//!
//! Initialise (§5): the reference is at rest at P_meas. Output at t_k, with S the segment in
//! force before t_k: `(p_ref, v_ref) = S(t_k)`, and the new segment from `(p_i, v_i) = S(t_k)`
//! with `a_m* = 4 (p_f − p_i − v_i T)/T²` clamped by the Fig. 8 limits (per axis, or one common
//! factor when `isotropic`), `saturated` = some axis clamped (`models::planner::plan_segment`,
//! as `Planner::update` in `models::closed_loop`). Update: the new segment is in force.
//! Time: the segment planned in fmi2DoStep starts at the master's communication point t_k; the
//! point an output read belongs to is tick n of `fmu_support::TickClock` (t_start + (n p)/q with
//! T = p/q, rounded once as the master's rational clock is; n·T when T has no such fraction).
//! Errors: v_max, a_lim or j_lim ≤ 0, period ≤ 0.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variability, Variable,
    export_fmi2,
};
use fmu_support::{TickClock, pick};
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
    /// The period T and the time of step n.
    clock: TickClock,
    steps: u64,
    /// The segment in force; `None` before the first step (then: at rest at P_meas).
    segment: Option<Segment>,
    out: Option<(RefState, Planned)>,
}

impl TrajectoryPlanner {
    /// The reference at t from the segment in force, and the segment planned at t (§5).
    fn plan(&self, v: &Values, t: f64) -> Result<(RefState, Planned), ModelError> {
        let period = self.clock.period();
        let rest = || Segment::rest(t, period, Vector3::from(v.reals(P_MEAS)));
        let r = self.segment.unwrap_or_else(rest).eval(t);
        let p_f = Vector3::from(v.reals(P_F));
        let planned = plan_segment(t, period, r.p, r.v, p_f, &self.limits, self.mode)
            .map_err(|e| ModelError::new(e.to_string()))?;
        Ok((r, planned))
    }
}

impl Model for TrajectoryPlanner {
    const INFO: ModelInfo = ModelInfo::periodic(
        "trajectory_planner",
        "Sinusoidal-jerk trajectory planner with MVS/MAS/MJS saturation (physics.md §5).",
        NUM,
        DEN,
    )
    .stop_time(1.0)
    .period_parameter("period");

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = &[
        Variable::real("v_max", V_MAX).parameter().start(4.0).unit("m/s").desc("Velocity limit per axis MVS (> 0)"),
        Variable::real("a_lim", A_LIM).parameter().start(20.0).unit("m/s2").desc("Acceleration limit per axis MAS (> 0)"),
        Variable::real("j_lim", J_LIM).parameter().start(8000.0).unit("m/s3").desc("Jerk limit per axis MJS (> 0)"),
        Variable::boolean("isotropic", ISOTROPIC).parameter().start_bool(false).desc("Scale the three a_m by one factor (keeps the direction) instead of Fig. 8 per axis"),
        Variable::real("period", PERIOD).parameter().start(T_VISUAL).unit("s").desc("Planner period T (> 0), the segment duration; it samples on this clock whatever the communication step"),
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
        let clock = TickClock::new(fmu_support::period(v, PERIOD)?);
        let mode = if v.boolean(ISOTROPIC) {
            SaturationMode::Isotropic
        } else {
            SaturationMode::PerAxis
        };
        Ok(TrajectoryPlanner {
            limits,
            mode,
            clock,
            steps: 0,
            segment: None,
            out: None,
        })
    }

    fn initialize(&mut self, _: &Values, t0: f64) -> Result<(), ModelError> {
        self.clock.t_start = t0;
        Ok(())
    }

    fn outputs(&mut self, v: &Values) -> Result<(), ModelError> {
        // The master's time k/R of this point exactly: n p/q is rounded once, as k/R is.
        self.out = Some(self.plan(v, self.clock.time(self.steps))?);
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
        Some(self.clock.period())
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.clock.t_start);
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
        (self.clock.t_start, self.steps) = (r.f64()?, r.u64()?);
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
        assert_eq!(
            (m.limits, m.mode, m.clock.period()),
            (d.limits, d.mode, d.period)
        );
        assert_eq!(m.clock.fraction(), Some((NUM, DEN)));
    }
}

export_fmi2!(TrajectoryPlanner);
