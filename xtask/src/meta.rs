//! The workspace as `cargo metadata` sees it: members, their targets, the target dir.
//!
//! A small JSON reader is enough for this one trusted input, and keeps serde out of xtask.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, anyhow, bail};

pub struct Metadata {
    pub target_dir: PathBuf,
    pub packages: Vec<Package>,
}

pub struct Package {
    pub name: String,
    /// The folder holding the package's Cargo.toml.
    pub dir: PathBuf,
    pub targets: Vec<Target>,
}

pub struct Target {
    pub name: String,
    pub kinds: Vec<String>,
    /// `crate-type` of a lib target ("cdylib", "rlib", "lib", ...).
    pub crate_types: Vec<String>,
}

impl Package {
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
    pub fn read(cargo: &OsStr, root: &Path) -> Result<Metadata> {
        let mut cmd = Command::new(cargo);
        cmd.args(["metadata", "--no-deps", "--format-version", "1"])
            .current_dir(root);
        let line = crate::util::shown(&cmd);
        let out = cmd
            .output()
            .with_context(|| format!("cannot start `{line}`"))?;
        if !out.status.success() {
            bail!(
                "`{line}` failed:\n{}",
                String::from_utf8_lossy(&out.stderr).trim_end()
            );
        }
        let text = String::from_utf8(out.stdout).context("cargo metadata printed non-UTF-8")?;
        Metadata::parse(&text).context("cannot read the output of `cargo metadata`")
    }

    fn parse(text: &str) -> Result<Metadata> {
        let json = Parser {
            s: text.as_bytes(),
            i: 0,
        }
        .document()?;
        let target_dir = PathBuf::from(json.get("target_directory")?.str()?);
        let mut packages = Vec::new();
        for p in json.get("packages")?.arr()? {
            let manifest = PathBuf::from(p.get("manifest_path")?.str()?);
            let dir = manifest.parent().map(Path::to_path_buf).unwrap_or_default();
            let mut targets = Vec::new();
            for t in p.get("targets")?.arr()? {
                let strings = |key| -> Result<Vec<String>> {
                    t.get(key)?
                        .arr()?
                        .iter()
                        .map(|k| k.str().map(String::from))
                        .collect()
                };
                targets.push(Target {
                    name: t.get("name")?.str()?.to_string(),
                    kinds: strings("kind")?,
                    crate_types: strings("crate_types")?,
                });
            }
            packages.push(Package {
                name: p.get("name")?.str()?.to_string(),
                dir,
                targets,
            });
        }
        Ok(Metadata {
            target_dir,
            packages,
        })
    }
}

#[derive(Debug, PartialEq)]
enum Json {
    Null,
    Bool(bool),
    Num(f64),
    Str(String),
    Arr(Vec<Json>),
    Obj(Vec<(String, Json)>),
}

impl Json {
    fn get(&self, key: &str) -> Result<&Json> {
        match self {
            Json::Obj(fields) => fields.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
        .ok_or_else(|| anyhow!("missing field `{key}`"))
    }
    fn str(&self) -> Result<&str> {
        if let Json::Str(s) = self {
            Ok(s)
        } else {
            bail!("expected a string, found {self:?}")
        }
    }
    fn arr(&self) -> Result<&[Json]> {
        if let Json::Arr(a) = self {
            Ok(a)
        } else {
            bail!("expected an array, found {self:?}")
        }
    }
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
}

impl Parser<'_> {
    fn document(mut self) -> Result<Json> {
        let v = self.value()?;
        self.ws();
        if self.i != self.s.len() {
            bail!("trailing characters at byte {}", self.i);
        }
        Ok(v)
    }

    fn ws(&mut self) {
        while self.s.get(self.i).is_some_and(|c| c.is_ascii_whitespace()) {
            self.i += 1;
        }
    }

    fn eat(&mut self, c: u8) -> bool {
        self.ws();
        let hit = self.s.get(self.i) == Some(&c);
        self.i += usize::from(hit);
        hit
    }

    fn expect(&mut self, c: u8) -> Result<()> {
        if !self.eat(c) {
            bail!("expected `{}` at byte {}", c as char, self.i);
        }
        Ok(())
    }

    fn value(&mut self) -> Result<Json> {
        self.ws();
        let rest = &self.s[self.i..];
        for (word, v) in [
            ("null", Json::Null),
            ("true", Json::Bool(true)),
            ("false", Json::Bool(false)),
        ] {
            if rest.starts_with(word.as_bytes()) {
                self.i += word.len();
                return Ok(v);
            }
        }
        match rest.first() {
            Some(b'"') => Ok(Json::Str(self.string()?)),
            Some(b'[') => {
                self.i += 1;
                let mut items = Vec::new();
                if !self.eat(b']') {
                    loop {
                        items.push(self.value()?);
                        if self.eat(b']') {
                            break;
                        }
                        self.expect(b',')?;
                    }
                }
                Ok(Json::Arr(items))
            }
            Some(b'{') => {
                self.i += 1;
                let mut fields = Vec::new();
                if !self.eat(b'}') {
                    loop {
                        self.ws();
                        let key = self.string()?;
                        self.expect(b':')?;
                        fields.push((key, self.value()?));
                        if self.eat(b'}') {
                            break;
                        }
                        self.expect(b',')?;
                    }
                }
                Ok(Json::Obj(fields))
            }
            _ => {
                let n = rest
                    .iter()
                    .take_while(|c| matches!(c, b'-' | b'+' | b'.' | b'e' | b'E' | b'0'..=b'9'))
                    .count();
                let text = std::str::from_utf8(&rest[..n]).unwrap_or_default();
                let num = text
                    .parse()
                    .map_err(|_| anyhow!("unexpected input at byte {}", self.i))?;
                self.i += n;
                Ok(Json::Num(num))
            }
        }
    }

    fn string(&mut self) -> Result<String> {
        if self.s.get(self.i) != Some(&b'"') {
            bail!("expected a string at byte {}", self.i);
        }
        self.i += 1;
        let mut out = Vec::new();
        loop {
            let c = *self
                .s
                .get(self.i)
                .ok_or_else(|| anyhow!("unterminated string"))?;
            self.i += 1;
            match c {
                b'"' => return String::from_utf8(out).context("string is not UTF-8"),
                b'\\' => {
                    let e = *self
                        .s
                        .get(self.i)
                        .ok_or_else(|| anyhow!("unterminated string"))?;
                    self.i += 1;
                    let ch = match e {
                        b'"' | b'\\' | b'/' => e as char,
                        b'b' => '\u{8}',
                        b'f' => '\u{c}',
                        b'n' => '\n',
                        b'r' => '\r',
                        b't' => '\t',
                        b'u' => self.unicode()?,
                        _ => bail!("bad escape `\\{}` at byte {}", e as char, self.i),
                    };
                    out.extend_from_slice(ch.encode_utf8(&mut [0; 4]).as_bytes());
                }
                _ => out.push(c),
            }
        }
    }

    /// The code point of `\uXXXX`, joining a UTF-16 surrogate pair when one follows.
    fn unicode(&mut self) -> Result<char> {
        let hi = self.hex4()?;
        let code = if (0xD800..0xDC00).contains(&hi) && self.s[self.i..].starts_with(b"\\u") {
            self.i += 2;
            let lo = self.hex4()?;
            0x10000 + ((hi - 0xD800) << 10) + (lo.wrapping_sub(0xDC00) & 0x3FF)
        } else {
            hi
        };
        char::from_u32(code).ok_or_else(|| anyhow!("bad \\u escape before byte {}", self.i))
    }

    fn hex4(&mut self) -> Result<u32> {
        let digits = self
            .s
            .get(self.i..self.i + 4)
            .and_then(|d| std::str::from_utf8(d).ok());
        let v = digits.and_then(|d| u32::from_str_radix(d, 16).ok());
        self.i += 4;
        v.ok_or_else(|| anyhow!("bad \\u escape before byte {}", self.i))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Json {
        Parser {
            s: s.as_bytes(),
            i: 0,
        }
        .document()
        .unwrap()
    }

    #[test]
    fn reads_values_and_escapes() {
        let v = parse(r#" {"a": [1, -2.5e1, true, null], "b": "x\"\u00e9\ud83d\ude00\n"} "#);
        assert_eq!(v.get("a").unwrap().arr().unwrap()[1], Json::Num(-25.0));
        assert_eq!(v.get("b").unwrap().str().unwrap(), "x\"é😀\n");
        assert!(Parser { s: b"[1,]", i: 0 }.document().is_err());
        assert!(Parser { s: b"{} x", i: 0 }.document().is_err());
    }

    #[test]
    fn reads_cargo_metadata_shape() {
        let text = r#"{"packages":[{"name":"first_order","manifest_path":"/w/fmus/first_order/Cargo.toml",
            "targets":[{"kind":["cdylib","rlib"],"crate_types":["cdylib","rlib"],"name":"first_order"}]},
            {"name":"fmu-kit","manifest_path":"/w/fmus/kit/Cargo.toml",
            "targets":[{"kind":["lib"],"crate_types":["lib"],"name":"fmu_kit"}]}],"target_directory":"/w/target"}"#;
        let m = Metadata::parse(text).unwrap();
        assert_eq!(m.target_dir, PathBuf::from("/w/target"));
        assert_eq!(m.packages[0].dir, PathBuf::from("/w/fmus/first_order"));
        assert_eq!(m.packages[0].target("cdylib").unwrap().name, "first_order");
        assert!(m.packages[0].target("bin").is_none());
        let cdylib = |i: usize| m.packages[i].target_of_crate_type("cdylib");
        assert_eq!(cdylib(0).unwrap().name, "first_order");
        assert!(cdylib(1).is_none());
    }
}
