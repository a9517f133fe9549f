//! `cargo xtask demo`: build everything (release), package, run the shipped systems with
//! the release `mrsim` into target/demo/<system>.csv, .png and .html (the report), and print
//! what they show.
//!
//! The numbers come from the CSV files mrsim wrote (read by `csv`), so the summary describes
//! exactly the recorded results.

mod csv;
mod pingpong;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::{Context, Result};

use crate::util::exec;
use crate::{Ctx, fmus, setup};
use csv::Table;

/// One demo run: a system, how long, how finely, and what to record.
struct Run {
    system: &'static str,
    stop_s: f64,
    stop: &'static str,
    output_interval: &'static str,
    signals: &'static str,
    /// What the plot shows (the flags are checked by the summary, not drawn); `None`: all.
    plot_signals: Option<&'static str>,
}

const ROBOTENIS: Run = Run {
    system: "robotenis",
    stop_s: 3.0,
    stop: "3",
    output_interval: "1/2000",
    // Plot order: the chase (platform, ball), the effort (torques), the conditioning, the
    // visual error estimate, the planner; then what the summary checks (a_m, flags).
    signals: "delta.P[*],ball.p[*],joint_controller.tau[*],delta.kappa,\
              visual_controller.e_hat[*],planner.v_ref[*],planner.a_m[*],\
              joint_controller.saturated,planner.saturated,delta.singular",
    plot_signals: Some(
        "delta.P[*],ball.p[*],joint_controller.tau[*],delta.kappa,visual_controller.e_hat[*],\
         planner.v_ref[*],planner.a_m[*]",
    ),
};

const OBSERVERS: Run = Run {
    system: "observers",
    stop_s: 40.0,
    stop: "40",
    output_interval: "1/100",
    signals: "luenberger.e_R,riemannian.e_R,luenberger.omega_hat[*],riemannian.omega_hat[*],\
              body.omega[*]",
    plot_signals: None,
};

const PADDLE: Run = Run {
    system: "paddle",
    stop_s: 5.0,
    stop: "5",
    output_interval: "1/1000",
    signals: "paddle_controller.e_track_R,paddle_controller.e_track_omega,paddle.omega[*]",
    plot_signals: None,
};

const CONSTRAINED: Run = Run {
    system: "constrained",
    stop_s: 2.0,
    stop: "2",
    // The plant's grid (1/6000 s): the metrics of physics.md §10 are read on it.
    output_interval: "1/6000",
    signals: "delta.P[*],tool_regulator.error,tool_regulator.Phi,tool_regulator.tau[*],\
              tool_regulator.energy",
    plot_signals: Some("delta.P[*],tool_regulator.error,tool_regulator.Phi,tool_regulator.tau[*]"),
};

const PINGPONG: Run = Run {
    system: "pingpong",
    stop_s: 1.0,
    stop: "1",
    // The joint grid: the master's events are then the joint and visual ticks, the instants
    // the ball latches the paddle at (physics.md §9.3), as in tests/tests/pingpong.rs.
    output_interval: "1/2000",
    signals: "delta.P[*],ball.p[*],ball.v[*],ball.n_impacts,ball.t_impact,ball.r_t,\
              ball.v_contact,joint_controller.tau[*],paddle_controller.e_track_R,\
              hit_controller.phase,hit_controller.no_hit,hit_controller.t_hit,delta.theta[*],\
              joint_controller.theta_d[*]",
    plot_signals: Some(
        "delta.P[*],ball.p[*],ball.n_impacts,joint_controller.tau[*],paddle_controller.e_track_R,\
         hit_controller.phase",
    ),
};

/// The safety sphere of constrained.ssd (physics.md §10): centre c_S (m) and radius ρ_S (m).
const SURFACE: ([f64; 3], f64) = ([0.0, 0.0, -0.35], 0.40);
/// Its target x_d = x_b (m), tool_regulator's default.
const X_D: [f64; 3] = [0.10, 0.15, -0.7070714214271425];

/// Desired ball position in the camera frame, m (physics.md §6.3).
const P_STAR: [f64; 3] = [0.0, 0.0, 0.35];
/// Diagonal of the camera rotation ^C R_W.
const R_CW: [f64; 3] = [1.0, -1.0, -1.0];
/// Camera position relative to the platform centre P, m.
const CAMERA_OFFSET: [f64; 3] = [0.0, 0.0, -0.05];
/// The tracking error is averaged after the ball has spun up, s.
const SETTLE_S: f64 = 0.5;
/// Planner limits (physics.md §2.1): per-axis speed, m/s, and acceleration, m/s^2.
const V_MAX: f64 = 4.0;
const A_MAX: f64 = 20.0;
/// The Luenberger failure window of physics.md §4.7, s.
const WINDOW_S: (f64, f64) = (30.0, 40.0);

pub fn run(ctx: &Ctx) -> Result<()> {
    let started = Instant::now();
    setup::check()?;
    let mut build = Command::new(&ctx.cargo);
    build
        .args(["build", "--release", "--workspace", "--exclude", "xtask"])
        .current_dir(&ctx.root);
    exec(&mut build).context("building the workspace (release) failed")?;
    // The shipped FMU binaries come from their own builds (profile fmu, target/cross).
    fmus::run(ctx)?;

    let mrsim = ctx
        .target()
        .join("release")
        .join(format!("mrsim{}", std::env::consts::EXE_SUFFIX));
    if !mrsim.is_file() {
        anyhow::bail!("{} is missing after the release build", ctx.show(&mrsim));
    }
    let out_dir = ctx.target().join("demo");
    fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create {}", ctx.show(&out_dir)))?;

    let robotenis = simulate(ctx, &mrsim, &out_dir, &ROBOTENIS)?;
    let observers = simulate(ctx, &mrsim, &out_dir, &OBSERVERS)?;
    let paddle = simulate(ctx, &mrsim, &out_dir, &PADDLE)?;
    let constrained = simulate(ctx, &mrsim, &out_dir, &CONSTRAINED)?;
    let pingpong = simulate(ctx, &mrsim, &out_dir, &PINGPONG)?;
    let mrsim_wall: Duration = [&robotenis, &observers, &paddle, &constrained, &pingpong]
        .iter()
        .map(|o| o.wall)
        .sum();

    let mut report = String::new();
    report.push_str(&robotenis_summary(&robotenis)?);
    report.push_str(&observers_summary(&observers)?);
    report.push_str(&paddle_summary(&paddle)?);
    report.push_str(&constrained_summary(&constrained)?);
    report.push_str(&pingpong::summary(&pingpong)?);
    println!("\n{report}");
    println!(
        "the five mrsim runs took {} wall; the whole demo, with the build, {}",
        secs(mrsim_wall),
        secs(started.elapsed())
    );
    println!(
        "results and plots: {}/{{robotenis,observers,paddle,constrained,pingpong}}.{{csv,png,html}}",
        ctx.show(&out_dir)
    );
    Ok(())
}

/// What one run produced: its results, the wall time of the mrsim process, and where.
struct Outcome {
    run: &'static Run,
    table: Table,
    wall: Duration,
    csv: PathBuf,
}

/// Runs `mrsim run` for `run` and reads back its CSV.
fn simulate(ctx: &Ctx, mrsim: &Path, out_dir: &Path, run: &'static Run) -> Result<Outcome> {
    let ssp = ctx.fmu_dir().join(format!("{}.ssp", run.system));
    let csv = out_dir.join(format!("{}.csv", run.system));
    let png = out_dir.join(format!("{}.png", run.system));
    let html = out_dir.join(format!("{}.html", run.system));
    // Stale results must not be summarised as if this run had written them.
    for old in [&csv, &png, &html] {
        if old.exists() {
            fs::remove_file(old).with_context(|| format!("cannot remove {}", ctx.show(old)))?;
        }
    }
    let mut cmd = Command::new(mrsim);
    cmd.arg("run")
        .arg(&ssp)
        .args(["--stop", run.stop, "--output-interval", run.output_interval])
        .arg("--out")
        .arg(&csv)
        .arg("--plot")
        .arg(&png)
        .arg("--report")
        .arg(&html)
        .args(["--signals", run.signals])
        .current_dir(&ctx.root);
    if let Some(p) = run.plot_signals {
        cmd.args(["--plot-signals", p]);
    }
    let t0 = Instant::now();
    exec(&mut cmd).with_context(|| format!("the {} run failed", run.system))?;
    let wall = t0.elapsed();
    eprintln!(
        "{}: {} s simulated in {} wall",
        run.system,
        run.stop,
        secs(wall)
    );
    let text =
        fs::read_to_string(&csv).with_context(|| format!("cannot read {}", ctx.show(&csv)))?;
    let table = Table::parse(&text, &ctx.show(&csv))?;
    if table.time()?.is_empty() {
        anyhow::bail!("{}: no samples were recorded", ctx.show(&csv));
    }
    Ok(Outcome {
        run,
        table,
        wall,
        csv,
    })
}

fn secs(d: Duration) -> String {
    format!("{:.2} s", d.as_secs_f64())
}

/// Columns `prefix[1]`, `prefix[2]`, `prefix[3]`.
fn vec3<'a>(t: &'a Table, prefix: &str) -> Result<[&'a [f64]; 3]> {
    Ok([
        t.column(&format!("{prefix}[1]"))?,
        t.column(&format!("{prefix}[2]"))?,
        t.column(&format!("{prefix}[3]"))?,
    ])
}

/// Largest absolute value over some columns (NaN counts as infinitely large: never hidden).
fn max_abs(columns: &[&[f64]]) -> f64 {
    columns
        .iter()
        .flat_map(|c| c.iter())
        .map(|v| if v.is_nan() { f64::INFINITY } else { v.abs() })
        .fold(0.0, f64::max)
}

/// Largest value of a column over the samples with `from <= t <= to`.
fn max_between(time: &[f64], values: &[f64], from: f64, to: f64) -> f64 {
    time.iter()
        .zip(values)
        .filter(|(t, _)| (from..=to).contains(*t))
        .map(|(_, v)| if v.is_nan() { f64::INFINITY } else { *v })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The last value of a column.
fn last(values: &[f64]) -> f64 {
    values.last().copied().unwrap_or(f64::NAN)
}

/// How many samples of a flag column are set (non-zero).
fn set_count(values: &[f64]) -> usize {
    values.iter().filter(|v| **v != 0.0).count()
}

fn flag_line(name: &str, values: &[f64], time: &[f64]) -> String {
    let n = set_count(values);
    if n == 0 {
        format!("  {name}: never set\n")
    } else {
        let first = time
            .iter()
            .zip(values)
            .find(|(_, v)| **v != 0.0)
            .map_or(f64::NAN, |(t, _)| *t);
        format!(
            "  {name}: set in {n} of {} samples (first at t = {first:.4} s)\n",
            values.len()
        )
    }
}

fn yes_no(ok: bool) -> &'static str {
    if ok { "respected" } else { "VIOLATED" }
}

fn header(o: &Outcome) -> String {
    let sim = o.run.stop_s;
    let wall = o.wall.as_secs_f64();
    format!(
        "{} ({} s simulated in {:.3} s wall for the whole mrsim process (unzip, load, run, CSV, PNG), {:.1}x real time; {} samples in {})\n",
        o.run.system,
        o.run.stop,
        wall,
        sim / wall.max(1e-9),
        o.table.time().map_or(0, <[f64]>::len),
        o.csv.file_name().map_or_else(
            || o.csv.display().to_string(),
            |n| n.to_string_lossy().into_owned()
        ),
    )
}

fn robotenis_summary(o: &Outcome) -> Result<String> {
    let t = &o.table;
    let time = t.time()?;
    let tau = vec3(t, "joint_controller.tau")?;
    let kappa = t.column("delta.kappa")?;
    let platform = vec3(t, "delta.P")?;
    let ball = vec3(t, "ball.p")?;
    let v_ref = vec3(t, "planner.v_ref")?;
    let a_m = vec3(t, "planner.a_m")?;

    // e = p* - R_CW (p_ball - p_C), p_C = P + offset (physics.md §6.3 eq. 61).
    let (mut sum_sq, mut count, mut worst) = (0.0, 0usize, 0.0f64);
    for k in 0..time.len() {
        if time[k] < SETTLE_S {
            continue;
        }
        let mut norm_sq = 0.0;
        for i in 0..3 {
            let p_c = platform[i][k] + CAMERA_OFFSET[i];
            let e = P_STAR[i] - R_CW[i] * (ball[i][k] - p_c);
            norm_sq += e * e;
        }
        sum_sq += norm_sq;
        count += 1;
        worst = worst.max(if norm_sq.is_nan() {
            f64::INFINITY
        } else {
            norm_sq.sqrt()
        });
    }
    let rms_mm = if count == 0 {
        f64::NAN
    } else {
        (sum_sq / count as f64).sqrt() * 1e3
    };

    let v_max = max_abs(&v_ref);
    let a_max = max_abs(&a_m);
    let mut s = header(o);
    s.push_str(&format!("  max |tau|: {:.2} N.m\n", max_abs(&tau)));
    s.push_str(&format!(
        "  max kappa: {:.4}\n",
        kappa.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    ));
    s.push_str(&format!(
        "  camera-frame tracking error after {SETTLE_S} s: RMS {rms_mm:.3} mm, max {:.3} mm\n",
        worst * 1e3
    ));
    s.push_str(&format!(
        "  planner limits: max |v_ref| {v_max:.3} m/s (<= {V_MAX}: {}), max |a_m| {a_max:.2} m/s^2 \
         (<= {A_MAX}: {})\n",
        yes_no(v_max <= V_MAX),
        yes_no(a_max <= A_MAX)
    ));
    s.push_str(&flag_line(
        "joint torque saturation (joint_controller.saturated)",
        t.column("joint_controller.saturated")?,
        time,
    ));
    s.push_str(&flag_line(
        "planner saturation (planner.saturated)",
        t.column("planner.saturated")?,
        time,
    ));
    s.push_str(&flag_line(
        "singularity (delta.singular)",
        t.column("delta.singular")?,
        time,
    ));
    Ok(s)
}

fn observers_summary(o: &Outcome) -> Result<String> {
    let t = &o.table;
    let time = t.time()?;
    let luenberger = t.column("luenberger.e_R")?;
    let riemannian = t.column("riemannian.e_R")?;
    let end = last(time);
    let (from, to) = WINDOW_S;
    let mut s = header(o);
    s.push_str(&format!(
        "  final e_R (t = {end} s): Luenberger {:.4} rad, Riemannian {:.6} rad\n",
        last(luenberger),
        last(riemannian)
    ));
    s.push_str(&format!(
        "  max e_R over [{from}, {to}] s: Luenberger {:.3} rad, Riemannian {:.6} rad\n",
        max_between(time, luenberger, from, to),
        max_between(time, riemannian, from, to)
    ));
    Ok(s)
}

fn paddle_summary(o: &Outcome) -> Result<String> {
    let t = &o.table;
    let time = t.time()?;
    let e_r = t.column("paddle_controller.e_track_R")?;
    let e_w = t.column("paddle_controller.e_track_omega")?;
    let end = last(time);
    let mut s = header(o);
    s.push_str(&format!(
        "  final tracking error (t = {end} s): e_track_R {:.3e} rad, e_track_omega {:.3e} rad/s\n",
        last(e_r),
        last(e_w)
    ));
    s.push_str(&format!(
        "  peak: e_track_R {:.4} rad, e_track_omega {:.4} rad/s\n",
        max_abs(&[e_r]),
        max_abs(&[e_w])
    ));
    Ok(s)
}

/// The first time after which `error < epsilon` holds for good (NaN if it never does).
fn settling_time(time: &[f64], error: &[f64], epsilon: f64) -> f64 {
    match error.iter().rposition(|e| *e >= epsilon || e.is_nan()) {
        None => time.first().copied().unwrap_or(f64::NAN),
        Some(k) => time.get(k + 1).copied().unwrap_or(f64::NAN),
    }
}

/// physics.md §10: the surface residual Φ(P) = |P − c_S| − ρ_S and the distance |P − x_d| of
/// the plant's P at every recorded instant (the regulator's outputs are its 0.5 ms samples).
fn constrained_summary(o: &Outcome) -> Result<String> {
    let t = &o.table;
    let time = t.time()?;
    let p = vec3(t, "delta.P")?;
    let (centre, radius) = SURFACE;
    let distance = |k: usize, x: [f64; 3]| -> f64 {
        (0..3).map(|i| (p[i][k] - x[i]).powi(2)).sum::<f64>().sqrt()
    };
    let phi: Vec<f64> = (0..time.len())
        .map(|k| distance(k, centre) - radius)
        .collect();
    let error: Vec<f64> = (0..time.len()).map(|k| distance(k, X_D)).collect();
    let error = &error[..];
    let worst = (0..phi.len())
        .max_by(|a, b| phi[*a].abs().total_cmp(&phi[*b].abs()))
        .unwrap_or(0);
    let mut s = header(o);
    s.push_str(&format!(
        "  surface residual max |Phi| = {:.4e} m at t = {:.6} s (physics.md §10 T-C3: < 1e-6, ref 3.886848e-7 at 0.044667)\n",
        phi[worst].abs(),
        time[worst]
    ));
    s.push_str(&format!(
        "  convergence time: |P - x_d| < 1 mm for good after {:.6} s (ref 0.696667), < 0.1 mm after {:.6} s; final |P - x_d| = {:.3e} m\n",
        settling_time(time, error, 1e-3),
        settling_time(time, error, 1e-4),
        last(error)
    ));
    s.push_str(&format!(
        "  max |tau| = {:.2} N.m\n",
        max_abs(&vec3(t, "tool_regulator.tau")?)
    ));
    Ok(s)
}
