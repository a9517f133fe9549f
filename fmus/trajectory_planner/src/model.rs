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
//! point an output read belongs to is tick n of the kit's `fmu_kit::TickClock` (t_start + (n p)/q with
//! T = p/q, rounded once as the master's rational clock is; n·T when T has no such fraction).
//! Errors: v_max, a_lim or j_lim ≤ 0, period ≤ 0.

use fmu_kit::{Model, ModelError, ModelInfo, Value, Values, Variable, read};
use models::planner::{Limits, Planned, RefState, SaturationMode, Segment, T_VISUAL, plan_segment};
use nalgebra::Vector3;

/// The default period T = NUM/DEN s (= `T_VISUAL`).
const NUM: u64 = 1;
const DEN: u64 = 120;

fmu_kit::table! { TABLE {
    V_MAX = real("v_max", 0).parameter().start(4.0).unit("m/s").desc("Velocity limit per axis MVS (> 0)");
    A_LIM = real("a_lim", 1).parameter().start(20.0).unit("m/s2").desc("Acceleration limit per axis MAS (> 0)");
    J_LIM = real("j_lim", 2).parameter().start(8000.0).unit("m/s3").desc("Jerk limit per axis MJS (> 0)");
    ISOTROPIC = boolean("isotropic", 3).parameter().start_bool(false)
        .desc("Scale the three a_m by one factor (keeps the direction) instead of Fig. 8 per axis");
    PERIOD = real("period", 28).parameter().start(T_VISUAL).unit("s")
        .desc("Planner period T (> 0), the segment duration; it samples on this clock whatever the communication step");
    // The origin is outside the delta's workspace (the base plane): a target or platform
    // at 0 is a master that has not propagated yet (fmu-kit `zero_is_unset`).
    P_F = real("p_f", 4).vector(3).input().starts(&[0.0, 0.0, -0.75]).zero_is_unset().unit("m")
        .descs(&["Target x from the visual controller", "Target y", "Target z"]);
    P_MEAS = real("P_meas", 7).vector(3).input().starts(&[0.0, 0.0, -0.75]).zero_is_unset().unit("m")
        .descs(&["Measured platform x (initial reference only)", "Measured platform y", "Measured platform z"]);
    T0 = real("t0", 10).sampled().depends_on(&[P_F, P_MEAS]).unit("s").desc("Start time of the segment started now");
    DURATION = real("duration", 11).sampled().depends_on(&[P_F, P_MEAS]).unit("s").desc("Segment duration T");
    P_I = real("p_i", 12).vector(3).sampled().depends_on(&[P_F, P_MEAS]).unit("m").desc("Segment initial position {x}");
    V_I = real("v_i", 15).vector(3).sampled().depends_on(&[P_F, P_MEAS]).unit("m/s").desc("Segment initial velocity {x}");
    A_M = real("a_m", 18).vector(3).sampled().depends_on(&[P_F, P_MEAS]).unit("m/s2").desc("Segment peak acceleration {x}");
    SATURATED = boolean("saturated", 21).output().depends_on(&[P_F, P_MEAS]).desc("Some axis was clamped: p_f is not reached this period");
    P_REF = real("p_ref", 22).vector(3).sampled().depends_on(&[P_MEAS]).unit("m")
        .descs(&["Reference position x now (previous segment)", "Reference position y now", "Reference position z now"]);
    V_REF = real("v_ref", 25).vector(3).sampled().depends_on(&[P_MEAS]).unit("m/s")
        .descs(&["Reference velocity x now (previous segment)", "Reference velocity y now", "Reference velocity z now"]);
}}

/// The planner: limits, the segment in force, and what the current communication point shows.
#[derive(Clone, Debug)]
pub struct TrajectoryPlanner {
    limits: Limits,
    mode: SaturationMode,
    /// The period T (s).
    period: f64,
    /// The segment in force; `None` before the first step (then: at rest at P_meas).
    segment: Option<Segment>,
    out: Option<(RefState, Planned)>,
}

impl TrajectoryPlanner {
    /// The reference at t from the segment in force, and the segment planned at t (§5).
    fn plan(&self, v: &Values, t: f64) -> Result<(RefState, Planned), ModelError> {
        let period = self.period;
        let rest = || Segment::rest(t, period, v.vector(P_MEAS));
        let r = self.segment.unwrap_or_else(rest).eval(t);
        let p_f = v.vector(P_F);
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

    const VARIABLES: &'static [Variable] = fmu_kit::variables![TABLE];

    /// The segment in force (t0, T, p_i, v_i, a_m).
    type State = Option<(f64, f64, Vector3<f64>, Vector3<f64>, Vector3<f64>)>;

    fn new(v: &Values) -> Result<Self, ModelError> {
        let limits = Limits {
            v_max: v.real(V_MAX),
            a_lim: v.real(A_LIM),
            j_lim: v.real(J_LIM),
        };
        limits
            .validate()
            .map_err(|e| ModelError::new(e.to_string()))?;
        let period = fmu_support::period(v, PERIOD)?;
        let mode = if v.boolean(ISOTROPIC) {
            SaturationMode::Isotropic
        } else {
            SaturationMode::PerAxis
        };
        Ok(TrajectoryPlanner {
            limits,
            mode,
            period,
            segment: None,
            out: None,
        })
    }

    fn outputs(&mut self, v: &Values, t: f64) -> Result<(), ModelError> {
        // t is the master's time k/R of this point exactly (the kit's tick clock).
        self.out = Some(self.plan(v, t)?);
        Ok(())
    }

    fn step(&mut self, v: &Values, t: f64, _: f64) -> Result<(), ModelError> {
        self.segment = Some(self.plan(v, t)?.1.segment);
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        let (r, planned) = self.out.as_ref()?;
        let s = &planned.segment;
        read!(vr;
            T0 => s.t0,
            DURATION => s.duration,
            P_I => s.p_i,
            V_I => s.v_i,
            A_M => s.a_m,
            SATURATED => planned.any_saturated(),
            P_REF => r.p,
            V_REF => r.v,
        )
    }

    fn state(&self) -> Self::State {
        (self.segment).map(|s| (s.t0, s.duration, s.p_i, s.v_i, s.a_m))
    }

    fn restore(&mut self, segment: Self::State) -> Result<(), ModelError> {
        self.segment = segment.map(|(t0, duration, p_i, v_i, a_m)| Segment {
            t0,
            duration,
            p_i,
            v_i,
            a_m,
        });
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
        assert_eq!(
            fmu_kit::TickClock::new(m.period).fraction(),
            Some((NUM, DEN))
        );
    }
}
