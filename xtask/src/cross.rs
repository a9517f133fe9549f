//! The FMU binaries for every platform an .fmu ships: linux64, win64 and aarch64-linux.
//!
//! All three are built the same way (docs/platforms.md): Debian's Rust toolchain (rustc-web,
//! cargo-web and rust-web-src, in /usr/bin; rustup's cargo and rustc come first on PATH and
//! have no other targets here) builds std from source for the target (`-Zbuild-std`, allowed
//! by RUSTC_BOOTSTRAP=1) with the `fmu` profile, linked by the target's gcc: gcc,
//! x86_64-w64-mingw32-gcc, aarch64-linux-gnu-gcc. The builds go to target/cross, apart from
//! the workspace's own target/{debug,release}, which rustup's cargo keeps using: one target
//! dir per platform, target/cross/<folder>.
//!
//! The Linux binaries also link xtask/cross/glibc_compat.c, so they need nothing newer than
//! glibc 2.31 although this machine has 2.36.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};

use crate::util::{exec, probe};
use fmu_packaging::is_newer;

use crate::{Ctx, SetupError, fmus::FmuCrate, setup};

pub use fmu_packaging::platform::{PLATFORMS, Platform};

/// Debian's Rust toolchain: the only one here that can build std for other targets.
const CARGO: &str = "/usr/bin/cargo";
const RUSTC: &str = "/usr/bin/rustc";
const RUST_PACKAGES: &str = "rustc-web cargo-web rust-web-src";

/// The profile of Cargo.toml the FMU binaries are built with.
pub const PROFILE: &str = "fmu";

/// std is built without its `backtrace` feature (the symboliser: gimli, addr2line, miniz),
/// which is most of what separates a 1 MB FMU binary from a 0.6 MB one. A panic in an FMU is
/// still caught and reported (fmu-kit's catch_unwind); only RUST_BACKTRACE prints no names.
const STD_FEATURES: &str = "panic-unwind";

/// Where the cross build of a platform puts things.
pub trait CrossBuild {
    /// Where the cross build leaves the library of `id`.
    fn built(&self, ctx: &Ctx, id: &str) -> PathBuf;
    /// target/cross/<folder>: Debian's cargo builds here, never in target/{debug,release}.
    fn target_dir(&self, ctx: &Ctx) -> PathBuf;
}

impl CrossBuild for Platform {
    fn built(&self, ctx: &Ctx, id: &str) -> PathBuf {
        self.target_dir(ctx)
            .join(self.triple)
            .join(PROFILE)
            .join(self.library(id))
    }

    /// One target dir per platform: the linux64 link flags (RUSTFLAGS for the host's own
    /// triple) also reach the host's build scripts and proc macros, so in a shared dir each
    /// platform's build would invalidate the others' and rebuild std and every crate.
    fn target_dir(&self, ctx: &Ctx) -> PathBuf {
        ctx.target().join("cross").join(self.folder)
    }
}

/// The triple as cargo's and cc's environment variables spell it.
fn env_names(p: &Platform) -> (String, String) {
    let upper = p.triple.to_uppercase().replace('-', "_");
    (upper, p.triple.replace('-', "_"))
}

/// What a task needs from the machine beyond setup::check.
#[derive(Clone, Copy, PartialEq)]
pub enum Need {
    /// Building the binaries: the Rust toolchain and the three C compilers.
    Build,
    /// Building and also running them: wine64, qemu-aarch64, the binutils that read them.
    Test,
}

/// A program the task runs (or a file it needs), and the Debian package that has it.
struct Tool {
    /// A command that must answer `--version`, or (starting with '/') a file that must exist.
    path: &'static str,
    package: &'static str,
    what: &'static str,
}

impl Tool {
    fn present(&self) -> bool {
        if self.path.starts_with('/') && !self.path.starts_with("/usr/bin/") {
            Path::new(self.path).is_file()
        } else {
            probe(Command::new(self.path).arg("--version")).is_some()
        }
    }
}

const BUILD_TOOLS: &[Tool] = &[
    Tool {
        path: CARGO,
        package: "cargo-web",
        what: "Debian's cargo",
    },
    Tool {
        path: RUSTC,
        package: "rustc-web",
        what: "Debian's rustc",
    },
    Tool {
        path: "gcc",
        package: "gcc",
        what: "the linux64 linker",
    },
    Tool {
        path: "x86_64-w64-mingw32-gcc",
        package: "mingw-w64",
        what: "the win64 linker (mingw-w64)",
    },
    Tool {
        path: "aarch64-linux-gnu-gcc",
        package: "gcc-aarch64-linux-gnu",
        what: "the aarch64-linux linker",
    },
    Tool {
        // Only recommended by gcc-aarch64-linux-gnu: absent after --no-install-recommends.
        path: "/usr/aarch64-linux-gnu/lib/libc.so",
        package: "libc6-dev-arm64-cross",
        what: "glibc's development files for aarch64",
    },
];

const TEST_TOOLS: &[Tool] = &[
    Tool {
        path: WINE64,
        package: "wine64",
        what: "wine64 (runs the win64 test)",
    },
    Tool {
        path: WINESERVER,
        package: "wine64",
        what: "wineserver (ends the win64 test's wine processes)",
    },
    Tool {
        path: "qemu-aarch64",
        package: "qemu-user",
        what: "qemu-aarch64 (runs the aarch64-linux test)",
    },
    Tool {
        path: "x86_64-w64-mingw32-objdump",
        package: "mingw-w64",
        what: "the PE reader of mingw-w64's binutils",
    },
    Tool {
        path: "readelf",
        package: "binutils",
        what: "readelf",
    },
];

/// Debian's wine64 loader and server (the wine64 package installs no command on PATH).
pub const WINE64: &str = "/usr/lib/wine/wine64";
pub const WINESERVER: &str = "/usr/lib/wine/wineserver";

/// Checks (and, as root on Debian, installs) what `need` requires; exit code 2 when missing.
pub fn require(need: Need) -> Result<()> {
    let mut tools: Vec<&Tool> = BUILD_TOOLS.iter().collect();
    if need == Need::Test {
        tools.extend(TEST_TOOLS);
    }
    let src_missing = !rust_src().join("Cargo.lock").is_file();
    let mut missing: Vec<&str> = tools
        .iter()
        .filter(|t| !t.present())
        .map(|t| t.package)
        .collect();
    if src_missing {
        missing.push("rust-web-src");
    }
    if missing.iter().any(|p| RUST_PACKAGES.contains(p)) {
        // The three come as one toolchain: never mix versions.
        missing.extend(RUST_PACKAGES.split(' '));
    }
    missing.sort();
    missing.dedup();
    if !missing.is_empty() {
        let what: Vec<&str> = tools
            .iter()
            .filter(|t| missing.contains(&t.package))
            .map(|t| t.what)
            .chain(src_missing.then_some("the std sources (rust-web-src)"))
            .collect();
        setup::install_packages(
            &missing,
            &format!(
                "the cross toolchain for win64 and aarch64-linux ({})",
                what.join(", ")
            ),
        )?;
        if let Some(t) = tools.iter().find(|t| !t.present()) {
            bail!(SetupError(format!(
                "{} ({}) is still missing after installing {}",
                t.what, t.path, t.package
            )));
        }
        if !rust_src().join("Cargo.lock").is_file() {
            bail!(SetupError(format!(
                "the std sources are still missing at {} after installing rust-web-src",
                rust_src().display()
            )));
        }
    }
    let version = probe(Command::new(RUSTC).arg("--version")).unwrap_or_default();
    if !edition_2024(&version) {
        bail!(SetupError(format!(
            "{RUSTC} is `{}`; the workspace (edition 2024) needs 1.85 or later: install a newer `{RUST_PACKAGES}`",
            version.trim()
        )));
    }
    println!("setup: cross toolchain {}", version.trim());
    Ok(())
}

/// "rustc 1.96.0 (...)" -> true from 1.85 on.
fn edition_2024(version: &str) -> bool {
    let numbers: Vec<u32> = version
        .split_whitespace()
        .nth(1)
        .unwrap_or("")
        .split('.')
        .take(2)
        .filter_map(|n| n.parse().ok())
        .collect();
    matches!(numbers[..], [1, minor] if minor >= 85)
}

/// The std sources -Zbuild-std compiles: <sysroot>/lib/rustlib/src/rust/library.
fn rust_src() -> PathBuf {
    let sysroot = probe(Command::new(RUSTC).args(["--print", "sysroot"]))
        .map(|s| PathBuf::from(s.trim()))
        .unwrap_or_else(|| PathBuf::from("/usr"));
    sysroot.join("lib/rustlib/src/rust/library")
}

/// Builds every FMU crate for `p` into target/cross/<triple>/fmu; errors name the platform.
pub fn build(ctx: &Ctx, p: &Platform, crates: &[FmuCrate]) -> Result<()> {
    let step = |what: &str| format!("{}: {what}", p.folder);
    let dir = p.target_dir(ctx);
    fs::create_dir_all(&dir).with_context(|| step(&format!("cannot create {}", ctx.show(&dir))))?;
    let (upper, lower) = env_names(p);
    let mut cmd = Command::new(CARGO);
    cmd.current_dir(&ctx.root);
    // rustup's settings must not leak into Debian's cargo (`cargo xtask` runs under rustup).
    for var in [
        "RUSTC",
        "RUSTDOC",
        "RUSTC_WRAPPER",
        "RUSTC_WORKSPACE_WRAPPER",
        "RUSTUP_TOOLCHAIN",
        "RUSTFLAGS",
        "CARGO_ENCODED_RUSTFLAGS",
        "CARGO_BUILD_RUSTFLAGS",
        "CARGO_BUILD_TARGET",
        "CARGO_TARGET_DIR",
        "CARGO_BUILD_TARGET_DIR",
    ] {
        cmd.env_remove(var);
    }
    cmd.env("CARGO", CARGO)
        .env("RUSTC", RUSTC)
        .env("RUSTC_BOOTSTRAP", "1")
        .env(format!("CARGO_TARGET_{upper}_LINKER"), p.cc)
        .env(format!("CC_{lower}"), p.cc);
    if let Some(include) = clang_builtin_headers() {
        // bindgen (fmi-sys) parses the FMI headers for the target; for mingw's headers libclang
        // does not find its own mm_malloc.h without this.
        cmd.env(
            format!("BINDGEN_EXTRA_CLANG_ARGS_{lower}"),
            format!("-isystem {}", include.display()),
        );
    }
    if !p.windows {
        let compat = glibc_compat(ctx, p).with_context(|| step("building glibc_compat.c"))?;
        // The compat object, and libpthread.so.0 named as needed: before glibc 2.34 the
        // pthread_key_* functions lived there (xtask/cross/glibc_compat.c).
        cmd.env(
            format!("CARGO_TARGET_{upper}_RUSTFLAGS"),
            format!(
                "-C link-arg={} -C link-arg=-Wl,--push-state,--no-as-needed,-l:libpthread.so.0,--pop-state",
                compat.display()
            ),
        );
    }
    cmd.args(["build", "--profile", PROFILE, "--target", p.triple])
        .arg("--target-dir")
        .arg(&dir)
        .arg("-Zbuild-std=std,panic_unwind")
        .arg(format!("-Zbuild-std-features={STD_FEATURES}"));
    for c in crates {
        cmd.args(["-p", &c.package]);
    }
    exec(&mut cmd).with_context(|| {
        step(&format!(
            "building the FMU crates (cargo build --target {}) failed",
            p.triple
        ))
    })?;
    for c in crates {
        let lib = p.built(ctx, &c.id);
        if !lib.is_file() {
            bail!(
                "{}",
                step(&format!(
                    "the build succeeded but {} is missing",
                    ctx.show(&lib)
                ))
            );
        }
    }
    Ok(())
}

/// Compiles xtask/cross/glibc_compat.c for `p` into target/cross/<folder>/glibc_compat.o.
fn glibc_compat(ctx: &Ctx, p: &Platform) -> Result<PathBuf> {
    let src = ctx.root.join("xtask/cross/glibc_compat.c");
    let obj = p.target_dir(ctx).join("glibc_compat.o");
    // Rebuilt only when the source is newer: the object's path is in RUSTFLAGS, its mtime not,
    // so an unchanged object never makes cargo rebuild anything.
    if is_newer(&obj, &src) {
        return Ok(obj);
    }
    exec(
        Command::new(p.cc)
            .args(["-c", "-O2", "-fPIC", "-fno-builtin", "-ffunction-sections"])
            .args(["-Wall", "-Wextra", "-Werror", "-o"])
            .arg(&obj)
            .arg(&src),
    )?;
    Ok(obj)
}

/// libclang's own headers (stddef.h, mm_malloc.h, ...): /usr/lib/llvm-N/lib/clang/V/include,
/// the newest when there are several.
fn clang_builtin_headers() -> Option<PathBuf> {
    let mut found: Vec<PathBuf> = fs::read_dir("/usr/lib")
        .ok()?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.to_string_lossy().contains("/llvm-"))
        .flat_map(|llvm| {
            fs::read_dir(llvm.join("lib/clang"))
                .into_iter()
                .flatten()
                .flatten()
                .map(|e| e.path().join("include"))
        })
        .filter(|inc| inc.join("mm_malloc.h").is_file())
        .collect();
    found.sort_by_key(|p| version_key(p));
    found.pop()
}

/// The numbers in a path, for a version-aware sort (llvm-9 before llvm-14).
fn version_key(p: &Path) -> Vec<u64> {
    p.to_string_lossy()
        .split(|c: char| !c.is_ascii_digit())
        .filter_map(|n| n.parse().ok())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_packaging::platform::{AARCH64_LINUX, WIN64};

    #[test]
    fn versions() {
        assert!(edition_2024(
            "rustc 1.96.0 (ac68faa20 2026-05-25) (built from a source tarball)"
        ));
        assert!(edition_2024("rustc 1.85.0"));
        assert!(!edition_2024("rustc 1.63.0"));
        assert!(!edition_2024(""));
        let mut dirs = [
            PathBuf::from("/usr/lib/llvm-14/lib/clang/14.0.6/include"),
            PathBuf::from("/usr/lib/llvm-9/lib/clang/9.0.1/include"),
        ];
        dirs.sort_by_key(|p| version_key(p));
        assert!(dirs[1].starts_with("/usr/lib/llvm-14"));
    }

    #[test]
    fn names() {
        assert_eq!(
            env_names(&WIN64),
            (
                "X86_64_PC_WINDOWS_GNU".to_string(),
                "x86_64_pc_windows_gnu".to_string()
            )
        );
        assert_eq!(env_names(&AARCH64_LINUX).1, "aarch64_unknown_linux_gnu");
    }
}
