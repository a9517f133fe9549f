//! `cargo xtask sweep-demo`: a robotenis Monte Carlo with `mrsim sweep` (docs/sweeps.md):
//! 4 ball speeds x 16 camera noise seeds, 3 s each, two at a time, then a plot of the
//! camera-frame tracking error against the ball's speed. Writes target/sweep-demo/ (plan,
//! summary.csv, timings.csv, tracking_error.png) and prints the medians per speed.

use std::fs;
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, Result, bail};

use crate::util::exec;
use crate::{Ctx, slurm};

/// The swept ball speed's column.
const SPEED: &str = "ball.circle_speed";

/// The plan. The ball circles at `circle_speed` m/s (mode 2, robotenis.ssd); the camera adds
/// Gaussian pixel noise (sigma_uv 0.1 px, sigma_d 0.2 px: the FMU's defaults) from `seed`.
fn plan(system: &std::path::Path) -> String {
    format!(
        "# cargo xtask sweep-demo: robotenis Monte Carlo over ball speed and camera noise seed.\n\
         system = \"{}\"\n\
         stop = 3\n\
         [fixed]\n\"camera.noise\" = true\n\
         [[parameter]]\nname = \"ball.circle_speed\"\nvalues = [0.25, 0.5, 0.75, 1.0]\n\
         [[parameter]]\nname = \"camera.seed\"\nrange = {{ from = 1, to = 16 }}\n\
         [[metric]]\nname = \"rms_error\"\nkind = \"rms\"\nsignal = \"tracking_error\"\nafter = 1\n\
         [[metric]]\nname = \"max_error\"\nkind = \"max\"\nsignal = \"tracking_error\"\nafter = 1\n\
         [[metric]]\nname = \"time_above_5mm\"\nkind = \"time_above\"\nsignal = \"tracking_error\"\nafter = 1\nthreshold = 0.005\n",
        system.display()
    )
}

pub fn run(ctx: &Ctx) -> Result<()> {
    let mrsim = slurm::mrsim(ctx)?;
    let system = slurm::robotenis(ctx)?;
    let out = ctx.target().join("sweep-demo");
    fs::create_dir_all(&out).with_context(|| format!("cannot create {}", ctx.show(&out)))?;
    let plan_path = out.join("plan.toml");
    fs::write(&plan_path, plan(&system))?;
    let t0 = Instant::now();
    exec(
        Command::new(&mrsim)
            .args(["sweep", "run"])
            .arg(&plan_path)
            .args(["--jobs", "2", "--out"])
            .arg(&out),
    )?;
    let wall = t0.elapsed();
    let summary = out.join("summary.csv");
    let png = out.join("tracking_error.png");
    exec(
        Command::new(&mrsim)
            .args(["sweep", "plot"])
            .arg(&summary)
            .args(["--x", SPEED, "--y", "rms_error", "--out"])
            .arg(&png),
    )?;
    // Medians per speed, in mm, for the README. Every row is ok here (a failed variant makes
    // `sweep run` exit 1), so no field holds a quoted comma.
    let text = fs::read_to_string(&summary)?;
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| {
        head.iter()
            .position(|h| *h == name)
            .with_context(|| format!("{} has no column `{name}`", ctx.show(&summary)))
    };
    let (speed_i, rms_i, max_i) = (col(SPEED)?, col("rms_error")?, col("max_error")?);
    let mut by_speed: Vec<(String, Vec<f64>, Vec<f64>)> = Vec::new();
    let mut failed = 0;
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        let number = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok());
        let (Some(rms), Some(max)) = (number(rms_i), number(max_i)) else {
            failed += 1;
            continue;
        };
        let speed = f[speed_i].to_string();
        match by_speed.iter_mut().find(|(s, _, _)| *s == speed) {
            Some((_, r, m)) => {
                r.push(rms);
                m.push(max);
            }
            None => by_speed.push((speed, vec![rms], vec![max])),
        }
    }
    if failed > 0 {
        bail!(
            "{failed} variants have no metrics in {}",
            ctx.show(&summary)
        );
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let n = v.len();
        if n % 2 == 1 {
            v[n / 2]
        } else {
            (v[n / 2 - 1] + v[n / 2]) / 2.0
        }
    };
    println!(
        "\n| ball speed [m/s] | runs | RMS tracking error after 1 s [mm]: median (min - max) | max error: median [mm] |"
    );
    println!("|---|---|---|---|");
    for (speed, r, m) in &mut by_speed {
        let (lo, hi) = (
            r.iter().copied().fold(f64::INFINITY, f64::min),
            r.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        println!(
            "| {speed} | {} | {:.2} ({:.2} - {:.2}) | {:.2} |",
            r.len(),
            median(r) * 1e3,
            lo * 1e3,
            hi * 1e3,
            median(m) * 1e3
        );
    }
    println!(
        "\nsweep-demo: {} variants in {:.1}s wall (--jobs 2); {} and {}",
        text.lines().count() - 1,
        wall.as_secs_f64(),
        ctx.show(&summary),
        ctx.show(&png)
    );
    Ok(())
}
