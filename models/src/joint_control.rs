//! Joint controller (physics.md §7): computed-torque feed-forward plus PD at Δ = 0.5 ms, with
//! torque saturation.
//!
//! At its tick t the controller evaluates the planner segment at t (τ = (t − t0)/T, segments
//! start at t_k even between joint ticks) and computes
//! `θ_d = IK(P_d)`, `θ̇_d = J⁻¹(θ_d) Ṗ_d`, `τ_ff = ID(P_d, Ṗ_d, P̈_d)` (§3.3, F = 0) and
//! `τ = sat_{±τ_max}(τ_ff + K_p (θ_d − θ) + K_d (θ̇_d − θ̇))`. The torque is held until the next tick.
//! The optional 0.2 ms current-loop lag of §7 is not modelled (ideal torque source).

use crate::delta::{Delta, DeltaError};
use crate::planner::{RefState, Segment};
use nalgebra::Vector3;
use thiserror::Error;

/// Joint period Δ = 0.5 ms (physics.md §1).
pub const JOINT_PERIOD: f64 = 0.5e-3;

/// Errors of the joint controller.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum JointControlError {
    /// A gain or limit out of range.
    #[error("joint controller: parameter {name} = {value} is invalid ({why})")]
    BadGain {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What is required.
        why: &'static str,
    },
    /// A NaN or infinite measurement or time.
    #[error("joint controller: input {what} is not finite ({value}) at t = {t}")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// First offending component.
        value: f64,
        /// Simulation time.
        t: f64,
    },
    /// The desired position is unreachable or singular (IK, Jacobian or inverse dynamics).
    #[error("joint controller at t = {t}: desired P_d = {p_d:?} m: {source}")]
    Reference {
        /// Simulation time.
        t: f64,
        /// Desired platform position (m).
        p_d: [f64; 3],
        /// The delta error.
        #[source]
        source: DeltaError,
    },
}

/// Gains and limits (physics.md §7 defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointGains {
    /// K_p (N·m/rad), default 600.
    pub kp: f64,
    /// K_d (N·m·s/rad), default 20.
    pub kd: f64,
    /// τ_max (N·m), default 40.
    pub tau_max: f64,
    /// Computed-torque feed-forward on (default) or PD only.
    pub feed_forward: bool,
}

impl Default for JointGains {
    fn default() -> Self {
        Self {
            kp: 600.0,
            kd: 20.0,
            tau_max: 40.0,
            feed_forward: true,
        }
    }
}

impl JointGains {
    /// Checks K_p, K_d ≥ 0 and τ_max > 0, all finite.
    pub fn validate(&self) -> Result<(), JointControlError> {
        for (name, value) in [("kp", self.kp), ("kd", self.kd)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(JointControlError::BadGain {
                    name,
                    value,
                    why: "finite and >= 0",
                });
            }
        }
        if !(self.tau_max.is_finite() && self.tau_max > 0.0) {
            return Err(JointControlError::BadGain {
                name: "tau_max",
                value: self.tau_max,
                why: "finite and > 0",
            });
        }
        Ok(())
    }
}

/// Output of one joint tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointCommand {
    /// Saturated torque τ (N·m), held until the next tick.
    pub tau: Vector3<f64>,
    /// Torque before saturation (N·m).
    pub tau_unsaturated: Vector3<f64>,
    /// Feed-forward part τ_ff (N·m; zero when feed-forward is off).
    pub tau_ff: Vector3<f64>,
    /// Per joint: |τ| reached τ_max.
    pub saturated: [bool; 3],
    /// θ_d = IK(P_d) (rad).
    pub theta_d: Vector3<f64>,
    /// θ̇_d = J⁻¹(θ_d) Ṗ_d (rad/s).
    pub dtheta_d: Vector3<f64>,
    /// Reference (P_d, Ṗ_d, P̈_d, jerk) from the segment at t.
    pub reference: RefState,
}

impl JointCommand {
    /// True if any joint saturated.
    pub fn any_saturated(&self) -> bool {
        self.saturated.iter().any(|&s| s)
    }
}

/// The joint controller: gains only (it has no memory; the torque hold is the caller's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointController {
    gains: JointGains,
}

impl JointController {
    /// A controller with validated gains.
    pub fn new(gains: JointGains) -> Result<Self, JointControlError> {
        gains.validate()?;
        Ok(Self { gains })
    }

    /// The gains.
    pub fn gains(&self) -> &JointGains {
        &self.gains
    }

    /// One tick at `t`: physics.md §7 with the reference `segment.eval(t)`; `theta`, `dtheta`
    /// are the measured joints.
    pub fn evaluate(
        &self,
        delta: &Delta,
        segment: &Segment,
        t: f64,
        theta: &Vector3<f64>,
        dtheta: &Vector3<f64>,
    ) -> Result<JointCommand, JointControlError> {
        if !t.is_finite() {
            return Err(JointControlError::NonFinite {
                what: "t",
                value: t,
                t,
            });
        }
        for (what, v) in [("theta", theta), ("dtheta", dtheta)] {
            if let Some(&value) = v.iter().find(|x| !x.is_finite()) {
                return Err(JointControlError::NonFinite { what, value, t });
            }
        }
        let reference = segment.eval(t);
        let wrap = |source| JointControlError::Reference {
            t,
            p_d: reference.p.into(),
            source,
        };
        let id = delta
            .inverse_dynamics(&reference.p, &reference.v, &reference.a, &Vector3::zeros())
            .map_err(wrap)?;
        let g = &self.gains;
        let tau_ff = if g.feed_forward {
            id.tau
        } else {
            Vector3::zeros()
        };
        let tau_unsaturated = tau_ff + (id.theta - theta) * g.kp + (id.dtheta - dtheta) * g.kd;
        let tau = tau_unsaturated.map(|x| x.clamp(-g.tau_max, g.tau_max));
        Ok(JointCommand {
            saturated: std::array::from_fn(|i| tau_unsaturated[i].abs() >= g.tau_max),
            tau,
            tau_unsaturated,
            tau_ff,
            theta_d: id.theta,
            dtheta_d: id.dtheta,
            reference,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::delta::{DeltaParams, DeltaState};
    use crate::planner::{Planner, PlannerConfig, T_VISUAL};
    use crate::visual_control::{PlannerInterface, planner_target};

    struct Manoeuvre {
        max_err: f64,
        max_tau: f64,
        final_p: Vector3<f64>,
        final_ref: Vector3<f64>,
        any_saturated: bool,
    }

    /// The §7 reference manoeuvre: from home, u = (1.5, −1, 0.8) m/s for 30 periods then u = 0
    /// for 30, §6.5 interface; joint loop every 0.5 ms (t = j/2000), segments at t_k = k/120;
    /// plant RK4 with h = 1e-4 s, τ held over each joint period.
    fn manoeuvre(feed_forward: bool) -> Manoeuvre {
        let delta = DeltaParams::default().validate().expect("default delta");
        let home = delta.params().home;
        let ctrl = JointController::new(JointGains {
            feed_forward,
            ..JointGains::default()
        })
        .expect("valid gains");
        let mut planner = Planner::new(PlannerConfig::default(), 0.0, home).expect("valid planner");
        let mut x = DeltaState {
            theta: delta.ik(&home).expect("home"),
            dtheta: Vector3::zeros(),
        };
        let u_on = Vector3::new(1.5, -1.0, 0.8);
        let (mut max_err, mut max_tau, mut any_saturated) = (0.0_f64, 0.0_f64, false);
        let mut k = 0u32; // next visual period to start
        for j in 0..1000u32 {
            let t = j as f64 / 2000.0;
            // Segments whose start t_k = k/120 ≤ t (exact integer test: 50 k ≤ 3 j).
            while k < 60 && 50 * k <= 3 * j {
                let tk = k as f64 / 120.0;
                let r = planner.reference(tk);
                let u = if k < 30 { u_on } else { Vector3::zeros() };
                let p_f = planner_target(PlannerInterface::HalfSum, T_VISUAL, &r.p, &r.v, &u);
                planner.update(tk, p_f).expect("finite target");
                k += 1;
            }
            let cmd = ctrl
                .evaluate(&delta, planner.segment(), t, &x.theta, &x.dtheta)
                .expect("reachable reference");
            max_err = max_err.max((cmd.theta_d - x.theta).amax());
            max_tau = max_tau.max(cmd.tau.amax());
            any_saturated |= cmd.any_saturated();
            for _ in 0..5 {
                x = delta
                    .rk4_step(&x, &cmd.tau, &Vector3::zeros(), 1e-4)
                    .expect("regular motion");
            }
        }
        Manoeuvre {
            max_err,
            max_tau,
            final_p: delta.fk(&x.theta).expect("assembled"),
            final_ref: planner.reference(0.5).p,
            any_saturated,
        }
    }

    #[test]
    fn t_d4_feed_forward_tracking() {
        let ff = manoeuvre(true);
        let pd = manoeuvre(false);
        let target = Vector3::new(0.375, -0.25, -0.55);
        println!(
            "T-D4: FF max |θ_d − θ| = {:.3e} rad (ref 9.4e-5), max |τ| = {:.2} N·m (ref 22.7)",
            ff.max_err, ff.max_tau
        );
        println!(
            "T-D4: no FF max |θ_d − θ| = {:.3e} rad (ref 2.06e-2), ratio {:.0}, final error {:.2} mm (ref 2.2)",
            pd.max_err,
            pd.max_err / ff.max_err,
            (pd.final_p - target).norm() * 1e3
        );
        println!(
            "T-D4: final P (FF) = {:?}, reference {:?}",
            ff.final_p, ff.final_ref
        );
        assert!(ff.max_err < 5e-4);
        assert!(pd.max_err / ff.max_err > 50.0);
        assert!((ff.max_err - 9.4e-5).abs() < 0.05 * 9.4e-5);
        assert!((ff.max_tau - 22.7).abs() < 0.05);
        assert!((pd.max_err - 2.06e-2).abs() < 0.01 * 2.06e-2);
        assert!(((pd.final_p - target).norm() - 2.2e-3).abs() < 0.1e-3);
        assert!((ff.final_ref - target).amax() < 1e-9);
        assert!((ff.final_p - target).amax() < 1e-4);
        assert!(!ff.any_saturated);
    }

    #[test]
    fn saturation_flag_and_bad_input() {
        let delta = DeltaParams::default().validate().expect("default delta");
        let home = delta.params().home;
        let ctrl = JointController::new(JointGains::default()).expect("valid gains");
        let seg = Segment::rest(0.0, T_VISUAL, home);
        let theta = delta.ik(&home).expect("home");
        // At rest on the reference: τ = τ_ff = the static hold of §3.3.
        let cmd = ctrl
            .evaluate(&delta, &seg, 0.0, &theta, &Vector3::zeros())
            .expect("regular");
        assert!((cmd.tau - Vector3::repeat(-3.1801433541)).amax() < 1e-9);
        assert!(!cmd.any_saturated());
        // A 0.1 rad error asks 60 N·m more: saturated at −40 on that joint only.
        let off = theta + Vector3::new(0.1, 0.0, 0.0);
        let cmd = ctrl
            .evaluate(&delta, &seg, 0.0, &off, &Vector3::zeros())
            .expect("regular");
        assert_eq!(cmd.saturated, [true, false, false]);
        assert_eq!(cmd.tau.x, -40.0);
        assert!(cmd.tau_unsaturated.x < -40.0);
        let nan = Vector3::new(f64::NAN, 0.0, 0.0);
        assert!(matches!(
            ctrl.evaluate(&delta, &seg, 0.0, &nan, &Vector3::zeros()),
            Err(JointControlError::NonFinite { what: "theta", .. })
        ));
        let far = Segment::rest(0.0, T_VISUAL, Vector3::new(0.0, 0.0, -0.4));
        assert!(matches!(
            ctrl.evaluate(&delta, &far, 0.0, &theta, &Vector3::zeros()),
            Err(JointControlError::Reference { .. })
        ));
        assert!(
            JointController::new(JointGains {
                tau_max: 0.0,
                ..JointGains::default()
            })
            .is_err()
        );
    }
}
