//! FMU import: extraction (through [`crate::archive`]), a tolerant modelDescription reader, the binary through
//! fmi-sys's `Fmi2Binding`, mrsim's own logger, and [`FmuUnit`], the [`crate::unit::Unit`] over
//! a real FMI 2.0 Co-Simulation instance.
//!
//! One [`Fmu`] per distinct .fmu file (one extraction folder, one loaded library), shared by
//! `Arc` between the components that instantiate it; so the folder and the library outlive
//! every instance whatever order the caller drops things in.

/// `Option<F>` (bindgen's function-pointer typedefs) -> `F`.
trait Unwrapped {
    type Fn: Copy;
}
impl<F: Copy> Unwrapped for Option<F> {
    type Fn = F;
}
type Fp<T> = <T as Unwrapped>::Fn;

/// The functions mrsim calls from one fmi-sys binding (`sys` in scope: `fmi_sys::fmi2` or
/// `fmi3`), looked up once: a missing required one is a load error, so no call can hit
/// fmi-sys's `expect` on an absent symbol; a missing optional one is `None`, and the call that
/// needs it says so.
macro_rules! functions {
    ($binding:ident; required: $($name:ident: $ty:ident),* ; optional: $($oname:ident: $oty:ident),* $(,)?) => {
        #[allow(non_snake_case)]
        #[derive(Clone, Copy)]
        struct Fns {
            $($name: Fp<sys::$ty>,)*
            $($oname: Option<Fp<sys::$oty>>,)*
        }

        impl Fns {
            fn lookup(b: &sys::$binding, library: &Path) -> Result<Self, FmuError> {
                Ok(Self {
                    $($name: *b.$name.as_ref().map_err(|e| FmuError::Symbol {
                        library: library.to_path_buf(),
                        symbol: stringify!($name),
                        message: e.to_string(),
                    })?,)*
                    $($oname: b.$oname.as_ref().ok().copied(),)*
                })
            }
        }
    };
}

mod binding;
mod binding3;
pub mod model_description;
pub mod model_description3;

use std::path::{Path, PathBuf};

use tempfile::TempDir;

pub use binding::FmuUnit;
pub use binding3::Fmi3Unit;
pub use model_description::{ModelDescription, ModelDescriptionError};
pub use model_description3::Interface;

use crate::archive::{self, ArchiveError, Limits};
use binding::Library;
use binding3::Library3;

/// Why an FMU could not be opened, loaded or instantiated. Every message names the .fmu.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The archive could not be extracted.
    #[error(transparent)]
    Archive(#[from] ArchiveError),
    /// Its modelDescription.xml is missing, unreadable or invalid.
    #[error(transparent)]
    ModelDescription(#[from] ModelDescriptionError),
    /// No binary for this platform.
    #[error("{}: no binary for this platform: {binary} is missing (the FMU has: {available})", fmu.display())]
    MissingBinary {
        /// The .fmu.
        fmu: PathBuf,
        /// Expected path inside the FMU.
        binary: String,
        /// What it has instead.
        available: String,
    },
    /// The library did not load (missing dependency, wrong architecture...).
    #[error("{}: cannot load {}: {message}", fmu.display(), library.display())]
    Library {
        /// The .fmu.
        fmu: PathBuf,
        /// The library.
        library: PathBuf,
        /// What the loader said.
        message: String,
    },
    /// A required FMI function is not exported.
    #[error("{}: required function {symbol} is missing: {message}", library.display())]
    Symbol {
        /// The library.
        library: PathBuf,
        /// The function.
        symbol: &'static str,
        /// What the loader said.
        message: String,
    },
    /// fmi2Instantiate failed.
    #[error("{}: component `{}`: {message}", fmu.display(), crate::text::shorten(component))]
    Instantiate {
        /// The .fmu.
        fmu: PathBuf,
        /// The component.
        component: String,
        /// Why.
        message: String,
    },
}

/// One instance of `fmu` as a [`crate::unit::Unit`]: [`FmuUnit`] (FMI 2.0) or [`Fmi3Unit`];
/// `clock_intervals` are an FMI 3.0 FMU's scheduled clock intervals (empty: its description's).
pub fn instantiate(
    fmu: &std::sync::Arc<Fmu>,
    component: &str,
    verbose: bool,
    clock_intervals: &[crate::rational::Rational],
) -> Result<Box<dyn crate::unit::Unit>, FmuError> {
    Ok(if fmu.model.fmi3.is_some() {
        Box::new(Fmi3Unit::instantiate(
            fmu,
            component,
            verbose,
            clock_intervals,
        )?)
    } else {
        Box::new(FmuUnit::instantiate(fmu, component, verbose)?)
    })
}

/// `binaries/<platform>` folder and library extension of the running platform (FMI 2.0 §2.4).
pub const PLATFORM: (&str, &str) = if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
    ("linux64", "so")
} else if cfg!(all(target_os = "linux", target_arch = "x86")) {
    ("linux32", "so")
} else if cfg!(target_os = "linux") {
    ("aarch64-linux", "so")
} else if cfg!(target_os = "macos") {
    ("darwin64", "dylib")
} else if cfg!(all(target_os = "windows", target_arch = "x86_64")) {
    ("win64", "dll")
} else if cfg!(target_os = "windows") {
    ("win32", "dll")
} else {
    ("linux64", "so")
};

/// `binaries/<platform>` folder of the running platform for FMI 3.0 (FMI 3.0 §2.5.1.4).
pub const PLATFORM3: &str = if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
    "x86_64-linux"
} else if cfg!(all(target_os = "linux", target_arch = "x86")) {
    "x86-linux"
} else if cfg!(target_os = "linux") {
    "aarch64-linux"
} else if cfg!(all(target_os = "macos", target_arch = "aarch64")) {
    "aarch64-darwin"
} else if cfg!(target_os = "macos") {
    "x86_64-darwin"
} else if cfg!(all(target_os = "windows", target_arch = "x86_64")) {
    "x86_64-windows"
} else if cfg!(target_os = "windows") {
    "x86-windows"
} else {
    "x86_64-linux"
};

/// One extracted FMU: its model description, its folder and (once loaded) its library.
pub struct Fmu {
    // Field order is drop order: the library is unloaded before its folder is removed.
    library: Option<Library>,
    library3: Option<Library3>,
    /// The .fmu file.
    pub path: PathBuf,
    /// The .fmu as messages name it: `path`, or `system.ssp!/resources/x.fmu` for an FMU
    /// inside an archive (whose `path` is in a temporary folder).
    pub shown: PathBuf,
    /// Its model description.
    pub model: ModelDescription,
    /// The FMI 3.0 interface it was read for, when chosen (`None`: the description's default).
    pub interface: Option<Interface>,
    dir: Folder,
}

/// Where an FMU is extracted: a folder of its own, or one another process made (`--isolate`).
enum Folder {
    Own(TempDir),
    Shared(PathBuf),
}

impl Folder {
    fn path(&self) -> &Path {
        match self {
            Folder::Own(d) => d.path(),
            Folder::Shared(p) => p,
        }
    }
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.path)
            .field("dir", &self.dir.path())
            .field(
                "loaded",
                &(self.library.is_some() || self.library3.is_some()),
            )
            .finish_non_exhaustive()
    }
}

impl Fmu {
    /// Extracts `path` and reads its model description; checks that the binary for this
    /// platform is present (without loading it).
    pub fn open(path: &Path, limits: &Limits) -> Result<Self, FmuError> {
        Self::open_as(path, path, limits)
    }

    /// [`Fmu::open`], naming the FMU `shown` in messages about its contents.
    pub fn open_as(path: &Path, shown: &Path, limits: &Limits) -> Result<Self, FmuError> {
        Self::open_for(path, shown, limits, None)
    }

    /// [`Fmu::open_as`], an FMI 3.0 FMU read for `interface` (`None`: its default).
    pub fn open_for(
        path: &Path,
        shown: &Path,
        limits: &Limits,
        interface: Option<Interface>,
    ) -> Result<Self, FmuError> {
        let dir = archive::extract(path, limits)?;
        Self::from_folder(path, shown, Folder::Own(dir), interface)
    }

    /// [`Self::open`] of an FMU already extracted to `dir` (by the mrsim process that hosts
    /// this one under `--isolate`), read for `interface`; the folder is not removed here.
    pub fn open_extracted(
        path: &Path,
        dir: &Path,
        interface: Option<Interface>,
    ) -> Result<Self, FmuError> {
        Self::from_folder(path, path, Folder::Shared(dir.to_path_buf()), interface)
    }

    fn from_folder(
        path: &Path,
        shown: &Path,
        dir: Folder,
        interface: Option<Interface>,
    ) -> Result<Self, FmuError> {
        let md_path = model_description::path_in(dir.path());
        if !md_path.is_file() {
            return Err(ModelDescriptionError::Invalid {
                file: shown.to_path_buf(),
                element: "modelDescription.xml".into(),
                message: "the archive has no modelDescription.xml at its root".into(),
            }
            .into());
        }
        // Errors name the .fmu and the file inside it, not the temporary folder.
        let md_shown = shown.join("modelDescription.xml");
        let xml = crate::xml::read_xml_file(&md_path)
            .map_err(|e| ModelDescriptionError::from(e.rename_file(&md_shown)))?;
        let model = ModelDescription::parse_as(&xml, &md_shown, interface)?;
        let fmu = Self {
            library: None,
            library3: None,
            path: path.to_path_buf(),
            shown: shown.to_path_buf(),
            model,
            interface,
            dir,
        };
        fmu.binary_path()?;
        Ok(fmu)
    }

    /// The extraction folder.
    pub fn dir(&self) -> &Path {
        self.dir.path()
    }

    /// `binaries/<platform>/<modelIdentifier>.<ext>`, or an error listing what the FMU has.
    pub fn binary_path(&self) -> Result<PathBuf, FmuError> {
        let (platform, ext) = PLATFORM;
        let platform = if self.model.fmi3.is_some() {
            PLATFORM3
        } else {
            platform
        };
        let rel = format!(
            "binaries/{platform}/{}.{ext}",
            self.model.co_simulation.model_identifier
        );
        let full = self.dir.path().join(&rel);
        if full.is_file() {
            return Ok(full);
        }
        let mut have: Vec<String> = std::fs::read_dir(self.dir.path().join("binaries"))
            .map(|rd| {
                rd.filter_map(|e| e.ok())
                    .map(|e| format!("binaries/{}", e.file_name().to_string_lossy()))
                    .collect()
            })
            .unwrap_or_default();
        have.sort();
        Err(FmuError::MissingBinary {
            fmu: self.shown.clone(),
            binary: rel,
            available: if have.is_empty() {
                "no binaries folder".into()
            } else {
                have.join(", ")
            },
        })
    }

    /// Loads the library (once) and checks every function mrsim calls.
    pub fn load_library(&mut self) -> Result<(), FmuError> {
        if self.library.is_none() && self.library3.is_none() {
            let bin = self.binary_path()?;
            // Errors name the library as a path inside the .fmu, not the temporary folder.
            let shown = self
                .shown
                .join(bin.strip_prefix(self.dir.path()).unwrap_or(&bin));
            let rename = |e| match e {
                FmuError::Library {
                    fmu,
                    library,
                    message,
                } => FmuError::Library {
                    message: message.replace(&*bin.to_string_lossy(), &library.to_string_lossy()),
                    fmu,
                    library,
                },
                FmuError::Symbol {
                    library,
                    symbol,
                    message,
                } => FmuError::Symbol {
                    message: message.replace(&*bin.to_string_lossy(), &library.to_string_lossy()),
                    library,
                    symbol,
                },
                other => other,
            };
            if self.model.fmi3.is_some() {
                self.library3 = Some(Library3::load(&bin, &shown, &self.shown).map_err(rename)?);
            } else {
                self.library = Some(Library::load(&bin, &shown, &self.shown).map_err(rename)?);
            }
        }
        Ok(())
    }

    pub(crate) fn library(&self) -> Option<&Library> {
        self.library.as_ref()
    }

    pub(crate) fn library3(&self) -> Option<&Library3> {
        self.library3.as_ref()
    }

    /// `file://` URI of the resources folder, with a trailing slash, as FMPy passes it.
    pub(crate) fn resource_uri(&self) -> String {
        let dir = self.dir.path().join("resources");
        let dir = dir.canonicalize().unwrap_or(dir);
        let mut uri = String::from("file://");
        for b in dir.to_string_lossy().bytes() {
            if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
                uri.push(b as char);
            } else {
                uri.push_str(&format!("%{b:02X}"));
            }
        }
        if !uri.ends_with('/') {
            uri.push('/');
        }
        uri
    }
}
