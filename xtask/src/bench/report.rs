//! The markdown report of a bench run and its verdicts on the targets.

use std::fmt::Write as _;

use super::PEERS;
use super::results::{Outcome, Results};

/// Targets (issue 10).
const TARGET_US_PER_STEP_CHAIN2: f64 = 0.1;
const TARGET_TAX: f64 = 1.25;
const TARGET_RTF: f64 = 200.0;
const TARGET_LOAD_1000_S: f64 = 2.0;

fn ms(s: f64) -> String {
    format!("{:.2}", s * 1e3)
}

fn na(o: &Outcome) -> String {
    match o {
        Outcome::NotAvailable(why) => format!("n/a: {}", why.replace('|', "/")),
        Outcome::Ok { .. } => String::new(),
    }
}

/// The markdown report: parts (a), (b)+(c), (d), the targets, then (e). Pure, for the test.
pub fn table(r: &Results) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Benchmarks ({}; {}; {} s simulated at 0.5 ms, median of {}{}).\n",
        r.date,
        r.machine,
        r.stop_s,
        r.reps,
        if r.quick { ", --quick" } else { "" }
    );
    let _ = writeln!(
        s,
        "(a) chains of first_order FMUs: time of the simulation call\n\n\
         | system | recording | peer | time [ms] | us/step | ratio to mrsim in-process |\n\
         |---|---|---|---:|---:|---:|"
    );
    for row in &r.peers {
        let base = r.inprocess_median(row);
        let cells = match row.outcome.median() {
            Some(t) => format!(
                "{} | {:.3} | {}",
                ms(t),
                t * 1e6 / row.steps as f64,
                base.map_or("-".into(), |b| format!("{:.2}", t / b))
            ),
            None => format!("{} | - | -", na(&row.outcome)),
        };
        let _ = writeln!(
            s,
            "| chain of {} | {} | {} | {cells} |",
            row.components, row.recording, row.peer
        );
    }

    let rb = &r.robotenis;
    let _ = writeln!(
        s,
        "\n(b, c) robotenis, {} s simulated\n\n| quantity | value | target |\n|---|---:|---:|",
        rb.stop_s
    );
    let mrsim = rb.mrsim.median();
    let mono = rb.monolithic.median();
    let or_na = |o: &Outcome, v: Option<String>| v.unwrap_or_else(|| na(o));
    let _ = writeln!(
        s,
        "| mrsim in-process time [ms] | {} | |",
        or_na(&rb.mrsim, mrsim.map(ms))
    );
    let _ = writeln!(
        s,
        "| real-time factor | {} | >= {TARGET_RTF} |",
        or_na(&rb.mrsim, mrsim.map(|t| format!("{:.0}", rb.stop_s / t)))
    );
    let _ = writeln!(
        s,
        "| monolithic Rust loop time [ms] | {} | |",
        or_na(&rb.monolithic, mono.map(ms))
    );
    let tax = mrsim.zip(mono).map(|(a, b)| format!("{:.2}", a / b));
    let _ = writeln!(
        s,
        "| co-simulation tax (mrsim / monolithic) | {} | <= {TARGET_TAX} |",
        or_na(&rb.mrsim, tax)
    );
    let _ = writeln!(
        s,
        "| peak memory (VmHWM) [MB] | {} | |",
        or_na(
            &rb.mrsim,
            rb.vmhwm_kb.map(|k| format!("{:.1}", k as f64 / 1024.0))
        )
    );

    let _ = writeln!(
        s,
        "\n(d) scaling, {} s simulated, no recording (chain: first_order; random DAG: summing_lag, \
         each c_i fed by min(10, i) distinct earlier components)\n\n\
         | topology | components | connections | load [ms] | us/step | us/step/component | peak RSS [MB] |\n\
         |---|---:|---:|---:|---:|---:|---:|",
        r.scale_stop_s
    );
    for row in &r.scaling {
        let load = or_na(&row.load, row.load.median().map(ms));
        let (per_step, per_comp) = match row.run.median() {
            Some(t) => {
                let us = t * 1e6 / row.steps as f64;
                (
                    format!("{us:.2}"),
                    format!("{:.3}", us / row.components as f64),
                )
            }
            None => (na(&row.run), "-".into()),
        };
        let rss = row
            .vmhwm_kb
            .map_or("-".into(), |k| format!("{:.1}", k as f64 / 1024.0));
        let _ = writeln!(
            s,
            "| {} | {} | {} | {load} | {per_step} | {per_comp} | {rss} |",
            row.topology, row.components, row.connections
        );
    }

    let _ = writeln!(s, "\nTargets:\n");
    for (what, verdict) in targets(r) {
        let _ = writeln!(s, "- {what}: {verdict}");
    }
    if let Some(sweep) = &r.sweep {
        let _ = write!(s, "\n{}", super::sweep::table(sweep, r.reps));
    }
    s
}

/// (target, "met"/"MISSED"/"n/a" with the measured value).
pub fn targets(r: &Results) -> Vec<(String, String)> {
    let verdict = |v: Option<f64>, ok: &dyn Fn(f64) -> bool, fmt: &dyn Fn(f64) -> String| match v {
        Some(x) if ok(x) => format!("met ({})", fmt(x)),
        Some(x) => format!("MISSED ({})", fmt(x)),
        None => "n/a".into(),
    };
    let chain2 = r
        .peers
        .iter()
        .find(|p| p.components == 2 && p.recording == "none" && p.peer == PEERS[0])
        .and_then(|p| p.outcome.median().map(|t| t * 1e6 / p.steps as f64));
    let rb = &r.robotenis;
    let mrsim = rb.mrsim.median();
    let tax = mrsim.zip(rb.monolithic.median()).map(|(a, b)| a / b);
    let rtf = mrsim.map(|t| rb.stop_s / t);
    let load1000 = r
        .scaling
        .iter()
        .filter(|s| s.components == 1000)
        .filter_map(|s| s.load.median())
        .reduce(f64::max);
    vec![
        (
            format!(
                "mrsim on the 2-FMU chain, FMI calls included, <= {TARGET_US_PER_STEP_CHAIN2} us/step"
            ),
            verdict(chain2, &|x| x <= TARGET_US_PER_STEP_CHAIN2, &|x| {
                format!("{x:.3} us/step")
            }),
        ),
        (
            format!("co-simulation tax <= {TARGET_TAX}"),
            verdict(tax, &|x| x <= TARGET_TAX, &|x| format!("{x:.2}")),
        ),
        (
            format!("robotenis real-time factor >= {TARGET_RTF}"),
            verdict(rtf, &|x| x >= TARGET_RTF, &|x| format!("{x:.0}")),
        ),
        (
            format!("1000 components load in < {TARGET_LOAD_1000_S} s"),
            verdict(load1000, &|x| x < TARGET_LOAD_1000_S, &|x| {
                format!("{x:.3} s")
            }),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::super::results::fake;
    use super::super::systems::{chain_edges, random_dag_edges};
    use super::super::{CHAINS, RECORDINGS, SIZES, TOPOLOGIES};
    use super::*;

    /// The connections part (d) generates.
    fn connections(topology: &str, n: usize) -> usize {
        if topology == "chain" {
            chain_edges(n).len()
        } else {
            random_dag_edges(n).len()
        }
    }

    #[test]
    fn the_table_has_every_row_and_column() {
        let md = table(&fake());
        for header in [
            "| system | recording | peer | time [ms] | us/step | ratio to mrsim in-process |",
            "| quantity | value | target |",
            "| topology | components | connections | load [ms] | us/step | us/step/component | peak RSS [MB] |",
        ] {
            assert!(md.contains(header), "missing header {header}\n{md}");
        }
        for n in CHAINS {
            for rec in RECORDINGS {
                for peer in PEERS {
                    let row = format!("| chain of {n} | {rec} | {peer} |");
                    assert_eq!(md.matches(&row).count(), 1, "row {row}\n{md}");
                }
            }
        }
        for q in [
            "| mrsim in-process time [ms] |",
            "| real-time factor |",
            "| monolithic Rust loop time [ms] |",
            "| co-simulation tax (mrsim / monolithic) |",
            "| peak memory (VmHWM) [MB] |",
        ] {
            assert!(md.contains(q), "missing {q}\n{md}");
        }
        for t in TOPOLOGIES {
            for n in SIZES {
                assert!(
                    md.contains(&format!("| {t} | {n} | {} |", connections(t, n))),
                    "{t} {n}\n{md}"
                );
            }
        }
        // Every table row has as many cells as its header.
        for block in md.split("\n\n") {
            let lines: Vec<&str> = block.lines().filter(|l| l.starts_with('|')).collect();
            if let Some(head) = lines.first() {
                let cols = head.matches('|').count();
                for l in &lines {
                    assert_eq!(l.matches('|').count(), cols, "{l}");
                }
            }
        }
        assert!(md.contains("n/a: robotenis.ssp missing"));
        assert!(md.contains("| system | variants | --jobs | wall [s] | CPU [s] | CPU / wall |"));
        assert!(md.contains("| chain of 2 | none | FMPy FMU2Slave loop | 4.00 | 2.000 | 4.00 |"));
        assert_eq!(targets(&fake()).len(), 4);
    }
}
