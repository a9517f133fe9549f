//! The monolithic ping-pong loop (physics.md §9.5 T-H4, T-H5): ball with paddle contact, camera,
//! hit-mode visual controller, §5 planner and either the ideal kinematic platform with an ideal
//! paddle attitude (T-H4) or the delta dynamics with the §7 joint controller and the §4 paddle
//! attitude module (T-H5).
//!
//! # Sampling semantics
//! Ticks of 1/6000 s, `t = k / 6000`; joint ticks k ≡ 0 (mod 3), visual ticks k ≡ 0 (mod 50),
//! attitude ticks k ≡ 0 (mod 6) (1 ms). At each tick, in this order:
//! 1. Platform P(t), Ṗ(t): the planner reference (kinematic) or FK(θ), Jθ̇ (dynamic).
//! 2. Visual ticks: the camera captures frame k from the true P and ball and releases frame
//!    k − r; the hit controller runs on it with P(t) and the reference at t; the planner starts
//!    its segment to p_f.
//! 3. Paddle attitude: ideal (R = R_d of the plan in force, R_0 before; ω = 0), or the module:
//!    at attitude ticks τ = −I(k_P e_R + k_D ω), e_R = vee(log(R_dᵀR)), held for 1 ms.
//! 4. Joint ticks (dynamic): the §7 controller on the segment in force; τ held 0.5 ms.
//! 5. Master events (joint or visual ticks): the ball latches P, Ṗ, R, ω (§9.3).
//! 6. Step: ball (with the paddle latch), plant and paddle body advance one tick by RK4/RKMK4.
//!
//! The landing point is the ball's first crossing of z_L after its first impact (or the first
//! at all, without impact), found by the §9.3 root on the dense output of that tick.

use crate::ball::{Ball, BallError, BallMode, BallParams, PaddleCrossing, PaddleLatch};
use crate::camera::{Camera, CameraError};
use crate::delta::{Delta, DeltaError, DeltaParams, DeltaState};
use crate::hit_control::{
    HitConfig, HitControlError, HitController, HitInput, HitPhase, HitPlan, HitScore, Infeasible,
    score_hit,
};
use crate::joint_control::{JointControlError, JointController, JointGains};
use crate::planner::{Planner, PlannerConfig, PlannerError};
use crate::rigid_body::{BodyState, Inertia, RigidBody, RigidBodyError, StepConfig};
use crate::so3;
use nalgebra::Vector3;
use thiserror::Error;

/// Ticks per second (1/6000 s grid).
pub const TICKS_PER_SECOND: u64 = 6000;
/// Joint period in ticks (0.5 ms).
pub const JOINT_TICKS: u64 = 3;
/// Visual period in ticks (1/120 s).
pub const VISUAL_TICKS: u64 = 50;
/// Attitude controller period in ticks (1 ms, physics.md §9.1).
pub const ATTITUDE_TICKS: u64 = 6;

/// Errors of a ping-pong run; each names the time.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PingPongError {
    /// A configuration value out of range.
    #[error("ping-pong loop: parameter {name} = {value} is invalid ({why})")]
    BadConfig {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What is required.
        why: &'static str,
    },
    /// The plant failed.
    #[error("ping-pong loop, plant at t = {t}: {source}")]
    Plant {
        /// Simulation time.
        t: f64,
        /// The delta error.
        #[source]
        source: DeltaError,
    },
    /// The ball failed.
    #[error("ping-pong loop, ball at t = {t}: {source}")]
    Ball {
        /// Simulation time.
        t: f64,
        /// The ball error.
        #[source]
        source: BallError,
    },
    /// The camera failed.
    #[error("ping-pong loop, camera at t = {t}: {source}")]
    Camera {
        /// Simulation time.
        t: f64,
        /// The camera error.
        #[source]
        source: CameraError,
    },
    /// The paddle body failed.
    #[error("ping-pong loop, paddle at t = {t}: {source}")]
    Paddle {
        /// Simulation time.
        t: f64,
        /// The rigid-body error.
        #[source]
        source: RigidBodyError,
    },
    /// The hit controller failed.
    #[error("ping-pong loop: {0}")]
    Hit(#[from] HitControlError),
    /// The planner failed.
    #[error("ping-pong loop: {0}")]
    Planner(#[from] PlannerError),
    /// The joint controller failed.
    #[error("ping-pong loop: {0}")]
    Joint(#[from] JointControlError),
}

/// Platform and paddle models.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PingPongModel {
    /// T-H4: P = planner reference, ideal attitude (n_p of the plan, e_1 before; ω = 0).
    Kinematic,
    /// T-H5: delta dynamics + §7 controller, paddle attitude module under §4.5 PD.
    Dynamic,
}

/// Run configuration (physics.md §9.1 defaults).
#[derive(Debug, Clone, PartialEq)]
pub struct PingPongConfig {
    /// Last tick (default 1 s).
    pub stop_tick: u64,
    /// Model.
    pub model: PingPongModel,
    /// Delta robot (starts at rest at home).
    pub delta: DeltaParams,
    /// Ball physical parameters (the loop forces h_max = 1 tick).
    pub ball: BallParams,
    /// Launch position p_0 (m).
    pub ball_p0: Vector3<f64>,
    /// Launch velocity v_0 (m/s).
    pub ball_v0: Vector3<f64>,
    /// Hit-mode controller (also the camera model).
    pub hit: HitConfig,
    /// Planner.
    pub planner: PlannerConfig,
    /// Joint controller (dynamic model).
    pub joint: JointGains,
    /// Paddle principal inertia (kg·m²), diag(1.125, 1.125, 2.25)·10⁻⁴ (§4.1).
    pub paddle_inertia: Vector3<f64>,
    /// Attitude PD per unit inertia (k_P, k_D) = (900 s⁻², 60 s⁻¹) (§9.1, §11).
    pub paddle_gains: (f64, f64),
}

impl Default for PingPongConfig {
    fn default() -> Self {
        Self {
            stop_tick: TICKS_PER_SECOND,
            model: PingPongModel::Kinematic,
            delta: DeltaParams::default(),
            ball: BallParams::default(),
            ball_p0: Vector3::new(2.30, 0.15, -1.05),
            ball_v0: Vector3::new(-5.00, -0.25, 2.60),
            hit: HitConfig::default(),
            planner: PlannerConfig::default(),
            joint: JointGains::default(),
            paddle_inertia: Vector3::new(1.125e-4, 1.125e-4, 2.25e-4),
            paddle_gains: (900.0, 60.0),
        }
    }
}

/// One visual tick of the run.
#[derive(Debug, Clone, PartialEq)]
pub struct VisualRecord {
    /// Visual tick index k (t = k/120).
    pub k: u64,
    /// Phase.
    pub phase: HitPhase,
    /// The frame released at this tick was valid.
    pub frame_valid: bool,
    /// A new plan was adopted.
    pub new_plan: bool,
    /// t̂_h of the plan in force (s).
    pub hit_time: Option<f64>,
    /// Peak cubic acceleration of the plan adopted at this tick (m/s²).
    pub peak_acceleration: Option<f64>,
    /// Rejection reason, if any.
    pub infeasible: Option<Infeasible>,
    /// The plan in force after this tick.
    pub plan: Option<HitPlan>,
    /// Command u (m/s).
    pub u: Vector3<f64>,
    /// The planner segment started at this tick saturated.
    pub planner_saturated: bool,
}

/// The state at a joint tick (k ≡ 0 mod 3), after steps 1–5 of the module doc: what a
/// co-simulation of the same units records at t (tests/tests/pingpong.rs).
#[derive(Debug, Clone, PartialEq)]
pub struct PingPongSample {
    /// Time t = k/6000 (s).
    pub t: f64,
    /// Joint angles θ (rad); the home pose in the kinematic model.
    pub theta: Vector3<f64>,
    /// Platform P (m): FK(θ) (dynamic) or the planner reference (kinematic).
    pub platform: Vector3<f64>,
    /// Ball position (m).
    pub ball_p: Vector3<f64>,
    /// Ball velocity (m/s).
    pub ball_v: Vector3<f64>,
    /// Paddle attitude R (the ideal one in the kinematic model).
    pub paddle_attitude: nalgebra::Matrix3<f64>,
    /// Paddle body angular velocity ω (rad/s).
    pub paddle_omega: Vector3<f64>,
    /// Joint torque τ held from t (N·m), dynamic model.
    pub tau: Vector3<f64>,
    /// Paddle torque held from the last attitude tick (N·m), dynamic model.
    pub paddle_torque: Vector3<f64>,
}

/// Result of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct PingPongResult {
    /// Every joint tick, from 0 to the stop tick.
    pub samples: Vec<PingPongSample>,
    /// Every visual tick.
    pub visual: Vec<VisualRecord>,
    /// Every paddle-plane crossing (impacts and misses).
    pub crossings: Vec<PaddleCrossing>,
    /// Landing: time and position of the z_L crossing.
    pub landing: Option<(f64, Vector3<f64>)>,
    /// §9.4 success score (5 cm tolerance).
    pub score: HitScore,
    /// Platform position at the last tick (m).
    pub final_platform: Vector3<f64>,
    /// Platform speed at the last tick (m/s).
    pub final_speed: f64,
    /// max |θ_d − θ| over joint ticks (rad), dynamic model.
    pub max_joint_error: f64,
    /// max |τ| (N·m), dynamic model.
    pub max_torque: f64,
    /// |log(R_dᵀR)| of the paddle at the impact tick (rad).
    pub attitude_error_at_hit: Option<f64>,
}

impl PingPongResult {
    /// The impacts only.
    pub fn impacts(&self) -> impl Iterator<Item = &PaddleCrossing> {
        self.crossings.iter().filter(|c| c.is_impact())
    }
}

fn bad(name: &'static str, value: f64, why: &'static str) -> PingPongError {
    PingPongError::BadConfig { name, value, why }
}

/// Runs the loop of the module doc.
pub fn run_pingpong(config: &PingPongConfig) -> Result<PingPongResult, PingPongError> {
    let t_visual = VISUAL_TICKS as f64 / TICKS_PER_SECOND as f64;
    if (config.planner.period - t_visual).abs() > 1e-12 {
        return Err(bad("planner.period", config.planner.period, "1/120 s"));
    }
    if (config.hit.period - t_visual).abs() > 1e-12 {
        return Err(bad("hit.period", config.hit.period, "1/120 s"));
    }
    let (kp_att, kd_att) = config.paddle_gains;
    if !(kp_att.is_finite() && kp_att >= 0.0 && kd_att.is_finite() && kd_att >= 0.0) {
        return Err(bad("paddle_gains", kp_att, "finite and >= 0"));
    }
    let h0 = 1.0 / TICKS_PER_SECOND as f64;
    let plant_err = |t: f64| move |source| PingPongError::Plant { t, source };
    let ball_err = |t: f64| move |source| PingPongError::Ball { t, source };
    let paddle_err = |t: f64| move |source| PingPongError::Paddle { t, source };
    let delta = Delta::new(config.delta.clone()).map_err(plant_err(0.0))?;
    let home = config.delta.home;
    let mut x = DeltaState {
        theta: delta.ik(&home).map_err(plant_err(0.0))?,
        dtheta: Vector3::zeros(),
    };
    let ball_params = BallParams {
        h_max: h0,
        ..config.ball
    };
    let mut ball = Ball::new(
        BallMode::Full,
        ball_params,
        0.0,
        config.ball_p0,
        config.ball_v0,
    )
    .map_err(ball_err(0.0))?;
    let hit_cfg = HitConfig {
        ball: BallParams {
            h_max: h0,
            ..config.hit.ball
        },
        ..config.hit
    };
    let mut camera =
        Camera::new(hit_cfg.camera).map_err(|source| PingPongError::Camera { t: 0.0, source })?;
    let mut hc = HitController::new(hit_cfg)?;
    let joint = JointController::new(config.joint)?;
    let mut planner = Planner::new(config.planner, 0.0, home)?;
    let pi = config.paddle_inertia;
    let inertia = Inertia::diagonal(pi.x, pi.y, pi.z).map_err(paddle_err(0.0))?;
    let body = RigidBody::free(inertia);
    let rest = hit_cfg.hit.rest_attitude;
    let mut paddle = BodyState {
        attitude: rest,
        angular_velocity: Vector3::zeros(),
    };
    let mut paddle_torque = Vector3::zeros();
    let mut tau = Vector3::zeros();
    // Overwritten at k = 0 (a joint tick) with the same values.
    let mut latch = PaddleLatch::new(
        0.0,
        &home,
        &Vector3::zeros(),
        &rest,
        &Vector3::zeros(),
        &hit_cfg.hit.paddle,
    )
    .map_err(ball_err(0.0))?;

    let mut visual = Vec::new();
    let mut samples = Vec::new();
    let mut crossings = Vec::new();
    let mut landing = None;
    let mut attitude_error_at_hit = None;
    let (mut max_joint_error, mut max_torque) = (0.0_f64, 0.0_f64);
    let z_l = hit_cfg.hit.landing.z;
    let dynamic = config.model == PingPongModel::Dynamic;

    let mut k = 0u64;
    loop {
        let t = k as f64 / TICKS_PER_SECOND as f64;
        let (platform, platform_velocity) = if dynamic {
            delta.platform_motion(&x).map_err(plant_err(t))?
        } else {
            let r = planner.reference(t);
            (r.p, r.v)
        };
        if k.is_multiple_of(VISUAL_TICKS) {
            let frame = camera
                .capture(t, &ball.position(), &platform)
                .map_err(|source| PingPongError::Camera { t, source })?;
            let r = planner.reference(t);
            let out = hc.step(&HitInput {
                t,
                frame,
                platform,
                p_ref: r.p,
                v_ref: r.v,
            })?;
            let planned = planner.update(t, out.p_f)?;
            visual.push(VisualRecord {
                k: k / VISUAL_TICKS,
                phase: out.phase,
                frame_valid: frame.is_some_and(|f| f.measurement.valid),
                new_plan: out.new_plan,
                hit_time: out.plan.map(|p| p.hit_time()),
                peak_acceleration: out
                    .new_plan
                    .then(|| out.plan.map(|p| p.peak_acceleration))
                    .flatten(),
                infeasible: out.infeasible.clone(),
                plan: out.plan,
                u: out.u,
                planner_saturated: planned.any_saturated(),
            });
        }
        let desired = hc.plan().map_or(rest, |p| p.solution.attitude);
        let (attitude, angular_velocity) = if dynamic {
            if k.is_multiple_of(ATTITUDE_TICKS) {
                let e_r = so3::log(&(desired.transpose() * paddle.attitude));
                paddle_torque =
                    -(inertia.matrix() * (e_r * kp_att + paddle.angular_velocity * kd_att));
            }
            (paddle.attitude, paddle.angular_velocity)
        } else {
            (desired, Vector3::zeros())
        };
        if dynamic && k.is_multiple_of(JOINT_TICKS) {
            let cmd = joint.evaluate(&delta, planner.segment(), t, &x.theta, &x.dtheta)?;
            tau = cmd.tau;
            max_joint_error = max_joint_error.max((cmd.theta_d - x.theta).amax());
            max_torque = max_torque.max(tau.amax());
        }
        if k.is_multiple_of(JOINT_TICKS) || k.is_multiple_of(VISUAL_TICKS) {
            latch = PaddleLatch::new(
                t,
                &platform,
                &platform_velocity,
                &attitude,
                &angular_velocity,
                &hit_cfg.hit.paddle,
            )
            .map_err(ball_err(t))?;
        }
        if k.is_multiple_of(JOINT_TICKS) {
            samples.push(PingPongSample {
                t,
                theta: x.theta,
                platform,
                ball_p: ball.position(),
                ball_v: ball.velocity(),
                paddle_attitude: attitude,
                paddle_omega: angular_velocity,
                tau,
                paddle_torque,
            });
        }
        if k == config.stop_tick {
            let score = score_hit(
                &crossings
                    .iter()
                    .filter(|c: &&PaddleCrossing| c.is_impact())
                    .map(|c| c.r_t.norm())
                    .collect::<Vec<_>>(),
                landing.as_ref().map(|(_, p)| p),
                &hit_cfg.hit,
                0.05,
            );
            return Ok(PingPongResult {
                samples,
                visual,
                crossings,
                landing,
                score,
                final_platform: platform,
                final_speed: platform_velocity.norm(),
                max_joint_error,
                max_torque,
                attitude_error_at_hit,
            });
        }
        let before = ball.clone();
        if let Some(c) = ball.step_with_paddle(t, h0, &latch).map_err(ball_err(t))? {
            if c.is_impact() && attitude_error_at_hit.is_none() {
                attitude_error_at_hit = Some(so3::log(&(desired.transpose() * attitude)).norm());
            }
            crossings.push(c);
        } else if landing.is_none()
            && before.position().z > z_l
            && ball.position().z <= z_l
            && let Some(c) = before
                .predict_crossing(t, &Vector3::z(), z_l, t + 1.5 * h0)
                .map_err(ball_err(t))?
        {
            landing = Some((c.t, c.position));
        }
        if dynamic {
            x = delta
                .rk4_step(&x, &tau, &Vector3::zeros(), h0)
                .map_err(plant_err(t))?;
            paddle = body
                .advance(&paddle, &paddle_torque, t, h0, 1, StepConfig::default())
                .map_err(paddle_err(t))?;
        }
        k += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hit_control::HitVelocityEstimate;

    fn summary(name: &str, r: &PingPongResult) {
        let impacts: Vec<_> = r.impacts().collect();
        let plans: Vec<u64> = r
            .visual
            .iter()
            .filter(|v| v.new_plan)
            .map(|v| v.k)
            .collect();
        let invalid: Vec<u64> = r
            .visual
            .iter()
            .filter(|v| v.k >= 2 && !v.frame_valid)
            .map(|v| v.k - 2)
            .collect();
        println!(
            "{name}: plans at k = {:?}..{:?} ({} plans), invalid frames {:?}",
            plans.first(),
            plans.last(),
            plans.len(),
            invalid
        );
        for c in &impacts {
            println!(
                "{name}: impact at t_c = {:.10}, |r_t| = {:.3e}, v+ = {:?}",
                c.t,
                c.r_t.norm(),
                c.v_plus.as_slice()
            );
        }
        if let Some((t, p)) = r.landing {
            println!(
                "{name}: landing at t = {t:.6}, ({:.10}, {:.10}), miss {:.4e} m",
                p.x,
                p.y,
                r.score.miss.unwrap_or(f64::NAN)
            );
        }
        println!(
            "{name}: final P = ({:.10}, {:.10}, {:.10}), speed {:.1e}, max |θd-θ| = {:.3e}, max |τ| = {:.3}, attitude error at hit {:?}",
            r.final_platform.x,
            r.final_platform.y,
            r.final_platform.z,
            r.final_speed,
            r.max_joint_error,
            r.max_torque,
            r.attitude_error_at_hit
        );
    }

    fn kinematic(velocity: HitVelocityEstimate, position_feedback: bool) -> PingPongResult {
        let config = PingPongConfig {
            hit: HitConfig {
                velocity,
                position_feedback,
                ..HitConfig::default()
            },
            ..PingPongConfig::default()
        };
        run_pingpong(&config).expect("regular run")
    }

    #[test]
    fn t_h4_kinematic_loop() {
        let r = kinematic(HitVelocityEstimate::SecondOrder, true);
        summary("T-H4", &r);
        let plans: Vec<u64> = r
            .visual
            .iter()
            .filter(|v| v.new_plan)
            .map(|v| v.k)
            .collect();
        assert_eq!(plans, (3..=52).collect::<Vec<_>>());
        let commit = r
            .visual
            .iter()
            .find(|v| v.phase == HitPhase::Committed)
            .expect("commits");
        assert_eq!(commit.k, 52);
        let first = r.visual.iter().find(|v| v.new_plan).expect("plan");
        assert!((first.hit_time.expect("t_h") - 0.4576846131).abs() < 1e-7);
        let invalid: Vec<u64> = r
            .visual
            .iter()
            .filter(|v| v.k >= 2 && v.k <= 80 && !v.frame_valid)
            .map(|v| v.k - 2)
            .collect();
        assert_eq!(invalid, (53..=59).collect::<Vec<_>>());
        let impacts: Vec<_> = r.impacts().collect();
        assert_eq!(impacts.len(), 1);
        assert_eq!(r.crossings.len(), 1);
        let c = impacts[0];
        let v_ref = Vector3::new(5.4304840310, -0.7985576745, 0.8416846611);
        assert!((c.t - 0.4576821857).abs() < 1e-7);
        assert!((c.r_t.norm() - 6.21e-6).abs() < 1e-6);
        assert!((c.v_plus - v_ref).amax() < 1e-6);
        let (_, p_land) = r.landing.expect("lands");
        assert!((p_land.x - 2.0002391222).abs() < 1e-6);
        assert!((p_land.y - -0.2000228736).abs() < 1e-6);
        let miss = r.score.miss.expect("miss");
        assert!((miss - 2.402e-4).abs() < 1e-6);
        assert!(r.score.success);
        // The ref's max |u| is the per-axis (∞) norm, the norm the v_max limit uses.
        let max_u_norm = r.visual.iter().map(|v| v.u.norm()).fold(0.0, f64::max);
        let max_u = r.visual.iter().map(|v| v.u.amax()).fold(0.0, f64::max);
        // Peak |end acceleration|_∞ of the approach plans (k = 3..51); the ref's 5.14 is that.
        // The commit plan (k = 52, a 7.7 ms cubic) peaks higher, also below a_lim/2.
        let peak = |phase: HitPhase| {
            r.visual
                .iter()
                .filter(|v| v.phase == phase)
                .filter_map(|v| v.peak_acceleration)
                .fold(0.0, f64::max)
        };
        let (peak_approach, peak_commit) = (peak(HitPhase::Approach), peak(HitPhase::Committed));
        println!(
            "T-H4: max |u|_inf = {max_u:.6} (ref 0.971930; Euclidean {max_u_norm:.6}), peak cubic acceleration {peak_approach:.4} over the approach plans (ref 5.14), {peak_commit:.4} for the commit plan"
        );
        assert!((max_u - 0.971930).abs() < 1e-6);
        assert!((peak_approach - 5.14).abs() < 5e-3);
        assert!(peak_commit < 10.0);
        // The planner saturates only after the hit (braking at a_lim).
        let saturated: Vec<u64> = r
            .visual
            .iter()
            .filter(|v| v.planner_saturated)
            .map(|v| v.k)
            .collect();
        println!("T-H4: planner saturated at k = {saturated:?}");
        assert!(!saturated.is_empty());
        assert!(saturated.iter().all(|&k| k as f64 / 120.0 > c.t));
        let rest = Vector3::new(0.2288348683, 0.0509450149, -0.8057625919);
        assert!(r.final_speed < 1e-12);
        assert!((r.final_platform - rest).amax() < 1e-6);
        // Without the λ term.
        let r = kinematic(HitVelocityEstimate::SecondOrder, false);
        let miss = r.score.miss.expect("miss");
        println!("T-H4 without the λ term: miss = {miss:.4e} (ref 1.248e-5)");
        assert!((miss - 1.248e-5).abs() < 1e-6);
    }

    #[test]
    fn t_h6_first_difference_velocity_misses() {
        let r = kinematic(HitVelocityEstimate::FirstDifference, true);
        summary("T-H6", &r);
        let miss = r.score.miss.expect("lands");
        let rejected: Vec<u64> = r
            .visual
            .iter()
            .filter(|v| matches!(v.infeasible, Some(Infeasible::Acceleration(_))))
            .map(|v| v.k)
            .collect();
        println!(
            "T-H6: miss = {:.4} cm (ref 1.8517, pass > 1 cm); plans rejected for a_lim/2 at k = {rejected:?}",
            miss * 100.0
        );
        assert!(miss > 0.01);
        // The ref's 1.8517 cm is the run without the §9.4 acceleration rejection: from k = 48
        // the v_fd plans need 11..200 m/s² at the cubic's end, > a_lim/2, and are rejected
        // here (the k = 47 plan stays in force). With the rule off the ref value is reproduced.
        assert_eq!(rejected, (48..=52).collect::<Vec<_>>());
        let config = PingPongConfig {
            hit: HitConfig {
                velocity: HitVelocityEstimate::FirstDifference,
                a_lim: 1e9,
                ..HitConfig::default()
            },
            ..PingPongConfig::default()
        };
        let r = run_pingpong(&config).expect("regular run");
        let miss = r.score.miss.expect("lands");
        println!(
            "T-H6 without the acceleration rejection: miss = {:.4} cm (ref 1.8517)",
            miss * 100.0
        );
        assert!((miss - 1.8517e-2).abs() < 1e-6);
    }

    #[test]
    fn t_h5_full_loop() {
        let config = PingPongConfig {
            model: PingPongModel::Dynamic,
            ..PingPongConfig::default()
        };
        let r = run_pingpong(&config).expect("regular run");
        summary("T-H5", &r);
        let impacts: Vec<_> = r.impacts().collect();
        assert_eq!(impacts.len(), 1);
        let c = impacts[0];
        let miss = r.score.miss.expect("lands");
        println!(
            "T-H5: t_c = {:.10} (ref 0.4576801545), |r_t| = {:.2e} (ref 4.3e-6), miss = {:.3} mm (ref 0.321), attitude error {:.2e} (ref 1.1e-5), max |θd-θ| = {:.3e} (ref 1.18e-4), max |τ| = {:.2} (ref 16.87)",
            c.t,
            c.r_t.norm(),
            miss * 1e3,
            r.attitude_error_at_hit.unwrap_or(f64::NAN),
            r.max_joint_error,
            r.max_torque
        );
        assert!(c.r_t.norm() < 5e-3);
        assert!(miss < 1e-2);
        assert!(r.max_joint_error < 5e-4);
        assert!(r.score.success);
        // The ref values, to their printed digits.
        assert!((c.t - 0.4576801545).abs() < 1e-7);
        assert!((c.r_t.norm() - 4.3e-6).abs() < 5e-8);
        assert!((miss - 0.321e-3).abs() < 5e-7);
        let attitude = r.attitude_error_at_hit.expect("impact");
        assert!((attitude - 1.1e-5).abs() < 5e-7);
        assert!((r.max_joint_error - 1.18e-4).abs() < 5e-7);
        assert!((r.max_torque - 16.87).abs() < 5e-3);
    }

    #[test]
    fn unhittable_launch_reports_no_hit() {
        let config = PingPongConfig {
            ball_v0: Vector3::new(-0.5, 0.0, 2.6),
            stop_tick: 3000,
            ..PingPongConfig::default()
        };
        let r = run_pingpong(&config).expect("regular run");
        assert!(r.crossings.is_empty());
        assert!(!r.score.success);
        assert!(r.visual.iter().all(|v| !v.new_plan && v.hit_time.is_none()));
        assert!(
            r.visual
                .iter()
                .any(|v| v.infeasible == Some(Infeasible::NoCrossing))
        );
        assert!(r.visual.iter().all(|v| v.u == Vector3::zeros()));
        assert!(r.final_platform.iter().all(|x| x.is_finite()));
        let bad_cfg = PingPongConfig {
            paddle_gains: (f64::NAN, 60.0),
            ..PingPongConfig::default()
        };
        assert!(matches!(
            run_pingpong(&bad_cfg),
            Err(PingPongError::BadConfig { .. })
        ));
    }
}
