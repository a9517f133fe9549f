//! Ball flight (physics.md §6.1): `ṗ_b = v_b`, `v̇_b = g_vec − k_D |v_b| v_b + k_M ω_s × v_b`,
//! integrated by classical RK4 with an internal step of at most 1/6000 s, over any outer step.
//!
//! Test modes of §6.1: constant velocity, ballistic without drag, the full model, and a kinematic
//! circle (an extra mode for tracking tests). The optional paddle impact of §6.1 is not implemented.

use nalgebra::Vector3;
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
