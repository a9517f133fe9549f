//! Eye-in-hand pinhole camera at 120 Hz with r frames of latency (physics.md §6.2).
//!
//! Frame k is captured at t_k from the true ball position and the true platform position:
//! `^C p_b = ^C R_W (^W p_b − ^W p_C)`, `^W p_C = P + ^E p_C`, then
//! `u = c_x + f X/Z`, `v = c_y + f Y/Z`, `d = 2 f ρ_b / sqrt(D² − ρ_b²)`.
//! [`reconstruct`] is the exact inverse. [`Camera::capture`] queues frame k and releases frame
//! k − r with its capture time, so the measurement of t_k reaches the controller at t_{k+r}.
//! Optional seeded Gaussian pixel noise (off by default) comes from [`NoiseRng`].
//!
//! The whole mutable state of a camera (generator, latency buffer, frame counter) is a small
//! [`CameraState`] of at most r frames: [`Camera::state`] takes it and [`Camera::restore`]
//! puts it back exactly, so a run continued from a restored state is bit-identical.

use nalgebra::{Matrix3, Vector3};
use std::collections::VecDeque;
use thiserror::Error;

/// Bad camera input.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CameraError {
    /// A parameter out of its range.
    #[error("camera: parameter {name} = {value} is invalid ({why})")]
    BadParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What is required.
        why: &'static str,
    },
    /// A NaN or infinite input.
    #[error("camera: {what} is not finite ({value}) at t = {t}")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// First offending component.
        value: f64,
        /// Simulation time.
        t: f64,
    },
    /// A state snapshot that no camera with these parameters can be in.
    #[error("camera: cannot restore the state: {why}")]
    BadState {
        /// What is inconsistent.
        why: String,
    },
    /// A measurement that cannot be inverted (d ≤ 0 or not finite).
    #[error(
        "camera: cannot reconstruct from u = {u}, v = {v}, d = {d} px (needs finite values and d > 0)"
    )]
    BadMeasurement {
        /// Column (px).
        u: f64,
        /// Row (px).
        v: f64,
        /// Apparent diameter (px).
        d: f64,
    },
}

/// Seeded Gaussian measurement noise (physics.md §6.2: σ_uv = 0.1 px, σ_d = 0.2 px).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseParams {
    /// Noise on (off by default).
    pub enabled: bool,
    /// Standard deviation of u and v (px).
    pub sigma_uv: f64,
    /// Standard deviation of d (px).
    pub sigma_d: f64,
    /// PRNG seed.
    pub seed: u64,
}

impl Default for NoiseParams {
    fn default() -> Self {
        Self {
            enabled: false,
            sigma_uv: 0.1,
            sigma_d: 0.2,
            seed: 0x5EED,
        }
    }
}

/// Camera mounting, intrinsics and latency (physics.md §6.2 defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraParams {
    /// ^W R_C, constant (default diag(1, −1, −1), looking down). Must be a rotation.
    pub r_wc: Matrix3<f64>,
    /// ^E p_C lens-centre offset from P (m), default (0, 0, −0.05).
    pub p_ec: Vector3<f64>,
    /// Focal length f (px), default 800.
    pub focal: f64,
    /// Principal point c_x (px), default 320.
    pub cx: f64,
    /// Principal point c_y (px), default 240.
    pub cy: f64,
    /// Image width (px), default 640.
    pub width: f64,
    /// Image height (px), default 480.
    pub height: f64,
    /// Ball radius ρ_b (m), default 0.020.
    pub ball_radius: f64,
    /// Latency r in frames, default 2.
    pub latency: usize,
    /// Pixel noise (off by default).
    pub noise: NoiseParams,
}

impl Default for CameraParams {
    fn default() -> Self {
        Self {
            r_wc: Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0)),
            p_ec: Vector3::new(0.0, 0.0, -0.05),
            focal: 800.0,
            cx: 320.0,
            cy: 240.0,
            width: 640.0,
            height: 480.0,
            ball_radius: 0.020,
            latency: 2,
            noise: NoiseParams::default(),
        }
    }
}

impl CameraParams {
    /// Checks ranges and that ^W R_C is a rotation (to 1e-9).
    pub fn validate(&self) -> Result<(), CameraError> {
        let bad = |name, value, why| Err(CameraError::BadParameter { name, value, why });
        let ortho = (self.r_wc.transpose() * self.r_wc - Matrix3::identity()).amax();
        if !(ortho < 1e-9 && (self.r_wc.determinant() - 1.0).abs() < 1e-9) {
            return bad("r_wc", ortho, "a rotation matrix (orthonormal, det +1)");
        }
        for (name, value) in [
            ("focal", self.focal),
            ("width", self.width),
            ("height", self.height),
            ("ball_radius", self.ball_radius),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return bad(name, value, "finite and > 0");
            }
        }
        for (name, value) in [("cx", self.cx), ("cy", self.cy)] {
            if !value.is_finite() {
                return bad(name, value, "finite");
            }
        }
        if let Some(&value) = self.p_ec.iter().find(|x| !x.is_finite()) {
            return bad("p_ec", value, "finite");
        }
        let n = &self.noise;
        for (name, value) in [("sigma_uv", n.sigma_uv), ("sigma_d", n.sigma_d)] {
            if !(value.is_finite() && value >= 0.0) {
                return bad(name, value, "finite and >= 0");
            }
        }
        Ok(())
    }

    /// Camera (lens-centre) position ^W p_C = P + ^E p_C (physics.md §6.2).
    pub fn camera_position(&self, platform: &Vector3<f64>) -> Vector3<f64> {
        platform + self.p_ec
    }

    /// Ball in camera coordinates `^C p_b = ^C R_W (^W p_b − ^W p_C)`, physics.md §6.3 eq. (60).
    pub fn to_camera(&self, ball_w: &Vector3<f64>, camera_w: &Vector3<f64>) -> Vector3<f64> {
        self.r_wc.transpose() * (ball_w - camera_w)
    }

    /// World estimate `^W p̂_b = ^W p_C + ^W R_C ^C p̂_b` (physics.md §6.2, last bullet).
    pub fn to_world(&self, ball_c: &Vector3<f64>, camera_w: &Vector3<f64>) -> Vector3<f64> {
        camera_w + self.r_wc * ball_c
    }
}

/// One image measurement (physics.md §6.2). When the ball is behind or inside the lens plane
/// (Z ≤ ρ_b) u, v, d are 0 and `valid` is false; when it is only off the image, the values are
/// kept and `valid` is false.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// Column of the image centre (px).
    pub u: f64,
    /// Row of the image centre (px).
    pub v: f64,
    /// Apparent diameter (px).
    pub d: f64,
    /// Z > ρ_b and the circle (u, v, d/2) lies inside the image.
    pub valid: bool,
}

/// Noise-free projection of a ball at camera coordinates `(X, Y, Z)` (physics.md §6.2).
pub fn project(params: &CameraParams, ball_c: &Vector3<f64>) -> Measurement {
    let rho = params.ball_radius;
    let (x, y, z) = (ball_c.x, ball_c.y, ball_c.z);
    if z.is_nan() || z <= rho {
        return Measurement {
            u: 0.0,
            v: 0.0,
            d: 0.0,
            valid: false,
        };
    }
    let dist2 = ball_c.norm_squared();
    let m = Measurement {
        u: params.cx + params.focal * x / z,
        v: params.cy + params.focal * y / z,
        d: 2.0 * params.focal * rho / (dist2 - rho * rho).sqrt(),
        valid: true,
    };
    Measurement {
        valid: in_image(params, &m),
        ..m
    }
}

fn in_image(params: &CameraParams, m: &Measurement) -> bool {
    let r = 0.5 * m.d;
    m.d > 0.0
        && m.u - r >= 0.0
        && m.u + r <= params.width
        && m.v - r >= 0.0
        && m.v + r <= params.height
}

/// Exact inverse of [`project`]: `D̂ = ρ_b sqrt(1 + (2f/d)²)`, `m = ((u−c_x)/f, (v−c_y)/f, 1)`,
/// `^C p̂_b = D̂ m/|m|` (physics.md §6.2). Errors when d ≤ 0 or a value is not finite.
///
/// # Example
/// A ball 0.4 m straight below the lens is seen at the principal point with d ≈ 80 px:
/// ```
/// use models::camera::{CameraParams, project, reconstruct};
/// use nalgebra::Vector3;
/// let params = CameraParams::default();
/// let m = project(&params, &Vector3::new(0.0, 0.0, 0.4));
/// approx::assert_relative_eq!(m.d, 80.1, max_relative = 1e-3);
/// let back = reconstruct(&params, &m)?;
/// approx::assert_relative_eq!(back, Vector3::new(0.0, 0.0, 0.4), epsilon = 1e-12);
/// # Ok::<(), models::camera::CameraError>(())
/// ```
pub fn reconstruct(params: &CameraParams, m: &Measurement) -> Result<Vector3<f64>, CameraError> {
    if !(m.u.is_finite() && m.v.is_finite() && m.d.is_finite() && m.d > 0.0) {
        return Err(CameraError::BadMeasurement {
            u: m.u,
            v: m.v,
            d: m.d,
        });
    }
    let f = params.focal;
    let dist = params.ball_radius * (1.0 + (2.0 * f / m.d).powi(2)).sqrt();
    let ray = Vector3::new((m.u - params.cx) / f, (m.v - params.cy) / f, 1.0);
    Ok(ray * (dist / ray.norm()))
}

/// Deterministic PRNG: splitmix64 for uniforms, Box–Muller for normals (no dependency, no
/// global state: each camera owns one).
#[derive(Debug, Clone, PartialEq)]
pub struct NoiseRng {
    state: u64,
    spare: Option<f64>,
}

impl NoiseRng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self {
            state: seed,
            spare: None,
        }
    }

    /// Next 64 random bits (splitmix64).
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1] (never 0, so the logarithm of Box–Muller is finite).
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) + 1) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal N(0, 1) by Box–Muller (the second value is kept for the next call).
    pub fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let (u1, u2) = (self.uniform(), self.uniform());
        let r = (-2.0 * u1.ln()).sqrt();
        let (s, c) = (2.0 * std::f64::consts::PI * u2).sin_cos();
        self.spare = Some(r * s);
        r * c
    }

    /// The exact generator state: the splitmix64 counter and the Box–Muller value kept for the
    /// next [`NoiseRng::normal`] (physics.md §6.2 noise). 17 bytes of information.
    pub fn state(&self) -> NoiseRngState {
        NoiseRngState {
            counter: self.state,
            spare: self.spare,
        }
    }

    /// The generator in state `s`: it draws exactly what the one `s` was taken from draws next.
    pub fn from_state(s: NoiseRngState) -> Self {
        Self {
            state: s.counter,
            spare: s.spare,
        }
    }
}

/// Snapshot of a [`NoiseRng`] (see [`NoiseRng::state`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseRngState {
    /// splitmix64 counter (the seed before the first draw).
    pub counter: u64,
    /// Second Box–Muller normal not yet returned, if any.
    pub spare: Option<f64>,
}

/// A released frame: the measurement of frame `index`, captured at `t_capture`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Frame number k (0 for the first capture).
    pub index: u64,
    /// Capture time t_k (s).
    pub t_capture: f64,
    /// The (possibly noisy) measurement.
    pub measurement: Measurement,
}

/// Everything a [`Camera`] changes while it runs (physics.md §6.2): noise generator, the
/// frames waiting in the latency buffer (at most r, oldest first) and the number of captures.
/// Its size does not grow with the run length.
#[derive(Debug, Clone, PartialEq)]
pub struct CameraState {
    /// The noise generator.
    pub rng: NoiseRngState,
    /// Frames captured but not released yet, oldest first (at most r).
    pub queue: Vec<Frame>,
    /// Frames captured so far (the index of the next one).
    pub captured: u64,
}

/// The camera unit: capture, noise and the r-frame latency buffer (physics.md §6.2).
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    params: CameraParams,
    rng: NoiseRng,
    queue: VecDeque<Frame>,
    captured: u64,
}

impl Camera {
    /// A camera with validated parameters and an empty latency buffer.
    pub fn new(params: CameraParams) -> Result<Self, CameraError> {
        params.validate()?;
        Ok(Self {
            rng: NoiseRng::new(params.noise.seed),
            params,
            queue: VecDeque::with_capacity(params.latency + 1),
            captured: 0,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &CameraParams {
        &self.params
    }

    /// The noise generator (physics.md §6.2), e.g. to snapshot it with [`NoiseRng::state`].
    pub fn rng(&self) -> &NoiseRng {
        &self.rng
    }

    /// Replaces the noise generator, e.g. by [`NoiseRng::from_state`] of a saved state.
    pub fn set_rng(&mut self, rng: NoiseRng) {
        self.rng = rng;
    }

    /// Snapshot of the mutable state (physics.md §6.2): generator, latency buffer, counter.
    /// At most r frames, so its size is bounded for any run length.
    pub fn state(&self) -> CameraState {
        CameraState {
            rng: self.rng.state(),
            queue: self.queue.iter().copied().collect(),
            captured: self.captured,
        }
    }

    /// Puts back a snapshot taken by [`Camera::state`] of a camera with the same parameters:
    /// every later [`Camera::capture`] and [`Camera::measure`] gives bit-identical results.
    /// Errors (and leaves `self` unchanged) if the buffer holds more than r frames or its
    /// indices are not the consecutive frames just before `captured`.
    pub fn restore(&mut self, state: &CameraState) -> Result<(), CameraError> {
        let n = state.queue.len() as u64;
        if state.queue.len() > self.params.latency {
            return Err(CameraError::BadState {
                why: format!(
                    "{n} frames in the latency buffer, at most r = {}",
                    self.params.latency
                ),
            });
        }
        let first = state.captured.checked_sub(n);
        let consecutive =
            first.is_some_and(|first| (first..).zip(&state.queue).all(|(k, f)| f.index == k));
        if !consecutive {
            return Err(CameraError::BadState {
                why: format!(
                    "the buffered frames are not the {n} frames before frame {}",
                    state.captured
                ),
            });
        }
        self.rng = NoiseRng::from_state(state.rng);
        self.queue.clear();
        self.queue.extend(state.queue.iter().copied());
        self.captured = state.captured;
        Ok(())
    }

    /// Measurement of the ball at `ball_w` seen from the platform at `platform_w`, with noise if
    /// enabled; validity is judged on the noisy values (what image processing would see).
    pub fn measure(&mut self, ball_w: &Vector3<f64>, platform_w: &Vector3<f64>) -> Measurement {
        let p = &self.params;
        let m = project(p, &p.to_camera(ball_w, &p.camera_position(platform_w)));
        if !(p.noise.enabled && m.d > 0.0) {
            return m;
        }
        let noisy = Measurement {
            u: m.u + p.noise.sigma_uv * self.rng.normal(),
            v: m.v + p.noise.sigma_uv * self.rng.normal(),
            d: m.d + p.noise.sigma_d * self.rng.normal(),
            valid: m.valid,
        };
        Measurement {
            valid: m.valid && in_image(p, &noisy),
            ..noisy
        }
    }

    /// Captures frame k at `t` and returns the frame captured r frames earlier (None during the
    /// first r captures): the measurement of t_k is released at t_{k+r} with its capture time.
    pub fn capture(
        &mut self,
        t: f64,
        ball_w: &Vector3<f64>,
        platform_w: &Vector3<f64>,
    ) -> Result<Option<Frame>, CameraError> {
        for (what, v) in [("ball position", ball_w), ("platform position", platform_w)] {
            if let Some(&value) = v.iter().find(|x| !x.is_finite()) {
                return Err(CameraError::NonFinite { what, value, t });
            }
        }
        if !t.is_finite() {
            return Err(CameraError::NonFinite {
                what: "capture time",
                value: t,
                t,
            });
        }
        let measurement = self.measure(ball_w, platform_w);
        self.queue.push_back(Frame {
            index: self.captured,
            t_capture: t,
            measurement,
        });
        self.captured += 1;
        Ok(if self.queue.len() > self.params.latency {
            self.queue.pop_front()
        } else {
            None
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn t_v5_round_trip_exact() {
        let p = CameraParams::default();
        let platform = Vector3::new(0.05, -0.02, -0.75);
        let cam = p.camera_position(&platform);
        let mut worst = 0.0_f64;
        for (i, off) in [
            Vector3::new(0.0, 0.0, -0.4),
            Vector3::new(0.06, -0.04, -0.35),
            Vector3::new(-0.1, 0.08, -0.5),
        ]
        .iter()
        .enumerate()
        {
            let ball = cam + off;
            let c = p.to_camera(&ball, &cam);
            let m = project(&p, &c);
            assert!(m.valid, "case {i} must be in view");
            let back = p.to_world(&reconstruct(&p, &m).expect("valid"), &cam);
            worst = worst.max((back - ball).amax());
        }
        println!("T-V5: round-trip error {worst:.2e} m");
        assert!(worst < 1e-12);
        // Looking down: a ball straight below the lens is at the principal point, Z = D.
        let m = project(&p, &p.to_camera(&(cam - Vector3::new(0.0, 0.0, 0.4)), &cam));
        assert_relative_eq!(m.u, 320.0, epsilon = 1e-12);
        assert_relative_eq!(m.v, 240.0, epsilon = 1e-12);
        assert_relative_eq!(m.d, 80.1, max_relative = 1e-3);
    }

    #[test]
    fn t_v5_noise_statistics() {
        let p = CameraParams {
            noise: NoiseParams {
                enabled: true,
                ..NoiseParams::default()
            },
            ..CameraParams::default()
        };
        let mut cam = Camera::new(p).expect("valid");
        let platform = Vector3::new(0.0, 0.0, -0.75);
        let ball = p.camera_position(&platform) - Vector3::new(0.0, 0.0, 0.4);
        let n = 10_000;
        let mut ds = Vec::with_capacity(n);
        let mut d_px = 0.0;
        for _ in 0..n {
            let m = cam.measure(&ball, &platform);
            d_px = m.d;
            ds.push(reconstruct(&p, &m).expect("valid").norm());
        }
        let mean = ds.iter().sum::<f64>() / n as f64;
        let std = (ds.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        let expected = 0.4 * p.noise.sigma_d / 80.1;
        println!(
            "T-V5: std(D̂) = {:.4} mm, D σ_d / d = {:.4} mm (d ≈ {d_px:.1} px)",
            std * 1e3,
            expected * 1e3
        );
        assert!((std / expected - 1.0).abs() < 0.2);
        // Same seed, same numbers.
        let mut again = Camera::new(p).expect("valid");
        let m = again.measure(&ball, &platform);
        let first = reconstruct(&p, &m).expect("valid").norm();
        assert_eq!(first, ds[0]);
    }

    #[test]
    fn latency_buffer_releases_frame_k_at_k_plus_r() {
        let p = CameraParams::default();
        let mut cam = Camera::new(p).expect("valid");
        let platform = Vector3::new(0.0, 0.0, -0.7);
        let mut released = Vec::new();
        for k in 0..6u64 {
            let t = k as f64 / 120.0;
            let ball = Vector3::new(0.01 * k as f64, 0.0, -1.1);
            if let Some(f) = cam.capture(t, &ball, &platform).expect("finite") {
                released.push((k, f));
            }
        }
        assert_eq!(released.len(), 4);
        for (k, f) in released {
            assert_eq!(f.index + 2, k);
            assert_eq!(f.t_capture, f.index as f64 / 120.0);
            let ball_c = reconstruct(&p, &f.measurement).expect("valid");
            let ball_w = p.to_world(&ball_c, &p.camera_position(&platform));
            assert!((ball_w.x - 0.01 * f.index as f64).abs() < 1e-12);
        }
    }

    #[test]
    fn validity_and_bad_input() {
        let p = CameraParams::default();
        // Behind the lens and off the image.
        assert!(!project(&p, &Vector3::new(0.0, 0.0, -0.4)).valid);
        assert!(!project(&p, &Vector3::new(0.2, 0.0, 0.4)).valid);
        assert!(project(&p, &Vector3::new(0.05, 0.0, 0.4)).valid);
        assert!(
            reconstruct(
                &p,
                &Measurement {
                    u: 1.0,
                    v: 1.0,
                    d: 0.0,
                    valid: false
                }
            )
            .is_err()
        );
        let mut cam = Camera::new(p).expect("valid");
        let nan = Vector3::new(f64::NAN, 0.0, 0.0);
        assert!(matches!(
            cam.capture(0.0, &nan, &Vector3::zeros()),
            Err(CameraError::NonFinite { .. })
        ));
        let bad = CameraParams {
            r_wc: Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0)),
            ..p
        };
        assert!(Camera::new(bad).is_err());
    }

    #[test]
    fn state_snapshot_restores_exactly() {
        let p = CameraParams {
            noise: NoiseParams {
                enabled: true,
                ..NoiseParams::default()
            },
            latency: 3,
            ..CameraParams::default()
        };
        let platform = Vector3::new(0.01, 0.0, -0.75);
        let ball =
            |k: u64| p.camera_position(&platform) + Vector3::new(0.001 * k as f64, 0.0, -0.4);
        let run = |cam: &mut Camera, ks: std::ops::Range<u64>| -> Vec<Option<Frame>> {
            ks.map(|k| {
                cam.capture(k as f64 / 120.0, &ball(k), &platform)
                    .expect("finite")
            })
            .collect()
        };
        let mut cam = Camera::new(p).expect("valid");
        // 5 captures = 15 normals: the Box–Muller spare is pending in the snapshot.
        run(&mut cam, 0..5);
        let s = cam.state();
        assert!(s.rng.spare.is_some() && s.queue.len() == 3 && s.captured == 5);
        let first = run(&mut cam, 5..50);
        let mut fresh = Camera::new(p).expect("valid");
        fresh.restore(&s).expect("consistent");
        assert_eq!(run(&mut fresh, 5..50), first);
        assert_eq!(fresh, cam);
        // Inconsistent snapshots are refused and change nothing.
        let before = fresh.clone();
        let too_long = CameraState {
            queue: [s.queue.clone(), s.queue.clone()].concat(),
            ..s.clone()
        };
        assert!(matches!(
            fresh.restore(&too_long),
            Err(CameraError::BadState { .. })
        ));
        let gap = CameraState {
            captured: 9,
            ..s.clone()
        };
        assert!(fresh.restore(&gap).is_err());
        assert_eq!(fresh, before);
        // The generator alone.
        let mut rng = NoiseRng::new(11);
        rng.normal();
        let mut copy = NoiseRng::from_state(rng.state());
        assert_eq!(
            (0..7).map(|_| rng.normal().to_bits()).collect::<Vec<_>>(),
            (0..7).map(|_| copy.normal().to_bits()).collect::<Vec<_>>()
        );
    }
}
