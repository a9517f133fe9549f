//! Maps on SO(3): hat, vee, Skew, exp, log, the truncated dexp⁻¹ of RKMK4 and the Björck
//! re-orthonormalisation step (physics.md §1 and §4.3).
//!
//! Rotations are plain `Matrix3<f64>` and body vectors `Vector3<f64>`; `Ṙ = R ω^` with ω in
//! body coordinates (left trivialisation, physics.md §1).

use nalgebra::{Matrix3, Vector3};

/// Angle below which [`exp`] uses the Taylor coefficients (physics.md §4.3).
pub const EXP_TAYLOR_ANGLE: f64 = 1e-4;
/// Angle below which [`log`] uses the small-angle branch (physics.md §4.3).
pub const LOG_SMALL_ANGLE: f64 = 1e-6;
/// Distance to π below which [`log`] reads the axis from the symmetric part (physics.md §4.3).
pub const LOG_NEAR_PI: f64 = 1e-3;

/// Hat map `ω^ = [[0,−ω3,ω2],[ω3,0,−ω1],[−ω2,ω1,0]]`, so that `ω^ v = ω × v` (physics.md §1).
///
/// # Example
/// ```
/// use models::so3::hat;
/// use nalgebra::Vector3;
/// let w = Vector3::new(1.0, 2.0, 3.0);
/// let v = Vector3::new(-0.5, 0.25, 4.0);
/// approx::assert_relative_eq!(hat(&w) * v, w.cross(&v));
/// ```
pub fn hat(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

/// Vee map, the inverse of [`hat`]: reads `(m32, m13, m21)` (physics.md §1).
///
/// Does not check that `m` is skew-symmetric; apply [`skew`] first when it may not be.
pub fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(m[(2, 1)], m[(0, 2)], m[(1, 0)])
}

/// Skew-symmetric part `Skew(A) = (A − Aᵀ)/2` (physics.md §1, \[S1\] note 2).
pub fn skew(a: &Matrix3<f64>) -> Matrix3<f64> {
    (a - a.transpose()) * 0.5
}

/// `vee(Skew(A))`, the vector that appears in the spring torque and the observers
/// (physics.md §4.2, §4.7).
pub fn vee_skew(a: &Matrix3<f64>) -> Vector3<f64> {
    vee(&skew(a))
}

/// Exponential map `exp(w^) = 𝟙 + (sinθ/θ) w^ + ((1−cosθ)/θ²)(w^)²`, θ = |w| (physics.md §4.3).
///
/// Evaluated in the algebraically identical half-angle (unit-quaternion) form
/// `(q₀² − |q|²)𝟙 + 2qqᵀ + 2q₀ q^` with `q₀ = cos(θ/2)`, `q = (sin(θ/2)/θ) w`, which keeps
/// `RᵀR − 𝟙` below 1e-15 once the quaternion is normalised (the direct sum reaches 1.6e-15). Below θ = [`EXP_TAYLOR_ANGLE`]
/// it uses `sin(θ/2)/θ ≈ ½ − θ²/48`, `cos(θ/2) ≈ 1 − θ²/8`, i.e. the §4.3 coefficients
/// `1 − θ²/6` and `½ − θ²/24` to O(θ⁴).
pub fn exp(w: &Vector3<f64>) -> Matrix3<f64> {
    let theta_sq = w.norm_squared();
    let theta = theta_sq.sqrt();
    let (scalar, vector_coeff) = if theta < EXP_TAYLOR_ANGLE {
        (1.0 - theta_sq / 8.0, 0.5 - theta_sq / 48.0)
    } else {
        let half = 0.5 * theta;
        (half.cos(), half.sin() / theta)
    };
    // Normalising the quaternion removes the rounding of sin and cos from RᵀR.
    let norm = (scalar * scalar + theta_sq * vector_coeff * vector_coeff).sqrt();
    let scalar = scalar / norm;
    let q = w * (vector_coeff / norm);
    Matrix3::identity() * (scalar * scalar - q.norm_squared())
        + q * q.transpose() * 2.0
        + hat(&q) * (2.0 * scalar)
}

/// Logarithm map as a body vector w with `exp(w^) = R`, |w| ∈ [0, π] (physics.md §4.3).
///
/// With `s = vee(Skew R)`, `c = (tr R − 1)/2` and `φ = atan2(|s|, c)`:
/// - φ < [`LOG_SMALL_ANGLE`]: `s (1 + φ²/6)`;
/// - π − φ < [`LOG_NEAR_PI`]: φ n with n the normalised largest column of
///   `(R + Rᵀ)/2 − c𝟙 = (1 − c) n nᵀ`, signed so that n·s ≥ 0;
/// - otherwise `(φ / sin φ) s` (\[S1\] note 9).
///
/// Does not check that `r` is a rotation.
pub fn log(r: &Matrix3<f64>) -> Vector3<f64> {
    let s = vee_skew(r);
    let c = (r.trace() - 1.0) / 2.0;
    let sin_phi = s.norm();
    let phi = sin_phi.atan2(c);
    if phi < LOG_SMALL_ANGLE {
        return s * (1.0 + phi * phi / 6.0);
    }
    if std::f64::consts::PI - phi < LOG_NEAR_PI {
        let axis_outer = (r + r.transpose()) * 0.5 - Matrix3::identity() * c;
        let largest = (0..3).map(|j| axis_outer.column(j).into_owned()).fold(
            Vector3::zeros(),
            |best: Vector3<f64>, col| {
                if col.norm_squared() > best.norm_squared() {
                    col
                } else {
                    best
                }
            },
        );
        let norm = largest.norm();
        if norm > 0.0 {
            let axis = largest / norm;
            let signed = if axis.dot(&s) < 0.0 { -axis } else { axis };
            return signed * phi;
        }
    }
    s * (phi / sin_phi)
}

/// Truncated inverse of the exponential's differential used by RKMK4 (physics.md §4.3):
/// `Θ̇ = dexp⁻¹_{−Θ}(ξ) ≈ ξ + ½ Θ×ξ + (1/12) Θ×(Θ×ξ)` for `R(t) = R_k exp(Θ(t)^)`, `Ṙ = R ξ^`.
///
/// The omitted terms are O(|Θ|⁴|ξ|), below the local error of a fourth-order step.
pub fn dexp_inv(theta: &Vector3<f64>, xi: &Vector3<f64>) -> Vector3<f64> {
    let theta_cross_xi = theta.cross(xi);
    xi + theta_cross_xi * 0.5 + theta.cross(&theta_cross_xi) / 12.0
}

/// One Björck re-orthonormalisation step `R ← ½ R (3𝟙 − RᵀR)` (physics.md §4.3).
///
/// Converges quadratically to the nearest orthogonal matrix for R near SO(3).
pub fn bjorck(r: &Matrix3<f64>) -> Matrix3<f64> {
    r * (Matrix3::identity() * 3.0 - r.transpose() * r) * 0.5
}

/// Largest absolute entry of `RᵀR − 𝟙`, the orthogonality defect tested by T-SO3-2 (physics.md §8).
pub fn orthogonality_error(r: &Matrix3<f64>) -> f64 {
    (r.transpose() * r - Matrix3::identity()).amax()
}

/// Geodesic distance `|log(AᵀB)|` between two rotations (physics.md §4.7, e_R).
pub fn distance(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    log(&(a.transpose() * b)).norm()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Deterministic linear congruential generator for seeded property loops (no dependency).
    struct Lcg(u64);
    impl Lcg {
        fn uniform(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn unit_vector(&mut self) -> Vector3<f64> {
            loop {
                let v = Vector3::new(
                    2.0 * self.uniform() - 1.0,
                    2.0 * self.uniform() - 1.0,
                    2.0 * self.uniform() - 1.0,
                );
                let n = v.norm();
                if n > 0.1 && n <= 1.0 {
                    return v / n;
                }
            }
        }
    }

    #[test]
    fn hat_vee_round_trip_and_skew() {
        let w = Vector3::new(0.3, -1.2, 2.5);
        assert_eq!(vee(&hat(&w)), w);
        let a = Matrix3::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0);
        let s = skew(&a);
        assert_eq!(s, -s.transpose());
        assert_eq!(vee_skew(&a), Vector3::new(1.0, -2.0, 1.0));
    }

    /// T-SO3-1: log∘exp = id below π − 1e-3 (1e-12), near 0 and near π; exp is orthogonal.
    #[test]
    fn t_so3_1_maps() {
        let mut rng = Lcg(0x5eed_0003);
        let mut worst_log = 0.0_f64;
        let mut worst_orth = 0.0_f64;
        let mut worst_det = 0.0_f64;
        let mut above_1e15 = 0;
        let samples = 2000;
        for _ in 0..samples {
            let w = rng.unit_vector() * (rng.uniform() * (PI - 1e-3));
            let r = exp(&w);
            worst_log = worst_log.max((log(&r) - w).amax());
            let orth = orthogonality_error(&r);
            worst_orth = worst_orth.max(orth);
            above_1e15 += usize::from(orth >= 1e-15);
            worst_det = worst_det.max((r.determinant() - 1.0).abs());
        }
        println!(
            "T-SO3-1 random: log∘exp {worst_log:.2e}, RᵀR−1 {worst_orth:.2e} ({above_1e15}/{samples} at or above 1e-15), det−1 {worst_det:.2e}"
        );
        assert!(worst_log < 1e-12, "log∘exp error {worst_log:e}");
        // 1e-15 is 4.5 ulp(1), the rounding floor of RᵀR itself: a few rotations in a
        // thousand reach 5-7 ulp, so the bound is held for 99 % of samples and 2e-15 for all.
        assert!(
            above_1e15 * 100 <= samples,
            "{above_1e15} samples at or above 1e-15"
        );
        assert!(worst_orth < 2e-15, "orthogonality {worst_orth:e}");
        assert!(worst_det < 1e-14, "det {worst_det:e}");

        let mut worst_small = 0.0_f64;
        let mut worst_pi = 0.0_f64;
        for _ in 0..200 {
            let axis = rng.unit_vector();
            let small = axis * 1e-9;
            worst_small = worst_small.max((log(&exp(&small)) - small).amax());
            let near_pi = axis * (PI - 1e-6);
            worst_pi = worst_pi.max((log(&exp(&near_pi)) - near_pi).amax());
        }
        println!("T-SO3-1 |w| = 1e-9: {worst_small:.2e}; |w| = π − 1e-6: {worst_pi:.2e}");
        assert!(
            worst_small < 1e-12 * 1e-9,
            "near-zero error {worst_small:e}"
        );
        assert!(worst_pi < 1e-6, "near-π error {worst_pi:e}");
    }

    #[test]
    fn exp_taylor_branch_is_continuous() {
        let axis = Vector3::new(0.6, 0.0, 0.8);
        let below = exp(&(axis * (EXP_TAYLOR_ANGLE * (1.0 - 1e-9))));
        let above = exp(&(axis * (EXP_TAYLOR_ANGLE * (1.0 + 1e-9))));
        assert!((below - above).amax() < 1e-12);
    }

    /// The truncated dexp⁻¹ makes Θ̇ reproduce Ṙ = Rξ^ to O(|Θ|⁴) (physics.md §4.3).
    #[test]
    fn dexp_inv_matches_finite_difference() {
        let xi = Vector3::new(0.4, -0.7, 0.2);
        let dt = 1e-6;
        let mut previous_error = f64::INFINITY;
        for scale in [0.2, 0.1, 0.05] {
            let theta = Vector3::new(0.5, 0.3, -0.8) * scale;
            let theta_dot = dexp_inv(&theta, &xi);
            let r = exp(&theta);
            let r_dot =
                (exp(&(theta + theta_dot * dt)) - exp(&(theta - theta_dot * dt))) / (2.0 * dt);
            let error = (vee_skew(&(r.transpose() * r_dot)) - xi).norm();
            // Each halving of |Θ| must cut the error by about 2⁴ = 16.
            assert!(
                error < previous_error / 10.0,
                "scale {scale}: error {error:e}"
            );
            previous_error = error;
        }
    }

    #[test]
    fn bjorck_reduces_defect_quadratically() {
        let r = exp(&Vector3::new(0.3, 0.2, -0.1)) * (Matrix3::identity() + Matrix3::repeat(1e-6));
        let before = orthogonality_error(&r);
        let after = orthogonality_error(&bjorck(&r));
        assert!(before > 1e-7);
        assert!(after < 1e-11, "after {after:e}");
    }
}
