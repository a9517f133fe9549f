//! Text from users and FMUs made safe to print (issue 18, items 8 and 10): control characters
//! escaped so that no name or log message can forge a line, and long strings shortened.

use std::fmt::Write as _;

/// Longest user or FMU string echoed whole in a message, in characters.
pub const MAX_ECHO_CHARS: usize = 200;

/// Longest line mrsim prints on stderr, in characters (a last resort after [`shorten`]).
pub const MAX_LINE_CHARS: usize = 4000;

/// `s` if it has at most [`MAX_ECHO_CHARS`] characters, else its start, an ellipsis and its
/// length in bytes: `abc… (61234567 bytes)`.
pub fn shorten(s: &str) -> String {
    shorten_to(s, MAX_ECHO_CHARS)
}

/// [`shorten`] with another limit.
pub fn shorten_to(s: &str, max_chars: usize) -> String {
    match s.char_indices().nth(max_chars) {
        None => s.to_string(),
        Some((end, _)) => format!("{}… ({} bytes)", &s[..end], s.len()),
    }
}

/// Whether `c` is escaped by [`escape_control`]: C0 and C1 controls, DEL, and the Unicode
/// bidirectional overrides and isolates (which reorder what a terminal shows).
fn needs_escape(c: char) -> bool {
    c.is_control() || matches!(c, '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}')
}

/// `s` with control characters written as `\n`, `\r`, `\t`, `\e` or `\u{..}` (for people
/// to read, not to parse back: existing backslashes are left as they are).
pub fn escape_control(s: &str) -> String {
    if !s.chars().any(needs_escape) {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match c {
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '\u{1b}' => out.push_str("\\e"),
            c if needs_escape(c) => {
                let _ = write!(out, "\\u{{{:x}}}", c as u32);
            }
            c => out.push(c),
        }
    }
    out
}

/// A line ready for stderr: control characters escaped, at most [`MAX_LINE_CHARS`] characters
/// (the head and the tail kept, so the file named first and the hint at the end both stay).
pub fn printable_line(s: &str) -> String {
    let s = escape_control(s);
    let n = s.chars().count();
    if n <= MAX_LINE_CHARS {
        return s;
    }
    let head_end = s
        .char_indices()
        .nth(MAX_LINE_CHARS / 2)
        .map_or(s.len(), |(i, _)| i);
    let tail_start = s
        .char_indices()
        .nth(n - MAX_LINE_CHARS / 4)
        .map_or(s.len(), |(i, _)| i);
    format!(
        "{} … ({} bytes cut) … {}",
        &s[..head_end],
        tail_start - head_end,
        &s[tail_start..]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shortens_with_the_length() {
        assert_eq!(shorten("abc"), "abc");
        let long = "é".repeat(300);
        let s = shorten(&long);
        assert!(s.starts_with(&"é".repeat(MAX_ECHO_CHARS)));
        assert!(s.ends_with("… (600 bytes)"), "{s}");
    }

    #[test]
    fn escapes_controls_and_bidi() {
        assert_eq!(
            escape_control("a\nmrsim: error: x\r\u{1b}[31m\u{202E}b\u{85}"),
            "a\\nmrsim: error: x\\r\\e[31m\\u{202e}b\\u{85}"
        );
        assert_eq!(escape_control("plain ünïcode"), "plain ünïcode");
    }

    #[test]
    fn lines_are_capped_keeping_both_ends() {
        let line = format!("head {} tail", "x".repeat(100_000));
        let p = printable_line(&line);
        assert!(p.chars().count() < MAX_LINE_CHARS + 100);
        assert!(p.starts_with("head ") && p.ends_with(" tail"));
        assert!(p.contains("bytes cut"));
    }
}
