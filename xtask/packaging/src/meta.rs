//! The workspace as `cargo metadata --no-deps` sees it: members, their targets and declared
//! dependencies, the workspace root and the target dir cargo really uses (CARGO_TARGET_DIR,
//! `build.target-dir` in a config, or <root>/target).

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
pub struct Metadata {
    #[serde(rename = "target_directory")]
    pub target_dir: PathBuf,
    #[serde(rename = "workspace_root")]
    pub root: PathBuf,
    /// With --no-deps: the workspace members only.
    pub packages: Vec<Package>,
}

#[derive(Debug, Deserialize)]
pub struct Package {
    pub name: String,
    pub manifest_path: PathBuf,
    pub targets: Vec<Target>,
    #[serde(default)]
    pub dependencies: Vec<Dependency>,
}

#[derive(Debug, Deserialize)]
pub struct Target {
    pub name: String,
    #[serde(rename = "kind")]
    pub kinds: Vec<String>,
    /// `crate-type` of a lib target ("cdylib", "rlib", "lib", ...).
    pub crate_types: Vec<String>,
}

/// A dependency as declared in a Cargo.toml.
#[derive(Debug, Deserialize)]
pub struct Dependency {
    /// The package name (not a `package = ...` rename's key).
    pub name: String,
    /// None for a normal dependency, else "dev" or "build".
    pub kind: Option<String>,
    /// Set for path dependencies (the workspace's own crates).
    pub path: Option<PathBuf>,
}

/// An FMU crate: its package name and its modelIdentifier (the cdylib's name).
#[derive(Debug, Clone, PartialEq)]
pub struct FmuCrate {
    pub package: String,
    pub id: String,
}

impl Package {
    /// The folder holding the package's Cargo.toml.
    pub fn dir(&self) -> &Path {
        self.manifest_path.parent().unwrap_or(Path::new(""))
    }

    /// The first target of the given kind ("cdylib", "bin", ...).
    pub fn target(&self, kind: &str) -> Option<&Target> {
        self.targets
            .iter()
            .find(|t| t.kinds.iter().any(|k| k == kind))
    }

    /// The first target whose crate types include `crate_type` ("cdylib", "rlib", ...).
    pub fn target_of_crate_type(&self, crate_type: &str) -> Option<&Target> {
        self.targets
            .iter()
            .find(|t| t.crate_types.iter().any(|c| c == crate_type))
    }
}

impl Metadata {
    /// Runs `cargo metadata --no-deps` in `root`.
    pub fn read(cargo: &OsStr, root: &Path) -> Result<Metadata> {
        let mut cmd = Command::new(cargo);
        cmd.args(["metadata", "--no-deps", "--format-version", "1"])
            .current_dir(root);
        let line = format!("{} metadata --no-deps --format-version 1", cargo.display());
        let out = cmd
            .output()
            .with_context(|| format!("cannot start `{line}` in {}", root.display()))?;
        if !out.status.success() {
            bail!(
                "`{line}` failed:\n{}",
                String::from_utf8_lossy(&out.stderr).trim_end()
            );
        }
        Metadata::parse(&out.stdout).context("cannot read the output of `cargo metadata`")
    }

    pub fn parse(json: &[u8]) -> Result<Metadata> {
        Ok(serde_json::from_slice(json)?)
    }

    /// The FMU crates: members under <root>/fmus with a cdylib lib target (the kit and
    /// fmus/support are plain rlibs), sorted by modelIdentifier.
    pub fn fmu_crates(&self) -> Result<Vec<FmuCrate>> {
        let fmus = self.root.join("fmus");
        let mut crates: Vec<FmuCrate> = self
            .packages
            .iter()
            .filter(|p| p.dir().starts_with(&fmus))
            .filter_map(|p| {
                let lib = p.target_of_crate_type("cdylib")?;
                Some(FmuCrate {
                    package: p.name.clone(),
                    id: lib.name.clone(),
                })
            })
            .collect();
        if crates.is_empty() {
            bail!("no FMU crates: no workspace member under fmus/ has crate-type cdylib");
        }
        crates.sort_by(|a, b| a.id.cmp(&b.id));
        Ok(crates)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_cargo_metadata_shape() {
        let text = r#"{"packages":[{"name":"first_order","manifest_path":"/w/fmus/first_order/Cargo.toml",
            "targets":[{"kind":["cdylib","rlib"],"crate_types":["cdylib","rlib"],"name":"first_order"}],
            "dependencies":[{"name":"fmu-kit","kind":null,"path":"/w/fmus/kit","req":"*"},
                            {"name":"approx","kind":"dev","req":"^0.5"}]},
            {"name":"fmu-kit","manifest_path":"/w/fmus/kit/Cargo.toml",
            "targets":[{"kind":["lib"],"crate_types":["lib"],"name":"fmu_kit"}]}],
            "target_directory":"/w/target","workspace_root":"/w","version":1}"#;
        let m = Metadata::parse(text.as_bytes()).unwrap();
        assert_eq!(m.target_dir, PathBuf::from("/w/target"));
        assert_eq!(m.root, PathBuf::from("/w"));
        assert_eq!(m.packages[0].dir(), Path::new("/w/fmus/first_order"));
        assert_eq!(m.packages[0].target("cdylib").unwrap().name, "first_order");
        assert!(m.packages[0].target("bin").is_none());
        let cdylib = |i: usize| m.packages[i].target_of_crate_type("cdylib");
        assert_eq!(cdylib(0).unwrap().name, "first_order");
        assert!(cdylib(1).is_none());
        let deps = &m.packages[0].dependencies;
        assert_eq!(deps[0].path.as_deref(), Some(Path::new("/w/fmus/kit")));
        assert_eq!(deps[1].kind.as_deref(), Some("dev"));
        assert!(m.packages[1].dependencies.is_empty());
        assert_eq!(
            m.fmu_crates().unwrap(),
            [FmuCrate {
                package: "first_order".into(),
                id: "first_order".into()
            }]
        );
        assert!(Metadata::parse(b"{\"packages\": []}").is_err());
    }
}
