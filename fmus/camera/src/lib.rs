//! camera: the eye-in-hand pinhole camera at 120 Hz with r frames of latency (physics.md §6.2).
//!
//! - Inputs: `P[1..3]` the platform position (m, from delta_robot), `p_ball[1..3]` (m).
//! - Outputs, all state (no direct feedthrough): the frame released at the communication point,
//!   `u`, `v`, `d` (px), `valid`, its capture time `t_capture` (s) and index `frame` (−1 and
//!   zeros before the first release, at t_0 … t_{r−1}).
//! - Periodic: `period` T (s, default 1/120; its own tick clock, any communication step (fmu-kit); e.g. 0.008 for
//!   a master on a 0.5 ms grid). `latency` r ≥ 1 frames, `^W R_C` = diag(1, −1, −1) (looking down).
//!
//! Update (the step from t_k): frame k is captured from the inputs at t_k,
//! `^C p_b = ^C R_W (p_ball − (P + offset))`, `u = c_x + f X/Z`, `v = c_y + f Y/Z`,
//! `d = 2 f ρ_b / sqrt(D² − ρ_b²)`, plus seeded Gaussian noise when `noise` is on
//! (`models::camera::Camera::measure`). Output at t_{k+1}: frame k + 1 − r, the frame that
//! `Camera::capture` releases at t_{k+1} in `models::closed_loop`. The capture time of frame k
//! is the communication point t_k the master passes to fmi2DoStep, so it is the master's clock
//! for any period.
//! Errors: f, width, height or ball_radius ≤ 0, a negative sigma, latency < 1, period ≤ 0.
//! FMU state (bounded, no history): the noise generator's exact state
//! (`models::camera::NoiseRng::state`, physics.md §6.2), the frame counter, the at most r − 1
//! frames waiting in the latency buffer and the released frame: 83 + 49 (r − 1) bytes of model
//! state (132 at r = 2) whatever the run length.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variability, Variable,
    export_fmi2,
};
use fmu_support::camera;
use models::camera::{
    Camera, CameraParams, Frame, Measurement, NoiseParams, NoiseRng, NoiseRngState,
};
use nalgebra::Vector3;
use std::collections::VecDeque;

// Value references 0..=8 are the intrinsics f … offset[3] (`fmu_support::camera`).
const LATENCY: u32 = 9;
const NOISE: u32 = 10;
const SIGMA_UV: u32 = 11;
const SIGMA_D: u32 = 12;
const SEED: u32 = 13;
const P: [u32; 3] = [14, 15, 16];
const P_BALL: [u32; 3] = [17, 18, 19];
const U: u32 = 20;
const V: u32 = 21;
const D: u32 = 22;
const VALID: u32 = 23;
const T_CAPTURE: u32 = 24;
const FRAME: u32 = 25;
const PERIOD: u32 = 26;

/// The camera: measurement model, latency buffer, the released frame.
#[derive(Clone, Debug)]
pub struct CameraFmu {
    camera: Camera,
    period: f64,
    latency: usize,
    queue: VecDeque<Frame>,
    released: Option<Frame>,
    captured: u64,
}

fn frame_to(w: &mut StateWriter, f: &Frame) {
    let m = &f.measurement;
    w.u64(f.index);
    w.f64s(&[f.t_capture, m.u, m.v, m.d]);
    w.bool(m.valid);
}

fn frame_from(r: &mut StateReader<'_>) -> Result<Frame, ModelError> {
    let (index, mut x) = (r.u64()?, [0.0; 4]);
    r.f64s_into(&mut x)?;
    let measurement = Measurement {
        u: x[1],
        v: x[2],
        d: x[3],
        valid: r.bool()?,
    };
    Ok(Frame {
        index,
        t_capture: x[0],
        measurement,
    })
}

impl Model for CameraFmu {
    const INFO: ModelInfo = ModelInfo::periodic(
        "camera",
        "Eye-in-hand pinhole camera at 120 Hz with r-frame latency and seeded pixel noise (physics.md §6.2).",
        1,
        120,
    )
    .stop_time(1.0)
    .period_parameter("period");

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = fmu_support::variables![&camera::variables(0), &[
        Variable::integer("latency", LATENCY).parameter().start_int(2).desc("Latency r in frames (>= 1): frame k is released at t_{k+r}"),
        Variable::boolean("noise", NOISE).parameter().start_bool(false).desc("Gaussian pixel noise on"),
        Variable::real("sigma_uv", SIGMA_UV).parameter().start(0.1).unit("px").desc("Noise standard deviation of u and v (>= 0)"),
        Variable::real("sigma_d", SIGMA_D).parameter().start(0.2).unit("px").desc("Noise standard deviation of d (>= 0)"),
        Variable::integer("seed", SEED).parameter().start_int(1).desc("Noise generator seed (same seed, same noise)"),
        Variable::real("period", PERIOD).parameter().start(1.0 / 120.0).unit("s").desc("Frame period T (> 0); it samples on this clock whatever the communication step"),
        Variable::real("P[1]", P[0]).input().start(0.0).unit("m").desc("Platform position x"),
        Variable::real("P[2]", P[1]).input().start(0.0).unit("m").desc("Platform position y"),
        Variable::real("P[3]", P[2]).input().start(-0.75).unit("m").desc("Platform position z"),
        Variable::real("p_ball[1]", P_BALL[0]).input().start(0.0).unit("m").desc("Ball position x"),
        Variable::real("p_ball[2]", P_BALL[1]).input().start(0.0).unit("m").desc("Ball position y"),
        Variable::real("p_ball[3]", P_BALL[2]).input().start(-1.15).unit("m").desc("Ball position z"),
        Variable::real("u", U).output().no_feedthrough().variability(Variability::Discrete).unit("px").desc("Column of the ball centre in the released frame"),
        Variable::real("v", V).output().no_feedthrough().variability(Variability::Discrete).unit("px").desc("Row of the ball centre"),
        Variable::real("d", D).output().no_feedthrough().variability(Variability::Discrete).unit("px").desc("Apparent ball diameter"),
        Variable::boolean("valid", VALID).output().no_feedthrough().desc("Ball in front of the lens and inside the image"),
        Variable::real("t_capture", T_CAPTURE).output().no_feedthrough().variability(Variability::Discrete).unit("s").desc("Capture time of the released frame"),
        Variable::integer("frame", FRAME).output().no_feedthrough().desc("Index of the released frame (-1 before the first)"),
    ]];

    fn new(v: &Values) -> Result<Self, ModelError> {
        let period = fmu_support::period(v, PERIOD)?;
        let r = v.integer(LATENCY);
        let latency = usize::try_from(r)
            .ok()
            .filter(|&r| r >= 1)
            .ok_or_else(|| fmu_support::invalid("latency", r, ">= 1 frame"))?;
        let params = CameraParams {
            latency,
            noise: NoiseParams {
                enabled: v.boolean(NOISE),
                sigma_uv: v.real(SIGMA_UV),
                sigma_d: v.real(SIGMA_D),
                seed: v.integer(SEED) as u64,
            },
            ..camera::params(v, 0)
        };
        let camera = Camera::new(params).map_err(camera::error)?;
        let queue = VecDeque::with_capacity(latency);
        Ok(CameraFmu {
            camera,
            period,
            latency,
            queue,
            released: None,
            captured: 0,
        })
    }

    fn step(&mut self, v: &Values, t: f64, _: f64) -> Result<(), ModelError> {
        let (platform, ball) = (Vector3::from(v.reals(P)), Vector3::from(v.reals(P_BALL)));
        let measurement = self.camera.measure(&ball, &platform);
        self.queue.push_back(Frame {
            index: self.captured,
            t_capture: t,
            measurement,
        });
        self.captured += 1;
        if self.queue.len() >= self.latency {
            self.released = self.queue.pop_front();
        }
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let (f, m) = (self.released, self.released.map(|f| f.measurement));
        let x = match vr {
            U => m.map(|m| m.u),
            V => m.map(|m| m.v),
            D => m.map(|m| m.d),
            T_CAPTURE => f.map(|f| f.t_capture),
            _ => return None,
        };
        Some(x.unwrap_or(0.0))
    }

    fn get_integer(&self, vr: u32) -> Option<i32> {
        let index = self
            .released
            .map_or(-1, |f| i32::try_from(f.index).unwrap_or(i32::MAX));
        (vr == FRAME).then_some(index)
    }

    fn get_boolean(&self, vr: u32) -> Option<bool> {
        (vr == VALID).then_some(self.released.is_some_and(|f| f.measurement.valid))
    }

    fn period(&self) -> Option<f64> {
        Some(self.period)
    }

    fn save_state(&self, w: &mut StateWriter) {
        let rng = self.camera.rng().state();
        w.u64(rng.counter);
        w.bool(rng.spare.is_some());
        w.f64(rng.spare.unwrap_or(0.0));
        w.u64(self.captured);
        w.u64(self.queue.len() as u64);
        self.queue.iter().for_each(|f| frame_to(w, f));
        w.bool(self.released.is_some());
        self.released.iter().for_each(|f| frame_to(w, f));
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        let counter = r.u64()?;
        let (has_spare, spare) = (r.bool()?, r.f64()?);
        let rng = NoiseRngState {
            counter,
            spare: has_spare.then_some(spare),
        };
        let captured = r.u64()?;
        let n = r.u64()?;
        // The buffer holds at most r − 1 frames between steps (frame k + 1 − r is released).
        if n >= self.latency as u64 {
            return Err(ModelError::new(format!(
                "serialized FMU state: {n} frames in the latency buffer, at most latency - 1 = {}",
                self.latency - 1
            )));
        }
        let queue = (0..n).map(|_| frame_from(r)).collect::<Result<_, _>>()?;
        let released = if r.bool()? {
            Some(frame_from(r)?)
        } else {
            None
        };
        self.camera.set_rng(NoiseRng::from_state(rng));
        (self.captured, self.queue, self.released) = (captured, queue, released);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_values_are_the_models_defaults() {
        let m =
            CameraFmu::new(&Values::from_starts(CameraFmu::VARIABLES)).expect("defaults are valid");
        let d = CameraParams::default();
        // The seed is 1 by contract (models' default 0x5EED); noise is off either way.
        let noise = NoiseParams {
            seed: d.noise.seed,
            ..m.camera.params().noise
        };
        assert_eq!(
            CameraParams {
                noise,
                ..*m.camera.params()
            },
            d
        );
    }
}

export_fmi2!(CameraFmu);
