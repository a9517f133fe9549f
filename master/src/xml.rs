//! The XML reading every mrsim reader shares (modelDescription.xml, .ssd, .ssv): a size limit,
//! a depth guard, UTF-8, and serde-xml-rs with the settings they need.

use std::path::{Path, PathBuf};

use serde::Deserialize;

/// A file that could not be read as XML.
#[derive(Debug, thiserror::Error)]
pub enum XmlError {
    /// The file could not be read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// Not well-formed XML, or over a size or depth limit.
    #[error("{}: malformed XML: {message}", file.display())]
    Malformed {
        /// The XML file.
        file: PathBuf,
        /// What the reader said.
        message: String,
    },
}

impl XmlError {
    /// The same error naming `shown` instead of the file actually read (a temporary path).
    pub(crate) fn rename_file(self, shown: &Path) -> Self {
        match self {
            Self::Io { source, .. } => Self::Io {
                path: shown.to_path_buf(),
                source,
            },
            Self::Malformed { message, .. } => Self::Malformed {
                file: shown.to_path_buf(),
                message,
            },
        }
    }
}

/// Largest modelDescription.xml / .ssd / .ssv mrsim reads.
pub(crate) const MAX_XML_BYTES: u64 = 64 << 20;
/// Deepest element nesting accepted (the formats need fewer than 10; deep nesting makes the
/// XML reader slow, up to minutes).
pub(crate) const MAX_XML_DEPTH: usize = 64;

/// Reads an XML file with the size limit: a regular file only, read through a bounded reader
/// (crate::input).
pub(crate) fn read_xml_file(path: &Path) -> Result<String, XmlError> {
    let bytes = crate::input::read_bounded(path, MAX_XML_BYTES).map_err(|e| match e {
        crate::input::InputError::Io(source) => XmlError::Io {
            path: path.to_path_buf(),
            source,
        },
        other => XmlError::Malformed {
            file: path.to_path_buf(),
            message: other.to_string(),
        },
    })?;
    String::from_utf8(bytes).map_err(|e| XmlError::Malformed {
        file: path.to_path_buf(),
        message: format!("not UTF-8: {e}"),
    })
}

/// serde_xml_rs with the settings every mrsim reader needs, after a DTD and depth check.
/// Elements of one name may be interleaved with others (`overlapping_sequences`), which makes
/// the reader buffer every sibling of a sequence: see [`parse_xml_in_order`].
pub(crate) fn parse_xml<T: for<'de> Deserialize<'de>>(
    xml: &str,
    file: &Path,
) -> Result<T, XmlError> {
    parse_with(xml, file, true)
}

/// [`parse_xml`] for formats whose repeated elements come in one run (modelDescription.xml:
/// every ScalarVariable inside ModelVariables): the reader then streams instead of
/// buffering each sequence, so memory stays a small multiple of the file (issue 18).
pub(crate) fn parse_xml_in_order<T: for<'de> Deserialize<'de>>(
    xml: &str,
    file: &Path,
) -> Result<T, XmlError> {
    parse_with(xml, file, false)
}

fn parse_with<T: for<'de> Deserialize<'de>>(
    xml: &str,
    file: &Path,
    overlapping: bool,
) -> Result<T, XmlError> {
    let err = |message: String| XmlError::Malformed {
        file: file.to_path_buf(),
        message,
    };
    let scan = scan(xml);
    if let Some(line) = scan.declaration_line {
        return Err(err(format!(
            "line {line}: a document type declaration (<!DOCTYPE or <!ENTITY) is refused: \
             mrsim reads no DTD, so entities cannot expand"
        )));
    }
    let depth = scan.max_depth;
    if depth > MAX_XML_DEPTH {
        return Err(err(format!(
            "elements nested {depth} deep, more than the limit of {MAX_XML_DEPTH}"
        )));
    }
    serde_xml_rs::SerdeXml::new()
        .overlapping_sequences(overlapping)
        .from_str(xml)
        .map_err(|e| err(crate::text::shorten(&e.to_string())))
}

/// What the linear pre-scan found.
struct Scan {
    /// Upper bound of the element nesting depth.
    max_depth: usize,
    /// Line (from 1) of the first `<!DOCTYPE`-like declaration outside comments and CDATA.
    declaration_line: Option<usize>,
}

fn scan(xml: &str) -> Scan {
    let (max_depth, at) = scan_bytes(xml.as_bytes());
    Scan {
        max_depth,
        declaration_line: at
            .map(|i| 1 + xml.as_bytes()[..i].iter().filter(|&&c| c == b'\n').count()),
    }
}

#[cfg(test)]
fn max_depth(xml: &str) -> usize {
    scan_bytes(xml.as_bytes()).0
}

/// Upper bound of the element nesting depth and the offset of the first `<!` declaration
/// (DOCTYPE, ENTITY, ...), by a linear scan (comments, CDATA, processing instructions and
/// quoted attribute values are skipped). Only a guard: the XML reader does the real parsing.
fn scan_bytes(b: &[u8]) -> (usize, Option<usize>) {
    let (mut i, mut depth, mut max) = (0usize, 0usize, 0usize);
    let mut declaration = None;
    let find = |from: usize, pat: &[u8]| -> usize {
        b.get(from..)
            .and_then(|s| s.windows(pat.len()).position(|w| w == pat))
            .map_or(b.len(), |p| from + p + pat.len())
    };
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = find(i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = find(i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = find(i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            declaration = declaration.or(Some(i));
            i = find(i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = find(i + 2, b">");
        } else {
            // Start tag: find its end outside quotes; `/>` closes it at once.
            let mut j = i + 1;
            let mut quote = None;
            let mut self_closing = false;
            while j < b.len() {
                let c = b[j];
                match quote {
                    Some(q) if c == q => quote = None,
                    Some(_) => {}
                    None if c == b'"' || c == b'\'' => quote = Some(c),
                    None if c == b'>' => {
                        self_closing = j > i && b[j - 1] == b'/';
                        break;
                    }
                    None => {}
                }
                j += 1;
            }
            if !self_closing {
                depth += 1;
                max = max.max(depth);
            }
            i = j + 1;
        }
    }
    (max, declaration)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    struct Any {}

    #[test]
    fn depth_guard() {
        assert_eq!(max_depth("<a><b/><c x='>'><d></d></c></a>"), 3);
        assert_eq!(max_depth("<?xml version='1.0'?><!-- <x><y> --><a/>"), 0);
        let deep = format!("{}{}", "<a>".repeat(1000), "</a>".repeat(1000));
        assert!(parse_xml::<Any>(&deep, Path::new("m.xml")).is_err());
    }

    #[test]
    fn dtds_are_refused_with_their_line() {
        let xml = "<?xml version='1.0'?>\n<!-- <!DOCTYPE in a comment> -->\n<!DOCTYPE a [<!ENTITY x 'y'>]>\n<a>&x;</a>";
        let e = parse_xml::<Any>(xml, Path::new("m.xml"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("m.xml") && e.contains("line 3") && e.contains("DOCTYPE"),
            "{e}"
        );
        assert!(parse_xml::<Any>("<a><![CDATA[<!DOCTYPE]]></a>", Path::new("m.xml")).is_ok());
    }
}
