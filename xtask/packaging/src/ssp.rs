//! Systems: fmus/systems/<system>.ssd becomes <system>.ssp, holding SystemStructure.ssd and
//! resources/<fmu>.fmu, with each component's `source` rewritten to the copy inside the archive.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use zip::CompressionMethod;

use crate::archive::write_zip;

/// `<root>/fmus/systems/*.ssd`, sorted; none when the folder is missing.
pub fn systems(root: &Path) -> Vec<PathBuf> {
    let Ok(listing) = fs::read_dir(root.join("fmus").join("systems")) else {
        return Vec::new();
    };
    let mut ssds: Vec<PathBuf> = listing
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "ssd"))
        .collect();
    ssds.sort();
    ssds
}

/// One .ssd, read and rewritten for its archive.
pub struct System {
    /// The file stem: robotenis for robotenis.ssd, and robotenis.ssp once packaged.
    pub name: String,
    /// The .ssd with every component's source pointing into resources/.
    pub rewritten: String,
    /// The FMU files its components use (x.fmu), sorted and distinct.
    pub fmus: Vec<String>,
}

impl System {
    pub fn read(ssd: &Path) -> Result<System> {
        let text =
            fs::read_to_string(ssd).with_context(|| format!("cannot read {}", ssd.display()))?;
        let (rewritten, fmus) =
            rewrite_sources(&text).with_context(|| format!("in {}", ssd.display()))?;
        let name = ssd
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        Ok(System {
            name,
            rewritten,
            fmus,
        })
    }

    /// Writes `out` (an .ssp) with the FMUs from `fmu_dir`; `ids` are the modelIdentifiers
    /// that may be used (the workspace's FMU crates).
    pub fn package(&self, ids: &[&str], fmu_dir: &Path, out: &Path) -> Result<()> {
        let mut files = vec![(
            "SystemStructure.ssd".to_string(),
            self.rewritten.clone().into_bytes(),
        )];
        for fmu in &self.fmus {
            let id = fmu.strip_suffix(".fmu").unwrap_or(fmu);
            if !ids.contains(&id) {
                bail!(
                    "{}.ssd uses {fmu}, which is not an FMU crate of this workspace (FMUs: {})",
                    self.name,
                    ids.join(", ")
                );
            }
            let path = fmu_dir.join(fmu);
            let bytes =
                fs::read(&path).with_context(|| format!("cannot read {}", path.display()))?;
            files.push((format!("resources/{fmu}"), bytes));
        }
        write_zip(out, files, CompressionMethod::Deflated)
            .with_context(|| format!("packaging {} failed", out.display()))
    }
}

/// Rewrites `source="…/x.fmu"` on every Component element to `resources/x.fmu`; returns the
/// new text and the distinct FMU file names, sorted. Everything else is kept byte for byte.
fn rewrite_sources(ssd: &str) -> Result<(String, Vec<String>)> {
    let mut out = String::with_capacity(ssd.len());
    let mut used = Vec::new();
    let mut rest = ssd;
    while let Some(lt) = rest.find('<') {
        out.push_str(&rest[..lt]);
        rest = &rest[lt..];
        if rest.starts_with("<!--") {
            let end = rest.find("-->").map_or(rest.len(), |i| i + 3);
            out.push_str(&rest[..end]);
            rest = &rest[end..];
            continue;
        }
        let end = tag_end(rest).context("an unterminated tag")?;
        let (tag, after) = rest.split_at(end);
        let elem = tag[1..]
            .split(|c: char| c.is_whitespace() || c == '/' || c == '>')
            .next()
            .unwrap_or("");
        if elem.rsplit(':').next() == Some("Component") {
            out.push_str(&rewrite_component(tag, &mut used)?);
        } else {
            out.push_str(tag);
        }
        rest = after;
    }
    out.push_str(rest);
    used.sort();
    used.dedup();
    Ok((out, used))
}

/// Index just past the `>` closing the tag at the start of `s`, skipping quoted values.
fn tag_end(s: &str) -> Option<usize> {
    let mut quote = None;
    for (i, c) in s.char_indices().skip(1) {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '>') => return Some(i + 1),
            _ => {}
        }
    }
    None
}

fn rewrite_component(tag: &str, used: &mut Vec<String>) -> Result<String> {
    let value = |attr: &str| -> Option<(usize, usize)> {
        let mut from = 0;
        while let Some(i) = tag[from..].find(attr).map(|i| i + from) {
            let before = tag[..i]
                .chars()
                .next_back()
                .is_some_and(char::is_whitespace);
            let rest = tag[i + attr.len()..].trim_start();
            if before && rest.starts_with('=') {
                let v = rest[1..].trim_start();
                let q = v.chars().next().filter(|c| *c == '"' || *c == '\'')?;
                let start = tag.len() - v.len() + 1;
                let len = v[1..].find(q)?;
                return Some((start, start + len));
            }
            from = i + attr.len();
        }
        None
    };
    let name = value("name").map_or("?", |(a, b)| &tag[a..b]);
    let Some((a, b)) = value("source") else {
        bail!("component `{name}` has no source attribute");
    };
    let source = &tag[a..b];
    let file = source.rsplit(['/', '\\']).next().unwrap_or(source);
    if !file.ends_with(".fmu") || file.len() == 4 {
        bail!(
            "component `{name}`: source `{source}` is not an .fmu file (nested systems are not packaged)"
        );
    }
    used.push(file.to_string());
    Ok(format!("{}resources/{file}{}", &tag[..a], &tag[b..]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rewrites_component_sources_only() {
        let ssd = r#"<?xml version="1.0"?>
<!-- <ssd:Component name="old" source="gone.fmu"/> -->
<ssd:SystemStructureDescription version="1.0" name="s">
 <ssd:System name="s"><ssd:Elements>
  <ssd:Component name="a" type="application/x-fmu-sharedlibrary" source="../../target/fmus/ball.fmu">
   <ssd:Connectors><ssd:Connector name="source" kind="output"/></ssd:Connectors>
  </ssd:Component>
  <ssd:Component source='ball.fmu' name="b"/>
  <Component name = "c" source = "resources/camera.fmu"></Component>
 </ssd:Elements></ssd:System>
</ssd:SystemStructureDescription>"#;
        let (out, used) = rewrite_sources(ssd).unwrap();
        assert_eq!(used, ["ball.fmu", "camera.fmu"]);
        assert!(out.contains(
            r#"name="a" type="application/x-fmu-sharedlibrary" source="resources/ball.fmu">"#
        ));
        assert!(out.contains("<ssd:Component source='resources/ball.fmu' name=\"b\"/>"));
        assert!(out.contains(r#"source = "resources/camera.fmu""#));
        assert!(
            out.contains(r#"source="gone.fmu""#),
            "comments are left alone"
        );
        assert!(out.contains(r#"<ssd:Connector name="source" kind="output"/>"#));
    }

    #[test]
    fn rejects_components_without_an_fmu() {
        assert!(rewrite_sources(r#"<Component name="x"/>"#).is_err());
        assert!(rewrite_sources(r#"<Component name="x" source="sub.ssp"/>"#).is_err());
        assert!(rewrite_sources(r#"<Component name="x" source="a.fmu""#).is_err());
    }
}
