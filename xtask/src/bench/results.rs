//! What one `cargo xtask bench` measured, and target/bench/results.json.

use anyhow::Result;
use serde::Serialize;

use super::PEERS;
use super::report::targets;
use super::sweep::{self, SweepPart};

/// The measured times of one cell, or why there are none.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Ok { runs_s: Vec<f64>, note: String },
    NotAvailable(String),
}

impl Outcome {
    pub fn median(&self) -> Option<f64> {
        match self {
            Outcome::Ok { runs_s, .. } => median(runs_s),
            Outcome::NotAvailable(_) => None,
        }
    }
}

pub fn median(xs: &[f64]) -> Option<f64> {
    if xs.is_empty() {
        return None;
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    Some(if v.len() % 2 == 1 {
        v[m]
    } else {
        (v[m - 1] + v[m]) / 2.0
    })
}

/// One row of part (a).
#[derive(Debug, Clone)]
pub struct PeerRow {
    pub components: usize,
    pub recording: &'static str,
    pub peer: &'static str,
    /// System steps (communication points), not doStep calls.
    pub steps: u64,
    pub outcome: Outcome,
}

/// Parts (b) and (c).
#[derive(Debug, Clone)]
pub struct Robotenis {
    pub stop_s: f64,
    pub mrsim: Outcome,
    pub monolithic: Outcome,
    pub vmhwm_kb: Option<u64>,
}

/// One row of part (d).
#[derive(Debug, Clone)]
pub struct ScaleRow {
    pub topology: &'static str,
    pub components: usize,
    pub connections: usize,
    pub steps: u64,
    pub load: Outcome,
    pub run: Outcome,
    pub vmhwm_kb: Option<u64>,
}

/// Everything one `cargo xtask bench` measured.
#[derive(Debug, Clone)]
pub struct Results {
    pub machine: String,
    pub date: String,
    pub quick: bool,
    pub stop_s: f64,
    pub reps: usize,
    pub peers: Vec<PeerRow>,
    pub robotenis: Robotenis,
    pub scale_stop_s: f64,
    pub scaling: Vec<ScaleRow>,
    /// Part (e).
    pub sweep: Option<SweepPart>,
}

impl Results {
    /// The median of "mrsim in-process" on the same chain and recording as `row`: the
    /// denominator of part (a)'s ratios.
    pub fn inprocess_median(&self, row: &PeerRow) -> Option<f64> {
        self.peers
            .iter()
            .find(|b| {
                b.components == row.components && b.recording == row.recording && b.peer == PEERS[0]
            })
            .and_then(|b| b.outcome.median())
    }
}

/// results.json, version 1: the shape below, field for field. Every `result`, `mrsim`,
/// `monolithic`, `load` and `run` is an [`OutcomeJson`]; numbers that cannot be had are null.
#[derive(Serialize)]
struct Document<'a> {
    schema: u32,
    machine: &'a str,
    date: &'a str,
    quick: bool,
    stop_s: f64,
    reps: usize,
    peers: Vec<PeerJson<'a>>,
    robotenis: RobotenisJson<'a>,
    scale_stop_s: f64,
    scaling: Vec<ScaleJson<'a>>,
    sweep: Option<serde_json::Value>,
    targets: Vec<TargetJson>,
}

#[derive(Serialize)]
struct PeerJson<'a> {
    components: usize,
    recording: &'a str,
    peer: &'a str,
    steps: u64,
    us_per_step: Option<f64>,
    ratio_to_inprocess: Option<f64>,
    result: OutcomeJson<'a>,
}

#[derive(Serialize)]
struct RobotenisJson<'a> {
    stop_s: f64,
    mrsim: OutcomeJson<'a>,
    monolithic: OutcomeJson<'a>,
    real_time_factor: Option<f64>,
    tax: Option<f64>,
    vmhwm_kb: Option<u64>,
}

#[derive(Serialize)]
struct ScaleJson<'a> {
    topology: &'a str,
    components: usize,
    connections: usize,
    steps: u64,
    us_per_step: Option<f64>,
    vmhwm_kb: Option<u64>,
    load: OutcomeJson<'a>,
    run: OutcomeJson<'a>,
}

#[derive(Serialize)]
struct TargetJson {
    target: String,
    verdict: String,
}

/// {status:"ok", median_s, runs_s, note} or {status:"n/a", reason}.
#[derive(Serialize)]
#[serde(tag = "status")]
enum OutcomeJson<'a> {
    #[serde(rename = "ok")]
    Ok {
        median_s: Option<f64>,
        runs_s: &'a [f64],
        note: &'a str,
    },
    #[serde(rename = "n/a")]
    NotAvailable { reason: &'a str },
}

impl<'a> From<&'a Outcome> for OutcomeJson<'a> {
    fn from(o: &'a Outcome) -> Self {
        match o {
            Outcome::Ok { runs_s, note } => OutcomeJson::Ok {
                median_s: median(runs_s),
                runs_s,
                note,
            },
            Outcome::NotAvailable(reason) => OutcomeJson::NotAvailable { reason },
        }
    }
}

/// target/bench/results.json (serde_json writes non-finite numbers as null).
pub fn json(r: &Results) -> Result<String> {
    let per_step = |t: f64, steps: u64| t * 1e6 / steps as f64;
    let rb = &r.robotenis;
    let mrsim = rb.mrsim.median();
    let doc = Document {
        schema: 1,
        machine: &r.machine,
        date: &r.date,
        quick: r.quick,
        stop_s: r.stop_s,
        reps: r.reps,
        peers: r
            .peers
            .iter()
            .map(|p| {
                let t = p.outcome.median();
                PeerJson {
                    components: p.components,
                    recording: p.recording,
                    peer: p.peer,
                    steps: p.steps,
                    us_per_step: t.map(|t| per_step(t, p.steps)),
                    ratio_to_inprocess: t.zip(r.inprocess_median(p)).map(|(t, b)| t / b),
                    result: (&p.outcome).into(),
                }
            })
            .collect(),
        robotenis: RobotenisJson {
            stop_s: rb.stop_s,
            mrsim: (&rb.mrsim).into(),
            monolithic: (&rb.monolithic).into(),
            real_time_factor: mrsim.map(|t| rb.stop_s / t),
            tax: mrsim.zip(rb.monolithic.median()).map(|(a, b)| a / b),
            vmhwm_kb: rb.vmhwm_kb,
        },
        scale_stop_s: r.scale_stop_s,
        scaling: r
            .scaling
            .iter()
            .map(|d| ScaleJson {
                topology: d.topology,
                components: d.components,
                connections: d.connections,
                steps: d.steps,
                us_per_step: d.run.median().map(|t| per_step(t, d.steps)),
                vmhwm_kb: d.vmhwm_kb,
                load: (&d.load).into(),
                run: (&d.run).into(),
            })
            .collect(),
        sweep: r.sweep.as_ref().map(sweep::json),
        targets: targets(r)
            .into_iter()
            .map(|(target, verdict)| TargetJson { target, verdict })
            .collect(),
    };
    let mut text = serde_json::to_string_pretty(&doc)?;
    text.push('\n');
    Ok(text)
}

/// Fake results with the quick run's shape, for the tests of this module and of `report`.
#[cfg(test)]
pub fn fake() -> Results {
    use super::systems::{chain_edges, random_dag_edges};
    use super::{CHAINS, RECORDINGS, SIZES, TOPOLOGIES};
    let ok = |t: f64| Outcome::Ok {
        runs_s: vec![t * 1.1, t, t * 0.9],
        note: String::new(),
    };
    let mut peers = Vec::new();
    for components in CHAINS {
        for recording in RECORDINGS {
            for (i, peer) in PEERS.iter().enumerate() {
                peers.push(PeerRow {
                    components,
                    recording,
                    peer,
                    steps: 2000,
                    outcome: if i == 2 {
                        Outcome::NotAvailable("simulate_ssp | failed".into())
                    } else {
                        ok(0.001 * (i + 1) as f64)
                    },
                });
            }
        }
    }
    let mut scaling = Vec::new();
    for topology in TOPOLOGIES {
        for components in SIZES {
            let connections = if topology == "chain" {
                chain_edges(components).len()
            } else {
                random_dag_edges(components).len()
            };
            scaling.push(ScaleRow {
                topology,
                components,
                connections,
                steps: 2000,
                load: ok(1e-4 * components as f64),
                run: ok(1e-4 * components as f64),
                vmhwm_kb: Some(4096),
            });
        }
    }
    Results {
        machine: "test CPU".into(),
        date: "2026-12-14".into(),
        quick: true,
        stop_s: 1.0,
        reps: 3,
        peers,
        robotenis: Robotenis {
            stop_s: 1.0,
            mrsim: Outcome::NotAvailable("robotenis.ssp missing".into()),
            monolithic: ok(0.01),
            vmhwm_kb: None,
        },
        scale_stop_s: 1.0,
        scaling,
        sweep: Some(sweep::fake()),
    }
}

#[cfg(test)]
mod tests {
    use super::super::{CHAINS, RECORDINGS, SIZES, TOPOLOGIES};
    use super::*;
    use serde_json::Value;

    #[test]
    fn the_json_has_the_schema() {
        let r = fake();
        let j: Value = serde_json::from_str(&json(&r).unwrap()).unwrap();
        let keys = |v: &Value| -> Vec<String> {
            v.as_object().unwrap().keys().cloned().collect::<Vec<_>>()
        };
        let mut top = keys(&j);
        top.sort();
        assert_eq!(
            top,
            [
                "date",
                "machine",
                "peers",
                "quick",
                "reps",
                "robotenis",
                "scale_stop_s",
                "scaling",
                "schema",
                "stop_s",
                "sweep",
                "targets"
            ]
        );
        assert_eq!(j["sweep"]["rows"].as_array().unwrap().len(), 4);
        assert_eq!(j["schema"], 1);
        assert_eq!(j["quick"], true);
        assert_eq!(j["machine"], "test CPU");

        let peers = j["peers"].as_array().unwrap();
        assert_eq!(peers.len(), CHAINS.len() * RECORDINGS.len() * PEERS.len());
        let first = &peers[0];
        assert_eq!(first["peer"], PEERS[0]);
        assert_eq!(first["result"]["status"], "ok");
        assert_eq!(first["result"]["median_s"], 0.001);
        assert_eq!(first["result"]["runs_s"].as_array().unwrap().len(), 3);
        assert_eq!(first["ratio_to_inprocess"], 1.0);
        assert!((first["us_per_step"].as_f64().unwrap() - 0.5).abs() < 1e-12);
        assert!((peers[3]["ratio_to_inprocess"].as_f64().unwrap() - 4.0).abs() < 1e-12);
        assert_eq!(peers[2]["result"]["status"], "n/a");
        assert_eq!(peers[2]["result"]["reason"], "simulate_ssp | failed");
        assert!(peers[2]["us_per_step"].is_null());

        let rb = &j["robotenis"];
        assert_eq!(rb["mrsim"]["status"], "n/a");
        assert!(rb["real_time_factor"].is_null() && rb["tax"].is_null());
        assert!(rb["vmhwm_kb"].is_null());
        assert_eq!(rb["monolithic"]["median_s"], 0.01);

        let scaling = j["scaling"].as_array().unwrap();
        assert_eq!(scaling.len(), TOPOLOGIES.len() * SIZES.len());
        let mut row = keys(&scaling[0]);
        row.sort();
        assert_eq!(
            row,
            [
                "components",
                "connections",
                "load",
                "run",
                "steps",
                "topology",
                "us_per_step",
                "vmhwm_kb"
            ]
        );
        assert_eq!(scaling[0]["vmhwm_kb"], 4096);
        assert_eq!(j["targets"].as_array().unwrap().len(), targets(&r).len());
        assert_eq!(j["targets"][0]["verdict"], targets(&r)[0].1);
    }

    #[test]
    fn non_finite_numbers_are_null() {
        let mut r = fake();
        r.peers[0].outcome = Outcome::Ok {
            runs_s: vec![f64::NAN],
            note: "\"quoted\"\n".into(),
        };
        let j: Value = serde_json::from_str(&json(&r).unwrap()).unwrap();
        assert!(j["peers"][0]["result"]["median_s"].is_null());
        assert_eq!(j["peers"][0]["result"]["note"], "\"quoted\"\n");
    }
}
