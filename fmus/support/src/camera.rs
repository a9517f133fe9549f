//! The camera intrinsics and mounting (physics.md §6.2) as a variable block, its conversion
//! into [`CameraParams`], and camera errors named as the variables.

use crate::{invalid, param, variable_name};
use fmu_kit::{ModelError, Values, Variable};
use models::camera::{CameraError, CameraParams};
use nalgebra::Vector3;

/// `models` field → variable name.
pub(crate) const NAMES: &[(&str, &str)] = &[
    ("focal", "f"),
    ("cx", "c_x"),
    ("cy", "c_y"),
    ("p_ec", "offset"),
    ("r_wc", "R_WC"),
];

/// f, c_x, c_y, width, height, ball_radius, offset[1..3] at `base..base + 9`, with the
/// defaults of [`CameraParams::default`].
#[rustfmt::skip]
pub const fn variables(base: u32) -> [Variable; 7] {
    [
        param("f", base, 800.0, "px").desc("Focal length (> 0)"),
        param("c_x", base + 1, 320.0, "px").desc("Principal point, column"),
        param("c_y", base + 2, 240.0, "px").desc("Principal point, row"),
        param("width", base + 3, 640.0, "px").desc("Image width (> 0)"),
        param("height", base + 4, 480.0, "px").desc("Image height (> 0)"),
        param("ball_radius", base + 5, 0.020, "m").desc("Ball radius rho_b (> 0)"),
        param("offset", base + 6, 0.0, "m").vector(3).starts(&[0.0, 0.0, -0.05])
            .desc("Lens centre from P, ^E p_C {x}"),
    ]
}

/// The camera of the block at `base` ([`variables`]); latency, noise and ^W R_C are the
/// defaults (set them with `CameraParams { latency, ..params(v, base) }`).
pub fn params(v: &Values, base: u32) -> CameraParams {
    let [focal, cx, cy, width, height, ball_radius] =
        v.reals(std::array::from_fn(|k| base + k as u32));
    CameraParams {
        p_ec: Vector3::from(v.reals(variables(base)[6])),
        focal,
        cx,
        cy,
        width,
        height,
        ball_radius,
        ..CameraParams::default()
    }
}

/// A rejected camera parameter named as in the variable table; any other error as is.
pub fn error(e: CameraError) -> ModelError {
    match e {
        CameraError::BadParameter { name, value, why } => invalid(variable_name(name), value, why),
        other => ModelError::new(other.to_string()),
    }
}
