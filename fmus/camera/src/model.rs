//! camera: the eye-in-hand pinhole camera at 120 Hz with r frames of latency (physics.md §6.2).
//!
//! - Inputs: `P[1..3]` the platform position (m, from delta_robot), `p_ball[1..3]` (m).
//! - Outputs, all state (no direct feedthrough): the frame released at the communication point,
//!   `u`, `v`, `d` (px), `valid`, its capture time `t_capture` (s) and index `frame` (−1 and
//!   zeros before the first release, at t_0 … t_{r−1}).
//! - Periodic: `period` T (s, default 1/120; its own tick clock, any communication step (fmu-kit); e.g. 0.008 for
//!   a master on a 0.5 ms grid). `latency` r ≥ 1 frames. `R_WC` = ^W R_C, the mounting (row-major):
//!   diag(1, −1, −1) looking down (§6.2, the default), [[0,0,1],[−1,0,0],[0,−1,0]] along +x_W (§9.1).
//!
//! Update (the step from t_k): frame k is captured from the inputs at t_k,
//! `^C p_b = ^C R_W (p_ball − (P + offset))`, `u = c_x + f X/Z`, `v = c_y + f Y/Z`,
//! `d = 2 f ρ_b / sqrt(D² − ρ_b²)`, plus seeded Gaussian noise when `noise` is on
//! (`models::camera::Camera::measure`). Output at t_{k+1}: frame k + 1 − r, the frame that
//! `Camera::capture` releases at t_{k+1} in `models::closed_loop`. The capture time of frame k
//! is the communication point t_k the master passes to fmi2DoStep, so it is the master's clock
//! for any period.
//! Errors: f, width, height or ball_radius ≤ 0, a negative sigma, latency < 1, period ≤ 0, an
//! R_WC that is not a rotation.
//! FMU state (bounded, no history): the noise generator's exact state
//! (`models::camera::NoiseRng::state`, physics.md §6.2), the frame counter, the at most r − 1
//! frames waiting in the latency buffer and the released frame: 75 + 41 (r − 1) bytes of model
//! state (116 at r = 2) whatever the run length.

use fmu_kit::{Model, ModelError, ModelInfo, Value, Values, Variable, read};
use fmu_support::camera;
use models::camera::{
    Camera, CameraParams, Frame, Measurement, NoiseParams, NoiseRng, NoiseRngState,
};
use std::collections::VecDeque;

// Value references 0..=8 are the intrinsics f … offset[3] (`fmu_support::camera`).
fmu_kit::table! { TABLE {
    LATENCY = integer("latency", 9).parameter().start_int(2).desc("Latency r in frames (>= 1): frame k is released at t_{k+r}");
    NOISE = boolean("noise", 10).parameter().start_bool(false).desc("Gaussian pixel noise on");
    SIGMA_UV = real("sigma_uv", 11).parameter().start(0.1).unit("px").desc("Noise standard deviation of u and v (>= 0)");
    SIGMA_D = real("sigma_d", 12).parameter().start(0.2).unit("px").desc("Noise standard deviation of d (>= 0)");
    SEED = integer("seed", 13).parameter().start_int(1).desc("Noise generator seed (same seed, same noise)");
    PERIOD = real("period", 26).parameter().start(1.0 / 120.0).unit("s")
        .desc("Frame period T (> 0); it samples on this clock whatever the communication step");
    P = real("P", 14).vector(3).input().starts(&[0.0, 0.0, -0.75]).unit("m").desc("Platform position {x}");
    P_BALL = real("p_ball", 17).vector(3).input().starts(&[0.0, 0.0, -1.15]).unit("m").desc("Ball position {x}");
    U = real("u", 20).sampled().no_feedthrough().unit("px").desc("Column of the ball centre in the released frame");
    V = real("v", 21).sampled().no_feedthrough().unit("px").desc("Row of the ball centre");
    D = real("d", 22).sampled().no_feedthrough().unit("px").desc("Apparent ball diameter");
    VALID = boolean("valid", 23).output().no_feedthrough().desc("Ball in front of the lens and inside the image");
    T_CAPTURE = real("t_capture", 24).sampled().no_feedthrough().unit("s").desc("Capture time of the released frame");
    FRAME = integer("frame", 25).output().no_feedthrough().desc("Index of the released frame (-1 before the first)");
    R_WC = real("R_WC", 27).matrix(3, 3).parameter().starts(&[1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0]).unit("1")
        .desc("Mounting ^W R_C (a rotation): diag(1, -1, -1) looks down (physics.md §6.2), [[0,0,1],[-1,0,0],[0,-1,0]] along +x_W (§9.1)");
}}

/// The camera: measurement model, latency buffer, the released frame.
#[derive(Clone, Debug)]
pub struct CameraFmu {
    camera: Camera,
    latency: usize,
    queue: VecDeque<Frame>,
    released: Option<Frame>,
    captured: u64,
}

fmu_kit::persist_fields! {
    /// A frame in the FMU state: index, t_capture, then its measurement (u, v, d, valid).
    pub SavedFrame(Frame) { index, t_capture, measurement: SavedMeasurement }
}
fmu_kit::persist_fields!(pub SavedMeasurement(Measurement) { u, v, d, valid });

impl Model for CameraFmu {
    const INFO: ModelInfo = ModelInfo::periodic(
        "camera",
        "Eye-in-hand pinhole camera at 120 Hz with r-frame latency and seeded pixel noise (physics.md §6.2).",
        1,
        120,
    )
    .stop_time(1.0)
    .period_parameter("period");

    const VARIABLES: &'static [Variable] = fmu_kit::variables![&camera::variables(0), TABLE];

    /// The noise generator (counter, spare normal: a flag and a value, so the size is fixed),
    /// the frame counter, the latency buffer and
    /// the released frame.
    type State = (u64, bool, f64, u64, Vec<SavedFrame>, Option<SavedFrame>);

    fn new(v: &Values) -> Result<Self, ModelError> {
        fmu_support::period(v, PERIOD)?;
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
            r_wc: v.matrix3(R_WC),
            ..camera::params(v, 0)
        };
        let camera = Camera::new(params).map_err(camera::error)?;
        let queue = VecDeque::with_capacity(latency);
        Ok(CameraFmu {
            camera,
            latency,
            queue,
            released: None,
            captured: 0,
        })
    }

    fn step(&mut self, v: &Values, t: f64, _: f64) -> Result<(), ModelError> {
        let (platform, ball) = (v.vector(P), v.vector(P_BALL));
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

    fn get(&self, vr: u32) -> Option<Value> {
        let (f, m) = (self.released, self.released.map(|f| f.measurement));
        let index = |f: Frame| i32::try_from(f.index).unwrap_or(i32::MAX);
        read!(vr;
            U => m.map_or(0.0, |m| m.u),
            V => m.map_or(0.0, |m| m.v),
            D => m.map_or(0.0, |m| m.d),
            VALID => m.is_some_and(|m| m.valid),
            T_CAPTURE => f.map_or(0.0, |f| f.t_capture),
            FRAME => f.map_or(-1, index),
        )
    }

    fn state(&self) -> Self::State {
        let rng = self.camera.rng().state();
        let queue = self.queue.iter().copied().map(SavedFrame).collect();
        let released = self.released.map(SavedFrame);
        let spare = (rng.spare.is_some(), rng.spare.unwrap_or(0.0));
        (
            rng.counter,
            spare.0,
            spare.1,
            self.captured,
            queue,
            released,
        )
    }

    fn restore(
        &mut self,
        (counter, has_spare, spare, captured, queue, released): Self::State,
    ) -> Result<(), ModelError> {
        // The buffer holds at most r − 1 frames between steps (frame k + 1 − r is released).
        if queue.len() >= self.latency {
            return Err(ModelError::new(format!(
                "serialized FMU state: {} frames in the latency buffer, at most latency - 1 = {}",
                queue.len(),
                self.latency - 1
            )));
        }
        let spare = has_spare.then_some(spare);
        let rng = NoiseRngState { counter, spare };
        self.camera.set_rng(NoiseRng::from_state(rng));
        self.captured = captured;
        self.queue = queue.into_iter().map(|f| f.0).collect();
        self.released = released.map(|f| f.0);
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
