//! Times the monolithic closed loop (the reference of the robotenis co-simulation), for
//! `cargo xtask bench`: the default [`ClosedLoopConfig`] for `--stop` seconds, recording every
//! joint tick into a callback that keeps nothing.
//!
//! Usage: `closed_loop_bench [--stop S] [--reps N]`. Prints `{"run_s":[...],"ticks":N}`; a
//! failure is one line on stderr and exit code 1 (2 for bad arguments).

use models::closed_loop::{ClosedLoopConfig, TICKS_PER_SECOND, run_closed_loop};
use std::process::ExitCode;
use std::time::Instant;

fn parse() -> Result<(f64, usize), String> {
    let (mut stop, mut reps) = (10.0f64, 1usize);
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let v = it.next().ok_or(format!("{a} needs a value"))?;
        match a.as_str() {
            "--stop" => {
                stop = v
                    .parse()
                    .ok()
                    .filter(|s: &f64| *s > 0.0)
                    .ok_or(format!("--stop `{v}`"))?
            }
            "--reps" => {
                reps = v
                    .parse()
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or(format!("--reps `{v}`"))?
            }
            other => return Err(format!("unknown option `{other}`")),
        }
    }
    Ok((stop, reps))
}

fn main() -> ExitCode {
    let (stop, reps) = match parse() {
        Ok(x) => x,
        Err(e) => {
            eprintln!("closed_loop_bench: error: {e}");
            return ExitCode::from(2);
        }
    };
    let config = ClosedLoopConfig {
        stop_tick: (stop * TICKS_PER_SECOND as f64).round() as u64,
        ..ClosedLoopConfig::default()
    };
    let mut runs = Vec::new();
    for _ in 0..reps {
        let t0 = Instant::now();
        let result = run_closed_loop(&config, |s| {
            std::hint::black_box(s);
        });
        runs.push(t0.elapsed().as_secs_f64());
        if let Err(e) = result {
            eprintln!("closed_loop_bench: error: {e}");
            return ExitCode::FAILURE;
        }
    }
    let runs: Vec<String> = runs.iter().map(|r| format!("{r:e}")).collect();
    println!(
        "{{\"run_s\":[{}],\"ticks\":{}}}",
        runs.join(","),
        config.stop_tick
    );
    ExitCode::SUCCESS
}
