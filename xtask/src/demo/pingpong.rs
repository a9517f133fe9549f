//! The pingpong summary (physics.md §9): number of impacts, hit time, paddle speed at the
//! impact, landing point and its error, from the recorded ball, paddle and hit-controller
//! signals.

use anyhow::{Result, bail};

use super::{Outcome, header, max_abs, vec3};

/// Landing point p_L (m) on the plane z = p_L[2] (physics.md §9.1, hit_controller's default).
const P_L: [f64; 3] = [2.00, -0.20, -1.25];
/// §9.4 success: the landing within 5 cm of p_L horizontally; T-H5 passes below 1 cm.
const SUCCESS_M: f64 = 0.05;

/// The ball's first downward crossing of z = P_L[2] after `after`: the root of the cubic
/// Hermite interpolant of the recorded (p, v) between the two rows around it (bisection).
/// Returns (t, x, y), or `None` if the ball does not get there in the run.
fn landing(time: &[f64], p: [&[f64]; 3], v: [&[f64]; 3], after: f64) -> Option<(f64, f64, f64)> {
    let z_l = P_L[2];
    let k = (1..time.len()).find(|&k| time[k] > after && p[2][k - 1] > z_l && p[2][k] <= z_l)? - 1;
    let dt = time[k + 1] - time[k];
    let at = |i: usize, s: f64| {
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * p[i][k]
            + (s3 - 2.0 * s2 + s) * dt * v[i][k]
            + (3.0 * s2 - 2.0 * s3) * p[i][k + 1]
            + (s3 - s2) * dt * v[i][k + 1]
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if at(2, mid) > z_l {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some((time[k] + hi * dt, at(0, hi), at(1, hi)))
}

pub(super) fn summary(o: &Outcome) -> Result<String> {
    let t = &o.table;
    let time = t.time()?;
    let impacts = t.column("ball.n_impacts")?;
    let n_impacts = impacts.last().copied().unwrap_or(f64::NAN);
    let last =
        |name: &str| -> Result<f64> { Ok(t.column(name)?.last().copied().unwrap_or(f64::NAN)) };
    let (t_c, r_t, v_c) = (
        last("ball.t_impact")?,
        last("ball.r_t")?,
        last("ball.v_contact")?,
    );
    let theta = vec3(t, "delta.theta")?;
    let theta_d = vec3(t, "joint_controller.theta_d")?;
    let joint_error = (0..time.len())
        .flat_map(|k| (0..3).map(move |i| (theta_d[i][k] - theta[i][k]).abs()))
        .map(|e| if e.is_nan() { f64::INFINITY } else { e })
        .fold(0.0, f64::max);
    let no_hit = t.column("hit_controller.no_hit")?;
    let t_hit = t.column("hit_controller.t_hit")?;
    let mut s = header(o);
    if n_impacts < 1.0 {
        let reason = no_hit.iter().copied().find(|c| *c != 0.0);
        s.push_str(&format!(
            "  no impact; hit_controller.no_hit = {} (1 = the ball never crosses the hit plane)\n",
            reason.map_or("0".into(), |c| c.to_string())
        ));
        return Ok(s);
    }
    let Some((t_land, x, y)) = landing(time, vec3(t, "ball.p")?, vec3(t, "ball.v")?, t_c) else {
        bail!(
            "pingpong: the ball hit at t = {t_c} s does not reach z = {} m by the stop",
            P_L[2]
        );
    };
    let miss = ((x - P_L[0]).powi(2) + (y - P_L[1]).powi(2)).sqrt();
    let predicted = t_hit
        .iter()
        .rev()
        .copied()
        .find(|t| *t >= 0.0)
        .unwrap_or(f64::NAN);
    s.push_str(&format!(
        "  impacts: {n_impacts} (physics.md §9.5 T-H5: exactly one)\n  hit time t_c = {t_c:.10} s \
         (T-H5 ref 0.4576801545; the committed plan predicted {predicted:.10}), |r_t| = {r_t:.2e} m \
         from the paddle centre (T-H5: < 5e-3, ref 4.3e-6)\n  paddle speed at impact \
         |v_c| = {v_c:.4} m/s\n"
    ));
    s.push_str(&format!(
        "  landing at t = {t_land:.6} s at ({x:.6}, {y:.6}) m on z = {} m: {:.4} mm from p_L = \
         ({}, {}) (T-H5: < 10 mm, ref 0.321; §9.4 success within {} cm: {})\n",
        P_L[2],
        miss * 1e3,
        P_L[0],
        P_L[1],
        SUCCESS_M * 100.0,
        if miss <= SUCCESS_M && n_impacts == 1.0 {
            "yes"
        } else {
            "NO"
        }
    ));
    s.push_str(&format!(
        "  max |theta_d - theta| = {joint_error:.3e} rad (T-H5: < 5e-4, ref 1.18e-4); max |tau| = {:.2} N.m\n",
        max_abs(&vec3(t, "joint_controller.tau")?)
    ));
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::super::{Outcome, PINGPONG, csv::Table};
    use super::*;

    /// A drag-free flight recorded every 0.5 ms: x = 1 + 2t, y = −0.2, z = −1 − 0.5 g t² with
    /// one impact at 0.1 s, landing on z = −1.25 at t = √(0.5/g) exactly.
    fn flight() -> Table {
        let g = 9.81;
        let mut names: Vec<String> = ["time", "ball.n_impacts", "ball.t_impact", "ball.r_t"]
            .map(String::from)
            .to_vec();
        names.extend(
            [
                "ball.v_contact",
                "hit_controller.no_hit",
                "hit_controller.t_hit",
            ]
            .map(String::from),
        );
        for v in [
            "ball.p",
            "ball.v",
            "delta.theta",
            "joint_controller.theta_d",
            "joint_controller.tau",
        ] {
            names.extend((1..=3).map(|i| format!("{v}[{i}]")));
        }
        let mut columns = vec![Vec::new(); names.len()];
        for k in 0..=600 {
            let t = k as f64 / 2000.0;
            let row = [
                t,
                1.0,
                0.1,
                1e-6,
                1.25,
                0.0,
                0.1,
                1.0 + 2.0 * t,
                -0.2,
                -1.0 - 0.5 * g * t * t,
                2.0,
                0.0,
                -g * t,
                0.1,
                0.2,
                0.3,
                0.1,
                0.2,
                0.3 + 1e-4,
                1.0,
                -2.0,
                3.0,
            ];
            for (c, x) in columns.iter_mut().zip(row) {
                c.push(x);
            }
        }
        Table { names, columns }
    }

    #[test]
    fn landing_is_the_hermite_root_and_the_summary_names_the_metrics() {
        let table = flight();
        let col = |n: &str| table.column(n).unwrap();
        let p = [col("ball.p[1]"), col("ball.p[2]"), col("ball.p[3]")];
        let v = [col("ball.v[1]"), col("ball.v[2]"), col("ball.v[3]")];
        let (t, x, y) = landing(col("time"), p, v, 0.1).expect("lands");
        let exact = (0.5f64 / 9.81).sqrt();
        // The cubic Hermite interpolant of a parabola is the parabola.
        assert!((t - exact).abs() < 1e-12, "{t} vs {exact}");
        assert!((x - (1.0 + 2.0 * exact)).abs() < 1e-12 && y == -0.2);
        let o = Outcome {
            run: &PINGPONG,
            table,
            wall: std::time::Duration::from_millis(100),
            csv: "pingpong.csv".into(),
        };
        let s = summary(&o).unwrap();
        println!("{s}");
        let miss = ((1.0 + 2.0 * exact - 2.0f64).powi(2)).sqrt() * 1e3;
        assert!(s.contains("impacts: 1"), "{s}");
        assert!(s.contains("hit time t_c = 0.1000000000 s"), "{s}");
        assert!(s.contains("|v_c| = 1.2500 m/s"), "{s}");
        assert!(s.contains(&format!("{miss:.4} mm from p_L")), "{s}");
        assert!(s.contains("max |theta_d - theta| = 1.000e-4 rad"), "{s}");
        assert!(s.contains("max |tau| = 3.00 N.m"), "{s}");
    }

    #[test]
    fn no_impact_reports_the_hit_controllers_reason() {
        let mut table = flight();
        for name in ["ball.n_impacts", "hit_controller.no_hit"] {
            let i = table.names.iter().position(|n| n == name).unwrap();
            let value = if name == "ball.n_impacts" { 0.0 } else { 1.0 };
            table.columns[i].iter_mut().for_each(|x| *x = value);
        }
        let o = Outcome {
            run: &PINGPONG,
            table,
            wall: std::time::Duration::from_millis(100),
            csv: "pingpong.csv".into(),
        };
        let s = summary(&o).unwrap();
        assert!(s.contains("no impact; hit_controller.no_hit = 1"), "{s}");
    }
}
