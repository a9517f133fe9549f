//! Ball flight (physics.md §6.1): `ṗ_b = v_b`, `v̇_b = g_vec − k_D |v_b| v_b + k_M ω_s × v_b`,
//! integrated by classical RK4 with an internal step of at most 1/6000 s, over any outer step.
//!
//! Test modes of §6.1: constant velocity, ballistic without drag, the full model, and a kinematic
//! circle (an extra mode for tracking tests).
//!
//! The paddle impact (§6.1, §9.2) is detected inside the step by [`Ball::step_with_paddle`]
//! (physics.md §9.3): the crossing of the paddle plane is found on the Hermite dense output of
//! each RK4 substep, the state is advanced to it by a partial RK4 step, the impact law is applied
//! there and the substep is finished. The same root finder gives plane crossings for prediction
//! ([`Ball::predict_crossing`], the hit plane Π_h and the landing plane of §9).

use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;
use thiserror::Error;

/// Default maximum internal RK4 step, 1/6000 s (physics.md §6.1).
pub const H_MAX_DEFAULT: f64 = 1.0 / 6000.0;

/// Bad ball input.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BallError {
    /// A parameter out of its range.
    #[error("ball: parameter {name} = {value} is invalid ({why})")]
    BadParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What is required.
        why: &'static str,
    },
    /// A NaN or infinite state or time.
    #[error("ball: {what} is not finite ({value}) at t = {t}")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
        /// The first offending component.
        value: f64,
        /// Simulation time.
        t: f64,
    },
    /// A negative or non-finite step.
    #[error("ball: step h = {h} at t = {t} must be finite and >= 0")]
    BadStep {
        /// Step size (s).
        h: f64,
        /// Simulation time.
        t: f64,
    },
}

/// Quadratic drag constant k_D = ½ ρ_air C_D π ρ_b² / m (physics.md §6.1), in 1/m.
pub fn drag_constant(rho_air: f64, c_d: f64, radius: f64, mass: f64) -> f64 {
    0.5 * rho_air * c_d * PI * radius * radius / mass
}

/// Physical parameters (physics.md §6.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallParams {
    /// Ball radius ρ_b (m), default 0.020.
    pub radius: f64,
    /// Gravity g (m/s²), default 9.81; g_vec = (0, 0, −g).
    pub g: f64,
    /// Drag constant k_D (1/m); default from [`drag_constant`] (1.20, 0.45, 0.020 m, 2.7 g) = 0.1257.
    pub k_d: f64,
    /// Magnus constant k_M (dimensionless), default 0.
    pub k_m: f64,
    /// Spin ω_s (rad/s), default 0.
    pub spin: Vector3<f64>,
    /// Maximum internal RK4 step (s), default 1/6000.
    pub h_max: f64,
}

impl Default for BallParams {
    fn default() -> Self {
        Self {
            radius: 0.020,
            g: 9.81,
            k_d: drag_constant(1.20, 0.45, 0.020, 0.0027),
            k_m: 0.0,
            spin: Vector3::zeros(),
            h_max: H_MAX_DEFAULT,
        }
    }
}

/// A kinematic circular path `p(t) = c + ρ (cos φ(t) e1 + sin φ(t) e2)`, `φ(t) = φ0 + ω t`.
/// Speed ρ|ω|; the plane is spanned by the orthonormal pair (e1, e2).
///
/// With `spin_up` = T_s > 0 the angular rate ramps linearly from 0 to ω over [0, T_s]
/// (`φ = φ0 + ω t²/(2 T_s)`, then `φ0 + ω (t − T_s/2)`): the ball starts at rest, as a robot
/// starting at rest can follow; the tangential acceleration during the ramp is ρω/T_s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre c (m).
    pub center: Vector3<f64>,
    /// Radius ρ (m), > 0.
    pub radius: f64,
    /// Angular rate ω (rad/s); speed = ρ |ω|.
    pub angular_rate: f64,
    /// First in-plane unit vector.
    pub e1: Vector3<f64>,
    /// Second in-plane unit vector, orthogonal to e1.
    pub e2: Vector3<f64>,
    /// Phase φ0 at t = 0 (rad).
    pub phase0: f64,
    /// Spin-up time T_s (s), ≥ 0; 0 = full speed from t = 0.
    pub spin_up: f64,
}

impl Circle {
    /// Phase φ(t) and angular rate φ̇(t).
    fn phase(&self, t: f64) -> (f64, f64) {
        let (w, ts) = (self.angular_rate, self.spin_up);
        if ts > 0.0 && t < ts {
            let t = t.max(0.0);
            (self.phase0 + w * t * t / (2.0 * ts), w * t / ts)
        } else if ts > 0.0 {
            (self.phase0 + w * (t - 0.5 * ts), w)
        } else {
            (self.phase0 + w * t, w)
        }
    }

    /// Position and velocity at time `t`.
    pub fn state(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (phi, rate) = self.phase(t);
        let (s, c) = phi.sin_cos();
        let p = self.center + (self.e1 * c + self.e2 * s) * self.radius;
        let v = (self.e2 * c - self.e1 * s) * (self.radius * rate);
        (p, v)
    }
}

/// Which flight model is integrated (physics.md §6.1 test modes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BallMode {
    /// (i) g_vec = 0, k_D = 0 (and no Magnus): straight line at constant velocity.
    ConstantVelocity,
    /// (ii) gravity only, no drag, no Magnus.
    Ballistic,
    /// (iii) gravity, drag and Magnus with the parameters given.
    Full,
    /// Kinematic circle (not integrated; exact in time).
    Circle(Circle),
}

/// Ball state and model.
#[derive(Debug, Clone, PartialEq)]
pub struct Ball {
    mode: BallMode,
    params: BallParams,
    p: Vector3<f64>,
    v: Vector3<f64>,
}

fn finite(what: &'static str, v: &Vector3<f64>, t: f64) -> Result<(), BallError> {
    match v.iter().find(|x| !x.is_finite()) {
        Some(&value) => Err(BallError::NonFinite { what, value, t }),
        None => Ok(()),
    }
}

impl Ball {
    /// A ball at `p0`, `v0` at time `t0`. In [`BallMode::Circle`] the state is taken from the
    /// circle at `t0` and `p0`, `v0` are ignored.
    pub fn new(
        mode: BallMode,
        params: BallParams,
        t0: f64,
        p0: Vector3<f64>,
        v0: Vector3<f64>,
    ) -> Result<Self, BallError> {
        let bad = |name, value, why| Err(BallError::BadParameter { name, value, why });
        if !(params.radius.is_finite() && params.radius > 0.0) {
            return bad("radius", params.radius, "finite and > 0");
        }
        if !(params.h_max.is_finite() && params.h_max > 0.0) {
            return bad("h_max", params.h_max, "finite and > 0");
        }
        for (name, value) in [("g", params.g), ("k_d", params.k_d), ("k_m", params.k_m)] {
            if !value.is_finite() {
                return bad(name, value, "finite");
            }
        }
        if params.k_d < 0.0 {
            return bad("k_d", params.k_d, ">= 0");
        }
        finite("spin", &params.spin, t0)?;
        if !t0.is_finite() {
            return Err(BallError::NonFinite {
                what: "t0",
                value: t0,
                t: t0,
            });
        }
        let (p, v) = match mode {
            BallMode::Circle(c) => {
                finite("circle center", &c.center, t0)?;
                if !(c.radius.is_finite() && c.radius > 0.0) {
                    return bad("circle radius", c.radius, "finite and > 0");
                }
                for (name, value) in [
                    ("circle angular_rate", c.angular_rate),
                    ("circle phase0", c.phase0),
                ] {
                    if !value.is_finite() {
                        return bad(name, value, "finite");
                    }
                }
                if !(c.spin_up.is_finite() && c.spin_up >= 0.0) {
                    return bad("circle spin_up", c.spin_up, "finite and >= 0");
                }
                let ortho = (c.e1.norm() - 1.0)
                    .abs()
                    .max((c.e2.norm() - 1.0).abs())
                    .max(c.e1.dot(&c.e2).abs());
                if ortho.is_nan() || ortho >= 1e-9 {
                    return bad("circle e1/e2", ortho, "orthonormal pair (to 1e-9)");
                }
                c.state(t0)
            }
            _ => {
                finite("p0", &p0, t0)?;
                finite("v0", &v0, t0)?;
                (p0, v0)
            }
        };
        Ok(Self { mode, params, p, v })
    }

    /// Position (m).
    pub fn position(&self) -> Vector3<f64> {
        self.p
    }

    /// Velocity (m/s).
    pub fn velocity(&self) -> Vector3<f64> {
        self.v
    }

    /// The mode.
    pub fn mode(&self) -> &BallMode {
        &self.mode
    }

    /// The parameters.
    pub fn params(&self) -> &BallParams {
        &self.params
    }

    /// Acceleration `g_vec − k_D |v| v + k_M ω_s × v` for the mode (physics.md §6.1).
    pub fn acceleration(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let p = &self.params;
        match self.mode {
            BallMode::ConstantVelocity | BallMode::Circle(_) => Vector3::zeros(),
            BallMode::Ballistic => Vector3::new(0.0, 0.0, -p.g),
            BallMode::Full => {
                Vector3::new(0.0, 0.0, -p.g) - v * (p.k_d * v.norm()) + p.spin.cross(v) * p.k_m
            }
        }
    }

    /// Advances from `t` to `t + h` (any h ≥ 0): n = ⌈h / h_max⌉ RK4 steps of h/n
    /// (physics.md §6.1); the circle is evaluated exactly at `t + h`.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), BallError> {
        if !(h.is_finite() && h >= 0.0 && t.is_finite()) {
            return Err(BallError::BadStep { h, t });
        }
        if let BallMode::Circle(c) = self.mode {
            (self.p, self.v) = c.state(t + h);
            return Ok(());
        }
        if h == 0.0 {
            return Ok(());
        }
        // The relative slack keeps h = 50 ticks from becoming 51 substeps through round-off.
        let n = ((h / self.params.h_max) * (1.0 - 1e-12)).ceil().max(1.0);
        let hi = h / n;
        let (mut p, mut v) = (self.p, self.v);
        for _ in 0..(n as u64) {
            let k1v = self.acceleration(&v);
            let v2 = v + k1v * (0.5 * hi);
            let k2v = self.acceleration(&v2);
            let v3 = v + k2v * (0.5 * hi);
            let k3v = self.acceleration(&v3);
            let v4 = v + k3v * hi;
            let k4v = self.acceleration(&v4);
            p += (v + (v2 + v3) * 2.0 + v4) * (hi / 6.0);
            v += (k1v + (k2v + k3v) * 2.0 + k4v) * (hi / 6.0);
        }
        finite("position", &p, t + h)?;
        finite("velocity", &v, t + h)?;
        self.p = p;
        self.v = v;
        Ok(())
    }
}

/// Bisection stops when the bracket on ϑ is this narrow (physics.md §9.3).
pub const CROSSING_TOLERANCE: f64 = 1e-15;

/// Monomial coefficients (c0, c1, c2, c3) in ϑ ∈ [0, 1] of the cubic Hermite interpolant of a
/// scalar with values s0, s1 and time derivatives w0, w1 at the ends of a step of length h
/// (physics.md §9.3, the dense output p_H(ϑ) projected on a direction).
pub fn hermite_coefficients(s0: f64, w0: f64, s1: f64, w1: f64, h: f64) -> [f64; 4] {
    let (hw0, hw1) = (h * w0, h * w1);
    [
        s0,
        hw0,
        -3.0 * s0 - 2.0 * hw0 + 3.0 * s1 - hw1,
        2.0 * s0 + hw0 - 2.0 * s1 + hw1,
    ]
}

fn cubic(c: &[f64; 4], x: f64) -> f64 {
    ((c[3] * x + c[2]) * x + c[1]) * x + c[0]
}

/// First ϑ* ∈ (0, 1] where the cubic d(ϑ) = c0 + c1ϑ + c2ϑ² + c3ϑ³ goes from > 0 to ≤ 0
/// (physics.md §9.3 step 1): only if d(0) > 0; [0, 1] is split at the real roots of d′ in
/// (0, 1), d is monotone on each piece, and the root of the first piece that ends at d ≤ 0 is
/// bisected to [`CROSSING_TOLERANCE`]. Returns the end of the final bracket where d ≤ 0.
pub fn first_crossing(c: &[f64; 4]) -> Option<f64> {
    if c.iter().any(|x| !x.is_finite()) || c[0] <= 0.0 {
        return None;
    }
    // d′(ϑ) = 3c3 ϑ² + 2c2 ϑ + c1.
    let (a, b, k) = (3.0 * c[3], 2.0 * c[2], c[1]);
    let mut roots = [f64::NAN; 2];
    if a == 0.0 {
        if b != 0.0 {
            roots[0] = -k / b;
        }
    } else {
        let disc = b * b - 4.0 * a * k;
        if disc >= 0.0 {
            // Stable form: no cancellation when a is tiny (the usual Hermite case).
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            roots[0] = q / a;
            if q != 0.0 {
                roots[1] = k / q;
            }
        }
    }
    roots.sort_by(|x, y| x.total_cmp(y));
    // Piece ends 0 < r1 < r2 < 1 (no allocation: this runs once per ball substep).
    let mut splits = [0.0; 4];
    let mut len = 1;
    for r in roots.into_iter().filter(|r| *r > 0.0 && *r < 1.0) {
        splits[len] = r;
        len += 1;
    }
    splits[len] = 1.0;
    for w in splits[..=len].windows(2) {
        let (mut lo, mut hi) = (w[0], w[1]);
        if cubic(c, hi) <= 0.0 {
            if cubic(c, lo) <= 0.0 {
                return Some(lo);
            }
            while hi - lo > CROSSING_TOLERANCE {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if cubic(c, mid) > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(hi);
        }
    }
    None
}

/// The paddle of physics.md §9.1/§9.3: disc centre `c = P + ^E p_pad`, radius R_pad, normal
/// restitution e_n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaddleParams {
    /// ^E p_pad, disc centre offset from the platform centre P (m), default (0.10, 0, −0.15).
    pub offset: Vector3<f64>,
    /// R_pad, disc radius (m), default 0.075.
    pub radius: f64,
    /// e_n, normal restitution, default 0.85.
    pub restitution: f64,
}

impl Default for PaddleParams {
    fn default() -> Self {
        Self {
            offset: Vector3::new(0.10, 0.0, -0.15),
            radius: 0.075,
            restitution: 0.85,
        }
    }
}

impl PaddleParams {
    /// Checks the ranges: offset finite, R_pad > 0, e_n ∈ [0, 1].
    pub fn validate(&self) -> Result<(), BallError> {
        let bad = |name, value, why| Err(BallError::BadParameter { name, value, why });
        if let Some(&value) = self.offset.iter().find(|x| !x.is_finite()) {
            return bad("paddle offset", value, "finite");
        }
        if !(self.radius.is_finite() && self.radius > 0.0) {
            return bad("paddle radius", self.radius, "finite and > 0");
        }
        if !(self.restitution >= 0.0 && self.restitution <= 1.0) {
            return bad("restitution e_n", self.restitution, "in [0, 1]");
        }
        Ok(())
    }
}

/// Paddle pose and velocity latched at a master event t_k (physics.md §9.3): over the step the
/// centre moves as `c(t) = c_k + (t − t_k) V_k` with V_k, n_k, ω_k held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaddleLatch {
    /// Latch time t_k (s).
    pub t: f64,
    /// Disc centre c_k = P + ^E p_pad (m).
    pub center: Vector3<f64>,
    /// Disc centre velocity V_k = Ṗ (m/s).
    pub velocity: Vector3<f64>,
    /// Face normal n_k = R e_3 (unit).
    pub normal: Vector3<f64>,
    /// Spatial angular velocity ω_k = R ω (rad/s).
    pub spin: Vector3<f64>,
    /// Disc radius R_pad (m).
    pub radius: f64,
    /// Normal restitution e_n.
    pub restitution: f64,
}

impl PaddleLatch {
    /// Latches the component inputs at t_k: platform P, Ṗ (delta robot) and the paddle
    /// attitude R with its body angular velocity ω (rigid body), physics.md §9.3.
    pub fn new(
        t: f64,
        platform: &Vector3<f64>,
        platform_velocity: &Vector3<f64>,
        attitude: &Matrix3<f64>,
        angular_velocity: &Vector3<f64>,
        paddle: &PaddleParams,
    ) -> Result<Self, BallError> {
        paddle.validate()?;
        if !t.is_finite() {
            return Err(BallError::NonFinite {
                what: "latch time",
                value: t,
                t,
            });
        }
        finite("platform position P", platform, t)?;
        finite("platform velocity dP", platform_velocity, t)?;
        finite("paddle angular velocity", angular_velocity, t)?;
        if let Some(&value) = attitude.iter().find(|x| !x.is_finite()) {
            return Err(BallError::NonFinite {
                what: "paddle attitude R",
                value,
                t,
            });
        }
        let ortho = (attitude.transpose() * attitude - Matrix3::identity()).amax();
        if !(ortho < 1e-6 && (attitude.determinant() - 1.0).abs() < 1e-6) {
            return Err(BallError::BadParameter {
                name: "paddle attitude R",
                value: ortho,
                why: "a rotation matrix (to 1e-6)",
            });
        }
        Ok(Self {
            t,
            center: platform + paddle.offset,
            velocity: *platform_velocity,
            normal: attitude.column(2).into_owned(),
            spin: attitude * angular_velocity,
            radius: paddle.radius,
            restitution: paddle.restitution,
        })
    }

    /// Disc centre c(t) = c_k + (t − t_k) V_k.
    pub fn center_at(&self, t: f64) -> Vector3<f64> {
        self.center + self.velocity * (t - self.t)
    }

    /// Contact-point velocity `v_c = V + ω × (p_b − ρ_b n − c)` (physics.md §9.2) at time t.
    pub fn contact_velocity(&self, t: f64, ball: &Vector3<f64>, ball_radius: f64) -> Vector3<f64> {
        let c = self.center_at(t);
        self.velocity + self.spin.cross(&(ball - self.normal * ball_radius - c))
    }
}

/// Impact law of physics.md §6.1/§9.2: `v⁺ = v⁻ − (1 + e_n)((v⁻ − v_c)·n) n` when the ball
/// approaches the face ((v⁻ − v_c)·n < 0); `None` otherwise (no impact).
pub fn impact_velocity(
    v_minus: &Vector3<f64>,
    contact_velocity: &Vector3<f64>,
    normal: &Vector3<f64>,
    restitution: f64,
) -> Option<Vector3<f64>> {
    let approach = (v_minus - contact_velocity).dot(normal);
    (approach < 0.0).then(|| v_minus - normal * ((1.0 + restitution) * approach))
}

/// Why a crossing of the paddle plane is not an impact (physics.md §9.3 step 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoImpact {
    /// |r_t| > R_pad: the plane is crossed outside the disc (rim not modelled).
    OutsideDisc,
    /// (v_b − v_c)·n ≥ 0: the ball does not approach the face.
    NotApproaching,
}

/// A crossing of the paddle plane found inside a ball step (physics.md §9.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaddleCrossing {
    /// Crossing time t_c = t_j + ϑ* h (s).
    pub t: f64,
    /// Phase ϑ* within the RK4 substep.
    pub phase: f64,
    /// Ball position at t_c (kept by the impact) (m).
    pub position: Vector3<f64>,
    /// Ball velocity before the impact v_b⁻ (m/s).
    pub v_minus: Vector3<f64>,
    /// Ball velocity after it, v_b⁺ (equal to v_b⁻ when there is no impact) (m/s).
    pub v_plus: Vector3<f64>,
    /// Contact-point velocity v_c (m/s).
    pub contact_velocity: Vector3<f64>,
    /// In-plane offset r_t of the ball centre from the disc centre (m).
    pub r_t: Vector3<f64>,
    /// `None` if the impact law was applied, else why not.
    pub no_impact: Option<NoImpact>,
}

impl PaddleCrossing {
    /// The impact law was applied.
    pub fn is_impact(&self) -> bool {
        self.no_impact.is_none()
    }
}

/// A crossing of a fixed plane `n·p = offset` in the direction of −n (physics.md §9.3 root on
/// the dense output), e.g. the hit plane Π_h or the landing plane z_L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneCrossing {
    /// Crossing time (s).
    pub t: f64,
    /// Ball position there, from a partial RK4 step (m).
    pub position: Vector3<f64>,
    /// Ball velocity there (m/s).
    pub velocity: Vector3<f64>,
}

impl Ball {
    /// One classical RK4 step of length h from (p, v) (physics.md §6.1).
    fn rk4(&self, p: &Vector3<f64>, v: &Vector3<f64>, h: f64) -> (Vector3<f64>, Vector3<f64>) {
        let k1v = self.acceleration(v);
        let v2 = v + k1v * (0.5 * h);
        let k2v = self.acceleration(&v2);
        let v3 = v + k2v * (0.5 * h);
        let k3v = self.acceleration(&v3);
        let v4 = v + k3v * h;
        let k4v = self.acceleration(&v4);
        (
            p + (v + (v2 + v3) * 2.0 + v4) * (h / 6.0),
            v + (k1v + (k2v + k3v) * 2.0 + k4v) * (h / 6.0),
        )
    }

    /// Sets the state (m, m/s), e.g. to restore a snapshot; errors on a non-finite value.
    pub fn set_state(&mut self, p: Vector3<f64>, v: Vector3<f64>, t: f64) -> Result<(), BallError> {
        finite("position", &p, t)?;
        finite("velocity", &v, t)?;
        self.p = p;
        self.v = v;
        Ok(())
    }

    /// Like [`Ball::step`] with the paddle of `latch` (physics.md §9.3): per RK4 substep
    /// [t_j, t_j + h], the cubic `d(ϑ) = n_k·(p_H(ϑ) − c(t_j + ϑh)) − ρ_b` on the Hermite dense
    /// output is searched for its first crossing ϑ* ([`first_crossing`]); the state at t_c is one
    /// RK4 step of ϑ*h; if |r_t| ≤ R_pad and (v_b − v_c)·n_k < 0 the impact law is applied
    /// (p_b kept) and the substep is finished by RK4 over (1 − ϑ*)h.
    ///
    /// Returns the impact of the step if there was one, else the last crossing without impact,
    /// else `None`. The kinematic circle mode ignores the paddle.
    pub fn step_with_paddle(
        &mut self,
        t: f64,
        h: f64,
        latch: &PaddleLatch,
    ) -> Result<Option<PaddleCrossing>, BallError> {
        if !(h.is_finite() && h >= 0.0 && t.is_finite()) {
            return Err(BallError::BadStep { h, t });
        }
        if matches!(self.mode, BallMode::Circle(_)) || h == 0.0 {
            self.step(t, h)?;
            return Ok(None);
        }
        let n_sub = ((h / self.params.h_max) * (1.0 - 1e-12)).ceil().max(1.0);
        let hi = h / n_sub;
        let rho = self.params.radius;
        let n = latch.normal;
        let (mut p, mut v) = (self.p, self.v);
        let mut result: Option<PaddleCrossing> = None;
        for j in 0..(n_sub as u64) {
            let t_j = t + j as f64 * hi;
            let (p1, v1) = self.rk4(&p, &v, hi);
            let gap = |t: f64, p: &Vector3<f64>| n.dot(&(p - latch.center_at(t))) - rho;
            let coeffs = hermite_coefficients(
                gap(t_j, &p),
                n.dot(&(v - latch.velocity)),
                gap(t_j + hi, &p1),
                n.dot(&(v1 - latch.velocity)),
                hi,
            );
            let Some(phase) = first_crossing(&coeffs) else {
                (p, v) = (p1, v1);
                continue;
            };
            let t_c = t_j + phase * hi;
            let (p_c, v_c_ball) = self.rk4(&p, &v, phase * hi);
            let rel = p_c - latch.center_at(t_c);
            let r_t = rel - n * rel.dot(&n);
            let v_contact = latch.contact_velocity(t_c, &p_c, rho);
            let (v_plus, no_impact) = if r_t.norm() > latch.radius {
                (v_c_ball, Some(NoImpact::OutsideDisc))
            } else {
                match impact_velocity(&v_c_ball, &v_contact, &n, latch.restitution) {
                    Some(v_plus) => (v_plus, None),
                    None => (v_c_ball, Some(NoImpact::NotApproaching)),
                }
            };
            let crossing = PaddleCrossing {
                t: t_c,
                phase,
                position: p_c,
                v_minus: v_c_ball,
                v_plus,
                contact_velocity: v_contact,
                r_t,
                no_impact,
            };
            if crossing.is_impact() {
                (p, v) = self.rk4(&p_c, &crossing.v_plus, (1.0 - phase) * hi);
            } else {
                (p, v) = (p1, v1);
            }
            if crossing.is_impact() || result.is_none_or(|r| !r.is_impact()) {
                result = Some(crossing);
            }
        }
        finite("position", &p, t + h)?;
        finite("velocity", &v, t + h)?;
        self.p = p;
        self.v = v;
        Ok(result)
    }

    /// Predicts the flight from the current state at `t0`, in RK4 substeps of exactly h_max
    /// (the tick grid when t0 is on it), until the first crossing of the plane `n·p = offset`
    /// towards −n (physics.md §9.3 root finding with d = n·p − offset on the dense output),
    /// or `t_max` (`None`: no crossing before it). The ball itself is not changed.
    pub fn predict_crossing(
        &self,
        t0: f64,
        normal: &Vector3<f64>,
        offset: f64,
        t_max: f64,
    ) -> Result<Option<PlaneCrossing>, BallError> {
        if !(t0.is_finite() && t_max.is_finite()) {
            return Err(BallError::BadStep {
                h: t_max - t0,
                t: t0,
            });
        }
        finite("plane normal", normal, t0)?;
        if !offset.is_finite() {
            return Err(BallError::NonFinite {
                what: "plane offset",
                value: offset,
                t: t0,
            });
        }
        let h = self.params.h_max;
        let (mut p, mut v) = (self.p, self.v);
        let mut j = 0u64;
        loop {
            let t_j = t0 + j as f64 * h;
            if t_j >= t_max {
                return Ok(None);
            }
            let (p1, v1) = self.rk4(&p, &v, h);
            let coeffs = hermite_coefficients(
                normal.dot(&p) - offset,
                normal.dot(&v),
                normal.dot(&p1) - offset,
                normal.dot(&v1),
                h,
            );
            if let Some(phase) = first_crossing(&coeffs) {
                let (pc, vc) = self.rk4(&p, &v, phase * h);
                finite("predicted position", &pc, t_j)?;
                return Ok(Some(PlaneCrossing {
                    t: t_j + phase * h,
                    position: pc,
                    velocity: vc,
                }));
            }
            if !(p1.iter().all(|x| x.is_finite()) && v1.iter().all(|x| x.is_finite())) {
                return Err(BallError::NonFinite {
                    what: "predicted state",
                    value: f64::NAN,
                    t: t_j,
                });
            }
            (p, v) = (p1, v1);
            j += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const P0: Vector3<f64> = Vector3::new(0.1, -0.05, -0.3);

    fn run(mode: BallMode, params: BallParams, v0: Vector3<f64>, h: f64, n: u64) -> Ball {
        let mut b = Ball::new(mode, params, 0.0, P0, v0).expect("valid ball");
        for i in 0..n {
            b.step(i as f64 * h, h).expect("finite step");
        }
        b
    }

    #[test]
    fn constant_velocity_and_ballistic_are_exact() {
        let v0 = Vector3::new(0.5, -0.3, 1.0);
        let b = run(
            BallMode::ConstantVelocity,
            BallParams::default(),
            v0,
            1.0 / 120.0,
            240,
        );
        assert!((b.position() - (P0 + v0 * 2.0)).amax() < 1e-12);
        // RK4 is exact for the quadratic p(t) of a drag-free ballistic flight; only the
        // round-off of 9000 substeps remains.
        let t = 1.5;
        let b = run(
            BallMode::Ballistic,
            BallParams::default(),
            v0,
            1.0 / 120.0,
            180,
        );
        let exact = P0 + v0 * t + Vector3::new(0.0, 0.0, -0.5 * 9.81 * t * t);
        println!(
            "ballistic: |p - exact| = {:.2e}",
            (b.position() - exact).amax()
        );
        assert!((b.position() - exact).amax() < 1e-10);
        assert!((b.velocity() - (v0 + Vector3::new(0.0, 0.0, -9.81 * t))).amax() < 1e-10);
    }

    #[test]
    fn full_model_terminal_speed_and_outer_step_independence() {
        let params = BallParams::default();
        assert_relative_eq!(params.k_d, 0.126, max_relative = 3e-3);
        // Falling from rest for 10 s approaches the terminal speed sqrt(g/k_D) ≈ 8.8 m/s.
        let b = run(BallMode::Full, params, Vector3::zeros(), 0.01, 1000);
        let vt = (params.g / params.k_d).sqrt();
        println!(
            "terminal speed {:.4} m/s, reached {:.4}",
            vt,
            -b.velocity().z
        );
        assert_relative_eq!(vt, 8.8, max_relative = 5e-3);
        assert_relative_eq!(-b.velocity().z, vt, max_relative = 1e-3);
        // One call over 1/120 s equals fifty calls of 1/6000 s (same internal steps).
        let v0 = Vector3::new(3.0, 1.0, 4.0);
        let a = run(BallMode::Full, params, v0, 1.0 / 120.0, 12);
        let b = run(BallMode::Full, params, v0, 1.0 / 6000.0, 600);
        assert!((a.position() - b.position()).amax() < 1e-12);
        // Fourth order: halving h_max cuts the error about 16× against a fine reference.
        let with_h =
            |h_max| run(BallMode::Full, BallParams { h_max, ..params }, v0, 0.05, 10).position();
        let reference = with_h(1e-5);
        let e1 = (with_h(0.01) - reference).norm();
        let e2 = (with_h(0.005) - reference).norm();
        println!("RK4 order check: err(h)/err(h/2) = {:.2}", e1 / e2);
        assert!(e1 / e2 > 12.0 && e1 / e2 < 20.0);
    }

    #[test]
    fn magnus_turns_without_changing_speed_and_circle() {
        let params = BallParams {
            g: 0.0,
            k_d: 0.0,
            k_m: 0.01,
            spin: Vector3::new(0.0, 0.0, 300.0),
            ..BallParams::default()
        };
        let v0 = Vector3::new(2.0, 0.0, 0.0);
        let b = run(BallMode::Full, params, v0, 1.0 / 120.0, 120);
        assert_relative_eq!(b.velocity().norm(), 2.0, max_relative = 1e-9);
        // ω_s × v with ω_s ∥ +z turns +x towards +y.
        assert!(b.velocity().y > 0.1);
        let c = Circle {
            center: Vector3::new(0.0, 0.0, -0.35),
            radius: 0.1,
            angular_rate: 5.0,
            e1: Vector3::x(),
            e2: Vector3::y(),
            phase0: 0.3,
            spin_up: 0.0,
        };
        let b = run(BallMode::Circle(c), params, P0, 1.0 / 120.0, 77);
        assert_relative_eq!((b.position() - c.center).norm(), 0.1, max_relative = 1e-12);
        assert_relative_eq!(b.velocity().norm(), 0.5, max_relative = 1e-12);
    }

    #[test]
    fn bad_input_is_an_error() {
        let p = BallParams::default();
        let z = Vector3::zeros();
        assert!(Ball::new(BallMode::Full, BallParams { h_max: 0.0, ..p }, 0.0, z, z).is_err());
        assert!(Ball::new(BallMode::Full, p, 0.0, Vector3::new(f64::NAN, 0.0, 0.0), z).is_err());
        let c = Circle {
            center: z,
            radius: 0.1,
            angular_rate: 1.0,
            e1: Vector3::x(),
            e2: Vector3::new(1.0, 1.0, 0.0),
            phase0: 0.0,
            spin_up: 0.0,
        };
        assert!(matches!(
            Ball::new(BallMode::Circle(c), p, 0.0, z, z),
            Err(BallError::BadParameter { .. })
        ));
        let mut b = Ball::new(BallMode::Full, p, 0.0, z, z).expect("valid");
        assert!(matches!(b.step(0.0, -1.0), Err(BallError::BadStep { .. })));
    }
    #[test]
    fn circle_spin_up_starts_at_rest_and_reaches_full_speed() {
        let c = Circle {
            center: Vector3::new(0.0, 0.0, -1.15),
            radius: 0.15,
            angular_rate: 1.0 / 0.15,
            e1: Vector3::x(),
            e2: Vector3::y(),
            phase0: 0.0,
            spin_up: 0.5,
        };
        let (p0, v0) = c.state(0.0);
        assert_relative_eq!(p0, Vector3::new(0.15, 0.0, -1.15), epsilon = 1e-15);
        assert_eq!(v0.norm(), 0.0);
        assert_relative_eq!(c.state(0.25).1.norm(), 0.5, max_relative = 1e-12);
        assert_relative_eq!(c.state(2.0).1.norm(), 1.0, max_relative = 1e-12);
        // Position is continuous at the end of the ramp and the velocity is its derivative.
        let h = 1e-6;
        for t in [0.1, 0.5, 1.3] {
            let fd = (c.state(t + h).0 - c.state(t - h).0) / (2.0 * h);
            assert_relative_eq!(fd, c.state(t).1, epsilon = 1e-6);
        }
    }
}

/// physics.md §9.5 T-H3: the ball component alone against a prescribed paddle motion.
#[cfg(test)]
mod paddle_tests {
    use super::*;
    use crate::hit::{HitParams, HitSolution, predict_hit_plane, solve_hit};

    struct Th3 {
        crossings: Vec<PaddleCrossing>,
        landing: Option<PlaneCrossing>,
    }

    fn solution() -> (BallParams, HitParams, HitSolution) {
        let (bp, hp) = (BallParams::default(), HitParams::default());
        let (p0, v0) = (
            Vector3::new(2.30, 0.15, -1.05),
            Vector3::new(-5.00, -0.25, 2.60),
        );
        let pr = predict_hit_plane(&bp, hp.x_h, hp.horizon, 0.0, &p0, &v0).expect("crossing");
        (bp, hp, solve_hit(&bp, &hp, &pr).expect("hit"))
    }

    /// Paddle `c(t) = c_h + shift + V_h(t − t̂_h) + ½A(t − t̂_h)²`, n = n_p, ω = 0, latched every
    /// 0.5 ms; the ball steps 0.5 ms (3 substeps). Landing: first z_L crossing after the last
    /// crossing, predicted from the state at the end of that step (the run goes on without
    /// any further crossing).
    fn run(accel: Vector3<f64>, shift: Vector3<f64>) -> Th3 {
        let (bp, hp, s) = solution();
        let t_h = s.prediction.t;
        let mut ball = Ball::new(
            BallMode::Full,
            bp,
            0.0,
            Vector3::new(2.30, 0.15, -1.05),
            Vector3::new(-5.00, -0.25, 2.60),
        )
        .expect("valid");
        let attitude = s.attitude;
        let mut out = Th3 {
            crossings: vec![],
            landing: None,
        };
        for k in 0..1000u64 {
            let t = k as f64 / 2000.0;
            let dt = t - t_h;
            let c = s.paddle_center + shift + s.paddle_velocity * dt + accel * (0.5 * dt * dt);
            let v = s.paddle_velocity + accel * dt;
            let latch = PaddleLatch::new(
                t,
                &(c - hp.paddle.offset),
                &v,
                &attitude,
                &Vector3::zeros(),
                &hp.paddle,
            )
            .expect("valid latch");
            if let Some(crossing) = ball.step_with_paddle(t, 0.5e-3, &latch).expect("step") {
                out.crossings.push(crossing);
                out.landing = ball
                    .predict_crossing(t + 0.5e-3, &Vector3::z(), hp.landing.z, 5.0)
                    .expect("finite");
            }
        }
        out
    }

    fn miss(landing: &PlaneCrossing) -> f64 {
        let p_l = HitParams::default().landing;
        (landing.position.xy() - p_l.xy()).norm()
    }

    #[test]
    fn t_h3a_latched_paddle_at_the_hit_pose() {
        let (_, hp, s) = solution();
        let r = run(Vector3::zeros(), Vector3::zeros());
        assert_eq!(r.crossings.len(), 1);
        let c = r.crossings[0];
        let landing = r.landing.expect("lands");
        println!(
            "T-H3a: t_c - t_h = {:.2e}, phase = {:.6} (ref 0.084040), |r_t| = {:.2e}, |landing - p_L| = {:.2e} at t = {:.12}",
            c.t - s.prediction.t,
            c.phase,
            c.r_t.norm(),
            (landing.position - hp.landing).amax(),
            landing.t
        );
        assert!(c.is_impact());
        assert!((c.t - s.prediction.t).abs() < 1e-12);
        assert!((c.phase - 0.084040).abs() < 5e-7);
        assert!(c.r_t.norm() < 1e-12);
        assert!((landing.position - hp.landing).amax() < 1e-12);
        assert!((c.v_plus - s.v_plus).amax() < 1e-9);
    }

    #[test]
    fn t_h3b_accelerating_paddle() {
        let r = run(Vector3::new(-20.0, 0.0, 10.0), Vector3::zeros());
        assert_eq!(r.crossings.len(), 1);
        let c = r.crossings[0];
        let landing = r.landing.expect("lands");
        let v_ref = Vector3::new(5.4351314039, -0.7988615206, 0.8430759883);
        println!(
            "T-H3b: t_c = {:.12} (ref 0.457680622971), v+ = {:?}, |dv+| = {:.2e}, miss = {:.4} mm (ref 2.3702)",
            c.t,
            c.v_plus.as_slice(),
            (c.v_plus - v_ref).amax(),
            miss(&landing) * 1e3
        );
        assert!(c.is_impact());
        assert!((c.t - 0.457680622971).abs() < 1e-9);
        assert!((c.v_plus - v_ref).amax() < 1e-9);
        assert!((miss(&landing) - 2.3702e-3).abs() < 5e-8);
    }

    #[test]
    fn t_h3c_shifted_paddle_is_missed() {
        let r = run(Vector3::zeros(), Vector3::new(0.0, 0.08, 0.0));
        assert_eq!(r.crossings.len(), 1);
        let c = r.crossings[0];
        println!(
            "T-H3c: plane crossed at {:.10} (ref 0.4586319561), |r_t| = {:.6} (ref 0.080282), {:?}",
            c.t,
            c.r_t.norm(),
            c.no_impact
        );
        assert_eq!(c.no_impact, Some(NoImpact::OutsideDisc));
        assert_eq!(c.v_plus, c.v_minus);
        assert!((c.t - 0.4586319561).abs() < 1e-9);
        assert!((c.r_t.norm() - 0.080282).abs() < 5e-7);
    }

    #[test]
    fn impact_law_and_paddle_free_step() {
        // Normal component reversed and scaled by e_n relative to the contact point, tangential
        // component kept; a receding ball is no impact.
        let n = Vector3::new(1.0, 2.0, 2.0) / 3.0;
        let (v, vc) = (Vector3::new(-3.0, 0.5, -1.0), Vector3::new(0.2, 0.1, 0.3));
        let vp = impact_velocity(&v, &vc, &n, 0.85).expect("approaching");
        assert!(((vp - vc).dot(&n) + 0.85 * (v - vc).dot(&n)).abs() < 1e-15);
        let tangential = |w: Vector3<f64>| w - n * w.dot(&n);
        assert!((tangential(vp) - tangential(v)).amax() < 1e-15);
        assert_eq!(impact_velocity(&-v, &vc, &n, 0.85), None);
        // With the paddle out of reach the contact step is the plain step, bit for bit.
        let (p0, v0) = (
            Vector3::new(2.30, 0.15, -1.05),
            Vector3::new(-5.00, -0.25, 2.60),
        );
        let mut a = Ball::new(BallMode::Full, BallParams::default(), 0.0, p0, v0).expect("ok");
        let mut b = a.clone();
        let latch = PaddleLatch::new(
            0.0,
            &Vector3::new(0.0, 0.0, -0.75),
            &Vector3::zeros(),
            &crate::hit::HitParams::default().rest_attitude,
            &Vector3::zeros(),
            &PaddleParams::default(),
        )
        .expect("latch");
        for k in 0..400u64 {
            let t = k as f64 / 2000.0;
            a.step(t, 0.5e-3).expect("step");
            assert_eq!(b.step_with_paddle(t, 0.5e-3, &latch).expect("step"), None);
        }
        assert_eq!(a, b);
        // A spinning paddle adds ω × (p_b − ρ_b n − c) to the contact velocity.
        let spin_latch = PaddleLatch {
            spin: Vector3::new(0.0, 0.0, 10.0),
            ..latch
        };
        let ball = latch.center + latch.normal * 0.02 + Vector3::new(0.0, 0.05, 0.0);
        let vc = spin_latch.contact_velocity(0.0, &ball, 0.02);
        assert!((vc - Vector3::new(-0.5, 0.0, 0.0)).amax() < 1e-15);
    }

    #[test]
    fn crossing_root_finder_and_bad_latch() {
        // d(ϑ) = −(ϑ − 0.3)(ϑ − 0.6)(ϑ − 0.9) = 0.162 − 0.99ϑ + 1.8ϑ² − ϑ³: first down-crossing
        // at 0.3; its negative starts at d(0) < 0 and has none.
        let c = [0.162, -0.99, 1.8, -1.0];
        let root = first_crossing(&c).expect("root");
        assert!((root - 0.3).abs() < 1e-14, "{root}");
        assert_eq!(first_crossing(&c.map(|x| -x)), None);
        // A dip that touches zero only between samples is found through the split at d' = 0:
        // d = (ϑ − 0.5)² − 1e-6 ≥ 0 at both ends.
        let dip = first_crossing(&[0.25 - 1e-6, -1.0, 1.0, 0.0]).expect("dip root");
        assert!((dip - 0.499).abs() < 1e-12, "{dip}");
        assert_eq!(first_crossing(&[1.0, 0.0, 0.0, 0.0]), None);
        let bad = PaddleLatch::new(
            0.0,
            &Vector3::zeros(),
            &Vector3::zeros(),
            &(Matrix3::identity() * 2.0),
            &Vector3::zeros(),
            &PaddleParams::default(),
        );
        assert!(matches!(bad, Err(BallError::BadParameter { .. })));
        let bad = PaddleParams {
            restitution: 1.5,
            ..PaddleParams::default()
        };
        assert!(bad.validate().is_err());
    }
}
