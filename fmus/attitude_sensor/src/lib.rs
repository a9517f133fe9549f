//! attitude_sensor: samples the attitude R and angular velocity ω of a body, with optional
//! seeded Gaussian noise.
//!
//! - Inputs: `R[i,j]` (rotation, row-major), `omega[1..3]` (rad/s).
//! - Outputs (direct feedthrough, sampled at the communication point t):
//!   `R_m[i,j]` depends on `R[i,j]`, `omega_m[k]` on `omega[k]`.
//! - Periodic: `period` (s, default 1 ms), its own tick clock; any communication step (fmu-kit).
//!
//! Output at sample k, t_k = t0 + k·period (physics.md §4.7, measured R):
//! R_m = R exp(n_k^), ω_m = ω + m_k, with n_k ~ N(0, sigma_R² 1), m_k ~ N(0, sigma_omega² 1)
//! when `noise` is on (n_k = m_k = 0 otherwise). The noise of sample k is the block of six
//! normals drawn from `models::camera::NoiseRng` seeded with `seed + 6k·γ` (γ the splitmix64
//! increment): deterministic for a given seed, the same however often the outputs are read,
//! and restored by FMU state get/set. R_m stays orthogonal, as the observers require.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variable, export_fmi2,
};
use models::camera::NoiseRng;
use models::rigid_body::check_rotation;
use models::so3::exp;
use nalgebra::{Matrix3, Vector3};

const PERIOD: u32 = 0;
const NOISE: u32 = 1;
const SIGMA_R: u32 = 2;
const SIGMA_OMEGA: u32 = 3;
const SEED: u32 = 4;
/// `R[i,j]` has vr `R_FIRST + 3(i−1) + (j−1)`; `R_m[i,j]` likewise from `R_M_FIRST`.
const R_FIRST: u32 = 10;
const OMEGA: [u32; 3] = [19, 20, 21];
const R_M_FIRST: u32 = 30;
const OMEGA_M_FIRST: u32 = 39;
/// splitmix64's increment: sample k starts 6k draws into the stream of `seed`.
const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

const fn r_in(name: &'static str, vr: u32) -> Variable {
    Variable::real(name, vr)
        .input()
        .start(if (vr - R_FIRST).is_multiple_of(4) {
            1.0
        } else {
            0.0
        })
        .unit("1")
        .desc("True attitude R")
}
/// Every entry of R_m depends on all of R: the noise R exp(n^) mixes the entries, and the
/// input is checked to be a rotation as a whole, so the master must set all nine first.
const R_ALL: &[&str] = &[
    "R[1,1]", "R[1,2]", "R[1,3]", "R[2,1]", "R[2,2]", "R[2,3]", "R[3,1]", "R[3,2]", "R[3,3]",
];
const fn r_out(name: &'static str, vr: u32) -> Variable {
    Variable::real(name, vr)
        .output()
        .depends_on(R_ALL)
        .variability(fmu_kit::Variability::Discrete)
        .unit("1")
        .desc("Measured attitude R_m = R exp(n^)")
}

/// The sensor: noise settings and the noise of the current sample.
#[derive(Clone, Debug)]
pub struct AttitudeSensor {
    period: f64,
    sigma: Option<(f64, f64, u64)>,
    sample: u64,
    noise_r: Vector3<f64>,
    noise_omega: Vector3<f64>,
    r_m: Matrix3<f64>,
    omega_m: Vector3<f64>,
}

impl AttitudeSensor {
    /// Draws the noise of sample `self.sample`.
    fn draw(&mut self) {
        if let Some((sigma_r, sigma_omega, seed)) = self.sigma {
            let mut rng =
                NoiseRng::new(seed.wrapping_add(self.sample.wrapping_mul(6).wrapping_mul(GAMMA)));
            self.noise_r = Vector3::from_fn(|_, _| sigma_r * rng.normal());
            self.noise_omega = Vector3::from_fn(|_, _| sigma_omega * rng.normal());
        }
    }
}

impl Model for AttitudeSensor {
    const INFO: ModelInfo = ModelInfo::periodic(
        "attitude_sensor",
        "Sampled attitude and angular-velocity sensor with seeded noise (physics.md 4.7).",
        1,
        1000,
    )
    .period_parameter("period");

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = &[
        Variable::real("period", PERIOD).parameter().start(1e-3).unit("s").desc("Sampling period (> 0); it samples on this clock whatever the communication step"),
        Variable::boolean("noise", NOISE).parameter().start_bool(false).desc("Add seeded Gaussian noise"),
        Variable::real("sigma_R", SIGMA_R).parameter().start(1e-3).unit("rad").desc("Attitude noise: R_m = R exp(n^), n ~ N(0, sigma_R^2 1)"),
        Variable::real("sigma_omega", SIGMA_OMEGA).parameter().start(1e-3).unit("rad/s").desc("Angular-velocity noise standard deviation"),
        Variable::integer("seed", SEED).parameter().start_int(1).desc("Noise seed (same seed, same noise)"),
        r_in("R[1,1]", R_FIRST), r_in("R[1,2]", R_FIRST + 1), r_in("R[1,3]", R_FIRST + 2),
        r_in("R[2,1]", R_FIRST + 3), r_in("R[2,2]", R_FIRST + 4), r_in("R[2,3]", R_FIRST + 5),
        r_in("R[3,1]", R_FIRST + 6), r_in("R[3,2]", R_FIRST + 7), r_in("R[3,3]", R_FIRST + 8),
        Variable::real("omega[1]", OMEGA[0]).input().start(0.0).unit("rad/s").desc("True body angular velocity"),
        Variable::real("omega[2]", OMEGA[1]).input().start(0.0).unit("rad/s").desc("True body angular velocity"),
        Variable::real("omega[3]", OMEGA[2]).input().start(0.0).unit("rad/s").desc("True body angular velocity"),
        r_out("R_m[1,1]", R_M_FIRST), r_out("R_m[1,2]", R_M_FIRST + 1), r_out("R_m[1,3]", R_M_FIRST + 2),
        r_out("R_m[2,1]", R_M_FIRST + 3), r_out("R_m[2,2]", R_M_FIRST + 4), r_out("R_m[2,3]", R_M_FIRST + 5),
        r_out("R_m[3,1]", R_M_FIRST + 6), r_out("R_m[3,2]", R_M_FIRST + 7), r_out("R_m[3,3]", R_M_FIRST + 8),
        Variable::real("omega_m[1]", OMEGA_M_FIRST).output().depends_on(&["omega[1]"]).variability(fmu_kit::Variability::Discrete).unit("rad/s").desc("Measured angular velocity"),
        Variable::real("omega_m[2]", OMEGA_M_FIRST + 1).output().depends_on(&["omega[2]"]).variability(fmu_kit::Variability::Discrete).unit("rad/s").desc("Measured angular velocity"),
        Variable::real("omega_m[3]", OMEGA_M_FIRST + 2).output().depends_on(&["omega[3]"]).variability(fmu_kit::Variability::Discrete).unit("rad/s").desc("Measured angular velocity"),
    ];

    fn new(p: &Values) -> Result<Self, ModelError> {
        let period = p.real(PERIOD);
        if period <= 0.0 {
            return Err(format!("period must be > 0, but was {period} s").into());
        }
        let (sigma_r, sigma_omega) = (p.real(SIGMA_R), p.real(SIGMA_OMEGA));
        if sigma_r < 0.0 || sigma_omega < 0.0 {
            return Err(format!(
                "sigma_R and sigma_omega must be >= 0, but were {sigma_r} and {sigma_omega}"
            )
            .into());
        }
        let seed = i64::from(p.integer(SEED)) as u64;
        let sigma = p.boolean(NOISE).then_some((sigma_r, sigma_omega, seed));
        let mut s = AttitudeSensor {
            period,
            sigma,
            sample: 0,
            noise_r: Vector3::zeros(),
            noise_omega: Vector3::zeros(),
            r_m: Matrix3::identity(),
            omega_m: Vector3::zeros(),
        };
        s.draw();
        Ok(s)
    }

    fn step(&mut self, _: &Values, _: f64, _: f64) -> Result<(), ModelError> {
        self.sample += 1;
        self.draw();
        Ok(())
    }

    fn outputs(&mut self, p: &Values) -> Result<(), ModelError> {
        let r = Matrix3::from_fn(|i, j| p.real(R_FIRST + 3 * i as u32 + j as u32));
        check_rotation("input R", &r).map_err(|e| e.to_string())?;
        self.r_m = if self.sigma.is_some() {
            r * exp(&self.noise_r)
        } else {
            r
        };
        self.omega_m = Vector3::from(p.reals(OMEGA)) + self.noise_omega;
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let k = vr.checked_sub(R_M_FIRST)? as usize;
        match k {
            0..9 => Some(self.r_m[(k / 3, k % 3)]),
            9..12 => Some(self.omega_m[k - 9]),
            _ => None,
        }
    }

    fn period(&self) -> Option<f64> {
        Some(self.period)
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.u64(self.sample);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        self.sample = r.u64()?;
        self.draw();
        Ok(())
    }
}

export_fmi2!(AttitudeSensor);
