//! Ping-pong hit (physics.md §9.1–§9.2): prediction of the ball to the hit plane Π_h, the
//! post-impact velocity v⁺ that lands the ball at p_L after t_L (Newton on the §6.1 flight), the
//! inversion of the impact law (paddle normal n_p and minimum-norm contact velocity v_c) and the
//! hit pose (c_h, P_h, V_h, R_d).

use crate::ball::{Ball, BallError, BallMode, BallParams, PaddleParams, impact_velocity};
use crate::so3;
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::FRAC_PI_2;
use thiserror::Error;

/// Why no hit can be planned (physics.md §9: a "no hit" status with its reason).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HitError {
    /// A parameter out of its range.
    #[error("hit: parameter {name} = {value} is invalid ({why})")]
    BadParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What is required.
        why: &'static str,
    },
    /// The predicted flight does not cross Π_h (x = x_h, in −x) before the horizon.
    #[error(
        "hit: the ball predicted from t = {t0} s does not cross the hit plane x = {x_h} m in -x before t = {t_max} s"
    )]
    NoCrossing {
        /// Prediction start (s).
        t0: f64,
        /// Hit plane x_h (m).
        x_h: f64,
        /// Prediction horizon (s).
        t_max: f64,
    },
    /// Newton on flight(p̂_h, v⁺; t_L) = p_L did not converge: the landing point is unreachable.
    #[error(
        "hit: landing point {p_l:?} not reachable from {p_h:?} in t_L = {t_l} s (Newton residual {residual:e} m after {iterations} iterations)"
    )]
    UnreachableLanding {
        /// Target landing point p_L (m).
        p_l: [f64; 3],
        /// Predicted hit point p̂_h (m).
        p_h: [f64; 3],
        /// Flight time t_L (s).
        t_l: f64,
        /// Last residual |flight − p_L| (m).
        residual: f64,
        /// Iterations done.
        iterations: u32,
    },
    /// v⁺ = v⁻: no impact produces it (n_p undefined).
    #[error("hit: the required velocity change is zero, the paddle normal is undefined")]
    NoVelocityChange,
    /// The ball model failed (non-finite state).
    #[error("hit: {0}")]
    Ball(#[from] BallError),
}

/// Hit-task settings (physics.md §9.1 defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HitParams {
    /// Hit plane Π_h: x = x_h (m), crossed in −x; default 0.30.
    pub x_h: f64,
    /// Paddle geometry and restitution.
    pub paddle: PaddleParams,
    /// Paddle rest attitude R_0 = exp((π/2) ê_2) (n_p = e_1).
    pub rest_attitude: Matrix3<f64>,
    /// Landing point p_L (m), default (2.00, −0.20, −1.25); z_L = p_L.z.
    pub landing: Vector3<f64>,
    /// Flight time t_L after the hit (s), default 0.35.
    pub flight_time: f64,
    /// Newton stops below this landing residual (m), default 1e-10.
    pub newton_tolerance: f64,
    /// Central-difference step of the Newton Jacobian δ (m/s), default 1e-6.
    pub newton_delta: f64,
    /// Newton iteration limit, default 30.
    pub newton_max_iterations: u32,
    /// Prediction horizon after its start (s), default 3.
    pub horizon: f64,
}

impl Default for HitParams {
    fn default() -> Self {
        Self {
            x_h: 0.30,
            paddle: PaddleParams::default(),
            rest_attitude: so3::exp(&Vector3::new(0.0, FRAC_PI_2, 0.0)),
            landing: Vector3::new(2.00, -0.20, -1.25),
            flight_time: 0.35,
            newton_tolerance: 1e-10,
            newton_delta: 1e-6,
            newton_max_iterations: 30,
            horizon: 3.0,
        }
    }
}

impl HitParams {
    /// Checks every range.
    pub fn validate(&self) -> Result<(), HitError> {
        let bad = |name, value, why| Err(HitError::BadParameter { name, value, why });
        self.paddle.validate()?;
        if !self.x_h.is_finite() {
            return bad("x_h", self.x_h, "finite");
        }
        if let Some(&value) = self.landing.iter().find(|x| !x.is_finite()) {
            return bad("landing p_L", value, "finite");
        }
        for (name, value) in [
            ("flight_time t_L", self.flight_time),
            ("newton_tolerance", self.newton_tolerance),
            ("newton_delta", self.newton_delta),
            ("horizon", self.horizon),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return bad(name, value, "finite and > 0");
            }
        }
        if self.newton_max_iterations == 0 {
            return bad("newton_max_iterations", 0.0, ">= 1");
        }
        let r = &self.rest_attitude;
        let ortho = (r.transpose() * r - Matrix3::identity()).amax();
        if !(ortho < 1e-9 && (r.determinant() - 1.0).abs() < 1e-9) {
            return bad("rest_attitude R_0", ortho, "a rotation matrix");
        }
        Ok(())
    }
}

fn full_ball(
    params: &BallParams,
    t: f64,
    p: Vector3<f64>,
    v: Vector3<f64>,
) -> Result<Ball, HitError> {
    Ok(Ball::new(BallMode::Full, *params, t, p, v)?)
}

/// Ball state where the predicted flight crosses Π_h (physics.md §9.4 step 1, T-H1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HitPrediction {
    /// t̂_h (s).
    pub t: f64,
    /// p̂_h (m).
    pub position: Vector3<f64>,
    /// v̂⁻ (m/s).
    pub velocity: Vector3<f64>,
}

/// Predicts (p, v) at t0 with the full §6.1 model (RK4 substeps of `ball.h_max`) to its first
/// crossing of Π_h in −x, found by the §9.3 root on the Hermite dense output (d = x − x_h).
pub fn predict_hit_plane(
    ball: &BallParams,
    x_h: f64,
    horizon: f64,
    t0: f64,
    p: &Vector3<f64>,
    v: &Vector3<f64>,
) -> Result<HitPrediction, HitError> {
    let b = full_ball(ball, t0, *p, *v)?;
    let t_max = t0 + horizon;
    match b.predict_crossing(t0, &Vector3::x(), x_h, t_max)? {
        Some(c) => Ok(HitPrediction {
            t: c.t,
            position: c.position,
            velocity: c.velocity,
        }),
        None => Err(HitError::NoCrossing { t0, x_h, t_max }),
    }
}

/// Position after `t_l` of §6.1 flight from (p, v): RK4 with ⌈t_l/h_max⌉ equal substeps.
pub fn flight(
    ball: &BallParams,
    p: &Vector3<f64>,
    v: &Vector3<f64>,
    t_l: f64,
) -> Result<Vector3<f64>, HitError> {
    let mut b = full_ball(ball, 0.0, *p, *v)?;
    b.step(0.0, t_l)?;
    Ok(b.position())
}

/// Result of the landing solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LandingSolution {
    /// v⁺ (m/s).
    pub v_plus: Vector3<f64>,
    /// |flight(p̂_h, v⁺; t_L) − p_L| (m).
    pub residual: f64,
    /// Newton iterations.
    pub iterations: u32,
}

/// Solves `flight(p_h, v⁺; t_L) = p_L` (physics.md §9.2) by Newton with a central-difference
/// Jacobian (step δ) from `(p_L − p_h)/t_L − ½ g_vec t_L`, to |residual| < tolerance.
pub fn solve_landing_velocity(
    ball: &BallParams,
    params: &HitParams,
    p_h: &Vector3<f64>,
) -> Result<LandingSolution, HitError> {
    let (p_l, t_l) = (params.landing, params.flight_time);
    let g_vec = Vector3::new(0.0, 0.0, -ball.g);
    let mut v = (p_l - p_h) / t_l - g_vec * (0.5 * t_l);
    let unreachable = |residual: f64, iterations| HitError::UnreachableLanding {
        p_l: p_l.into(),
        p_h: (*p_h).into(),
        t_l,
        residual,
        iterations,
    };
    let delta = params.newton_delta;
    // A diverging iterate (flight overflows) ends the solve with the last finite residual.
    let mut last = f64::INFINITY;
    for iterations in 0..=params.newton_max_iterations {
        let fly =
            |v: &Vector3<f64>| flight(ball, p_h, v, t_l).map_err(|_| unreachable(last, iterations));
        let r = fly(&v)? - p_l;
        let residual = r.norm();
        if !residual.is_finite() {
            return Err(unreachable(last, iterations));
        }
        last = residual;
        if residual < params.newton_tolerance {
            return Ok(LandingSolution {
                v_plus: v,
                residual,
                iterations,
            });
        }
        if iterations == params.newton_max_iterations {
            return Err(unreachable(residual, iterations));
        }
        let fly = |v: &Vector3<f64>| {
            flight(ball, p_h, v, t_l).map_err(|_| unreachable(residual, iterations))
        };
        let mut jac = Matrix3::zeros();
        for i in 0..3 {
            let mut dv = Vector3::zeros();
            dv[i] = delta;
            let col = (fly(&(v + dv))? - fly(&(v - dv))?) / (2.0 * delta);
            jac.set_column(i, &col);
        }
        let Some(step) = jac.lu().solve(&r) else {
            return Err(unreachable(residual, iterations));
        };
        if step.iter().any(|x| !x.is_finite()) {
            return Err(unreachable(residual, iterations));
        }
        v -= step;
    }
    unreachable!("the loop returns at its last iteration")
}

/// Inverse of the frictionless impact law (physics.md §9.2): `Δv = v⁺ − v⁻`, `n_p = Δv/|Δv|`,
/// minimum-norm `v_c = (n_p·v⁻ + |Δv|/(1 + e_n)) n_p`. Returns (n_p, v_c).
pub fn invert_impact(
    v_minus: &Vector3<f64>,
    v_plus: &Vector3<f64>,
    restitution: f64,
) -> Result<(Vector3<f64>, Vector3<f64>), HitError> {
    let dv = v_plus - v_minus;
    let norm = dv.norm();
    if !(norm > 0.0 && norm.is_finite()) {
        return Err(HitError::NoVelocityChange);
    }
    let n = dv / norm;
    Ok((n, n * (n.dot(v_minus) + norm / (1.0 + restitution))))
}

/// Paddle attitude with face normal n: `R_d = exp(φ â) R_0`, a ∥ e_1 × n,
/// φ = atan2(|e_1 × n|, e_1·n) (physics.md §9.2). For n = −e_1 the axis is e_3.
pub fn paddle_attitude(normal: &Vector3<f64>, rest: &Matrix3<f64>) -> Matrix3<f64> {
    let e1 = Vector3::x();
    let axis = e1.cross(normal);
    let s = axis.norm();
    let phi = s.atan2(e1.dot(normal));
    let w = if s > 0.0 {
        axis * (phi / s)
    } else {
        Vector3::z() * phi
    };
    so3::exp(&w) * rest
}

/// The full hit solution at one prediction (physics.md §9.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HitSolution {
    /// Predicted crossing of Π_h (t̂_h, p̂_h, v̂⁻).
    pub prediction: HitPrediction,
    /// Post-impact velocity v⁺ (m/s).
    pub v_plus: Vector3<f64>,
    /// Newton landing residual (m).
    pub landing_residual: f64,
    /// Paddle normal n_p.
    pub normal: Vector3<f64>,
    /// Contact (= paddle) velocity at the hit V_h = v_c (m/s).
    pub paddle_velocity: Vector3<f64>,
    /// Disc centre at the hit c_h = p̂_h − ρ_b n_p (m).
    pub paddle_center: Vector3<f64>,
    /// Platform position at the hit P_h = c_h − ^E p_pad (m).
    pub platform: Vector3<f64>,
    /// Paddle attitude R_d.
    pub attitude: Matrix3<f64>,
}

/// §9.2 from a predicted crossing: Newton for v⁺, inversion, hit pose (ball on the disc centre,
/// ω = 0).
pub fn solve_hit(
    ball: &BallParams,
    params: &HitParams,
    prediction: &HitPrediction,
) -> Result<HitSolution, HitError> {
    params.validate()?;
    let landing = solve_landing_velocity(ball, params, &prediction.position)?;
    let (normal, v_c) = invert_impact(
        &prediction.velocity,
        &landing.v_plus,
        params.paddle.restitution,
    )?;
    let center = prediction.position - normal * ball.radius;
    Ok(HitSolution {
        prediction: *prediction,
        v_plus: landing.v_plus,
        landing_residual: landing.residual,
        normal,
        paddle_velocity: v_c,
        paddle_center: center,
        platform: center - params.paddle.offset,
        attitude: paddle_attitude(&normal, &params.rest_attitude),
    })
}

/// Checks a solution by the forward law: v⁺ from `impact_velocity(v̂⁻, V_h, n_p, e_n)`.
pub fn forward_check(solution: &HitSolution, restitution: f64) -> Option<Vector3<f64>> {
    impact_velocity(
        &solution.prediction.velocity,
        &solution.paddle_velocity,
        &solution.normal,
        restitution,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn launch() -> (Vector3<f64>, Vector3<f64>) {
        (
            Vector3::new(2.30, 0.15, -1.05),
            Vector3::new(-5.00, -0.25, 2.60),
        )
    }

    /// §9.1: k_D = ½ ρ_air C_D π ρ_b² / m unrounded (0.12566370614; the printed 0.125663706
    /// moves t̂_h by 7e-11 s and v̂⁻ by 1.2e-9 m/s, beyond the T-H1 tolerance).
    fn ball_params() -> BallParams {
        BallParams::default()
    }

    fn max_abs(v: &Vector3<f64>) -> f64 {
        v.amax()
    }

    #[test]
    fn t_h1_prediction() {
        let (p0, v0) = launch();
        let hp = HitParams::default();
        let pr =
            predict_hit_plane(&ball_params(), hp.x_h, hp.horizon, 0.0, &p0, &v0).expect("crossing");
        let p_ref = Vector3::new(0.3, 0.05, -0.9545925032);
        let v_ref = Vector3::new(-3.8451506177, -0.1922575309, -1.9732098546);
        println!(
            "T-H1: t_h = {:.12} (ref 0.457680673318), p_h = {:?}, v- = {:?}",
            pr.t,
            pr.position.as_slice(),
            pr.velocity.as_slice()
        );
        println!(
            "T-H1: |dt| = {:.2e}, |dp| = {:.2e}, |dv| = {:.2e}, y_h - 0.05 = {:.2e}",
            (pr.t - 0.457680673318).abs(),
            max_abs(&(pr.position - p_ref)),
            max_abs(&(pr.velocity - v_ref)),
            pr.position.y - 0.05
        );
        assert!((pr.t - 0.457680673318).abs() < 1e-10);
        assert!(max_abs(&(pr.position - p_ref)) < 1e-10);
        assert!(max_abs(&(pr.velocity - v_ref)) < 1e-10);
        // Straight xy path: the crossing has y = 0.05 (to round-off).
        assert!((pr.position.y - 0.05).abs() < 1e-12);
    }

    #[test]
    fn t_h2_inversion() {
        let (p0, v0) = launch();
        let hp = HitParams::default();
        let bp = ball_params();
        let pr = predict_hit_plane(&bp, hp.x_h, hp.horizon, 0.0, &p0, &v0).expect("crossing");
        let s = solve_hit(&bp, &hp, &pr).expect("hit");
        let v_ref = Vector3::new(5.4299594016, -0.7985234414, 0.8415059699);
        let n_ref = Vector3::new(0.9550412392, -0.0624261001, 0.2898261782);
        let p_h_ref = Vector3::new(0.1808991752, 0.0512485220, -0.8103890267);
        let angle = s.normal.x.acos().to_degrees();
        println!(
            "T-H2: v+ = {:?}, n_p = {:?} ({angle:.6} deg), |v_c| = {:.10}, P_h = {:?}, Newton residual {:.1e}",
            s.v_plus.as_slice(),
            s.normal.as_slice(),
            s.paddle_velocity.norm(),
            s.platform.as_slice(),
            s.landing_residual
        );
        assert!(max_abs(&(s.v_plus - v_ref)) < 1e-9);
        assert!(max_abs(&(s.normal - n_ref)) < 1e-9);
        assert!((s.paddle_velocity.norm() - 1.0174245591).abs() < 1e-9);
        assert!(max_abs(&(s.platform - p_h_ref)) < 1e-9);
        assert!((angle - 17.245885).abs() < 1e-6);
        // Forward law and flight give back v+ and p_L.
        let v_back = forward_check(&s, hp.paddle.restitution).expect("approaching");
        let p_back = flight(&bp, &pr.position, &s.v_plus, hp.flight_time).expect("flight");
        println!(
            "T-H2: |impact(v-) - v+| = {:.1e}, |flight - p_L| = {:.1e}",
            max_abs(&(v_back - s.v_plus)),
            max_abs(&(p_back - hp.landing))
        );
        assert!(max_abs(&(v_back - s.v_plus)) < 1e-12);
        assert!(max_abs(&(p_back - hp.landing)) < 1e-12);
        // The hit pose: ball on the disc centre, R_d e_3 = n_p, R_d = R_0 for n_p = e_1.
        assert_relative_eq!(
            s.paddle_center + s.normal * bp.radius,
            pr.position,
            epsilon = 1e-15
        );
        assert_relative_eq!(s.attitude.column(2).into_owned(), s.normal, epsilon = 1e-12);
        assert_relative_eq!(
            paddle_attitude(&Vector3::x(), &hp.rest_attitude),
            hp.rest_attitude,
            epsilon = 1e-15
        );
        assert_relative_eq!(
            paddle_attitude(&-Vector3::x(), &hp.rest_attitude)
                .column(2)
                .into_owned(),
            -Vector3::x(),
            epsilon = 1e-12
        );
        // Drag-free landing flight from the same p̂_h (the ref keeps the T-H1 hit point: its
        // v⁺_z = 0.8727 = (z_L − ẑ_h)/t_L + ½ g t_L with ẑ_h = −0.9545925).
        let free = BallParams { k_d: 0.0, ..bp };
        let s0 = solve_hit(&free, &hp, &pr).expect("hit");
        let v0_ref = Vector3::new(4.8571428571, -0.7142857143, 0.8727285805);
        println!("T-H2 drag-free: v+ = {:?}", s0.v_plus.as_slice());
        assert!(max_abs(&(s0.v_plus - v0_ref)) < 1e-9);
    }

    #[test]
    fn no_hit_is_a_typed_error() {
        let bp = ball_params();
        let hp = HitParams::default();
        // Launched away from the robot: never crosses Π_h in −x.
        let away = predict_hit_plane(
            &bp,
            hp.x_h,
            hp.horizon,
            0.0,
            &Vector3::new(2.3, 0.15, -1.05),
            &Vector3::new(5.0, 0.0, 2.6),
        );
        assert!(matches!(away, Err(HitError::NoCrossing { .. })));
        // Already past the plane.
        let past = predict_hit_plane(
            &bp,
            hp.x_h,
            hp.horizon,
            0.0,
            &Vector3::new(0.2, 0.0, -1.0),
            &Vector3::new(-5.0, 0.0, 0.0),
        );
        assert!(matches!(past, Err(HitError::NoCrossing { .. })));
        // A landing point 40 m away in 0.35 s is beyond the drag-limited range: Newton fails
        // with a finite residual, never a NaN.
        let (p0, v0) = launch();
        let pr = predict_hit_plane(&bp, hp.x_h, hp.horizon, 0.0, &p0, &v0).expect("crossing");
        let far = HitParams {
            landing: Vector3::new(400.0, 0.0, -1.25),
            newton_max_iterations: 8,
            ..hp
        };
        match solve_hit(&bp, &far, &pr) {
            Err(HitError::UnreachableLanding { residual, .. }) => {
                println!("unreachable landing: residual {residual:e}");
            }
            other => panic!("expected UnreachableLanding, got {other:?}"),
        }
        assert!(matches!(
            invert_impact(&Vector3::x(), &Vector3::x(), 0.85),
            Err(HitError::NoVelocityChange)
        ));
        let bad = HitParams {
            flight_time: 0.0,
            ..hp
        };
        assert!(matches!(
            solve_hit(&bp, &bad, &pr),
            Err(HitError::BadParameter {
                name: "flight_time t_L",
                ..
            })
        ));
    }
}
