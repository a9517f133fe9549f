//! The generated systems: chains of first_order and random DAGs of summing_lag, as .ssd
//! files carrying both mrsim's exact rate and libcosim's base step, and the .ssp FMPy reads.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;

use anyhow::{Context, Result};

use super::{DAG_INPUTS, STEP, STEP_S};
use crate::Ctx;

/// A connection `(from, to, k)`: c{from}.y -> the k-th input connector of c{to}.
pub type Edge = (usize, usize, usize);

/// An .ssd of `n` first_order instances c0..c{n-1} at 0.5 ms with `edges` (from, to) as
/// y -> u, carrying both mrsim's exact rate and libcosim's base step.
pub fn ssd(name: &str, n: usize, edges: &[(usize, usize)], source: &str) -> String {
    let edges: Vec<Edge> = edges.iter().map(|&(a, b)| (a, b, 0)).collect();
    system(name, n, &["u".to_string()], &edges, source)
}

/// summing_lag's input connectors: u[1]..u[10].
pub fn dag_inputs() -> Vec<String> {
    (1..=DAG_INPUTS).map(|k| format!("u[{k}]")).collect()
}

/// An .ssd of `n` instances of `source` (input connectors `inputs`, output `y`) at 0.5 ms
/// with `edges`, carrying both mrsim's exact rate and libcosim's base step.
pub fn system(name: &str, n: usize, inputs: &[String], edges: &[Edge], source: &str) -> String {
    let mut s = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:dc="urn:delta-cosim:ssp:rate" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="{name}">
  <ssd:System name="{name}">
    <ssd:Elements>
"#
    );
    let connectors: String = inputs
        .iter()
        .map(|u| {
            format!(
                "          <ssd:Connector name=\"{u}\" kind=\"input\"><ssc:Real/></ssd:Connector>\n"
            )
        })
        .collect();
    for i in 0..n {
        let _ = write!(
            s,
            r#"      <ssd:Component name="c{i}" source="{source}">
        <ssd:Connectors>
{connectors}          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:Annotations>
          <ssc:Annotation type="org.delta-cosim.rate"><dc:Rate period="{STEP}"/></ssc:Annotation>
        </ssd:Annotations>
      </ssd:Component>
"#
        );
    }
    s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for &(a, b, k) in edges {
        let u = &inputs[k];
        let _ = writeln!(
            s,
            r#"      <ssd:Connection startElement="c{a}" startConnector="y" endElement="c{b}" endConnector="{u}"/>"#
        );
    }
    let _ = write!(
        s,
        r#"    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{STEP_S}"/></osp:Algorithm></ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
    );
    s
}

pub fn chain_edges(n: usize) -> Vec<(usize, usize)> {
    (1..n).map(|i| (i - 1, i)).collect()
}

/// A random DAG of summing_lag instances: each c_i (i >= 1) gets min(10, i) inputs, fed by
/// distinct earlier components chosen uniformly (fixed seed, so deterministic); u[1]..u[k] take
/// them in increasing order. 1000 components have 55 + 989 * 10 = 9945 connections.
pub fn random_dag_edges(n: usize) -> Vec<Edge> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        // xorshift64*
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11
    };
    let mut edges = Vec::new();
    let mut from = Vec::with_capacity(DAG_INPUTS);
    for i in 1..n {
        from.clear();
        if i <= DAG_INPUTS {
            from.extend(0..i);
        } else {
            while from.len() < DAG_INPUTS {
                let j = next() as usize % i;
                if !from.contains(&j) {
                    from.push(j);
                }
            }
            from.sort_unstable();
        }
        edges.extend(from.iter().enumerate().map(|(k, &j)| (j, i, k)));
    }
    edges
}

/// An .ssp: SystemStructure.ssd and resources/first_order.fmu (stored: the FMU is deflated).
pub fn write_ssp(out: &Path, ssd: &str, fmu: &[u8]) -> Result<()> {
    use std::io::Write as _;
    use zip::write::SimpleFileOptions;
    let file = fs::File::create(out)?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    zip.start_file("SystemStructure.ssd", opts)?;
    zip.write_all(ssd.as_bytes())?;
    zip.add_directory("resources/", opts)?;
    zip.start_file("resources/first_order.fmu", opts)?;
    zip.write_all(fmu)?;
    zip.finish()?;
    Ok(())
}

pub fn write_ssd(ctx: &Ctx, path: &Path, text: &str) -> Result<()> {
    fs::write(path, text).with_context(|| format!("cannot write {}", ctx.show(path)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn systems_are_chains_and_dags() {
        assert_eq!(chain_edges(3), [(0, 1), (1, 2)]);
        let text = ssd("s", 3, &chain_edges(3), "x.fmu");
        assert_eq!(text.matches("<ssd:Component ").count(), 3);
        assert_eq!(text.matches("<ssd:Connection ").count(), 2);
        assert_eq!(
            text.matches("<ssd:Connector name=\"u\" kind=\"input\">")
                .count(),
            3
        );
        assert!(text.contains(r#"endElement="c2" endConnector="u"/>"#));
        assert!(text.contains("baseStepSize=\"0.0005\""));
        assert!(text.contains("period=\"1/2000\""));

        let dag = random_dag_edges(1000);
        assert_eq!(dag.len(), 9945);
        assert_eq!(random_dag_edges(1000), dag, "seeded: the same every run");
        assert_eq!(random_dag_edges(100).len(), 55 + 89 * 10);
        assert_eq!(random_dag_edges(10).len(), 45);
        for i in 1..1000 {
            let into: Vec<_> = dag.iter().filter(|e| e.1 == i).collect();
            assert_eq!(into.len(), i.min(DAG_INPUTS), "inputs of c{i}");
            for (k, e) in into.iter().enumerate() {
                assert_eq!(e.2, k, "c{i}: u[1]..u[k] in order");
                assert!(e.0 < i, "c{i} fed by the later c{}", e.0);
            }
            // Distinct sources, in increasing order.
            assert!(into.windows(2).all(|w| w[0].0 < w[1].0), "c{i}: {into:?}");
        }
        // Random, not just the ten predecessors.
        assert!(dag.iter().any(|&(a, b, _)| b > 100 && a < b - 50));
        let text = system(
            "d",
            12,
            &dag_inputs(),
            &random_dag_edges(12),
            "summing_lag.fmu",
        );
        assert_eq!(text.matches("<ssd:Component ").count(), 12);
        assert_eq!(text.matches("<ssd:Connection ").count(), 55 + 10);
        assert_eq!(text.matches("kind=\"input\"").count(), 12 * 10);
        assert!(text.contains(r#"<ssd:Connector name="u[10]" kind="input">"#));
        assert!(text.contains(r#"endElement="c11" endConnector="u[10]"/>"#));
    }
}
