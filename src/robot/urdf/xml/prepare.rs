//! Repairs of the text before it is parsed: what roxmltree refuses but URDF readers accept.

use roxmltree::Document;

use super::{Fail, Warnings};

/// The text with what roxmltree refuses but URDF readers accept repaired: a misplaced XML
/// declaration, undeclared namespace prefixes.
pub fn prepare(text: &str, warnings: &mut Warnings) -> Result<String, Fail> {
    let mut text = text.strip_prefix('\u{feff}').unwrap_or(text).to_string();
    let kept = text.trim_end_matches('\0').len();
    if kept < text.len() {
        text.truncate(kept);
        warnings.push("NUL bytes after the end of the XML are ignored".to_string());
    }
    // An XML declaration anywhere but at the very start: blanked out (newlines kept, so
    // line numbers stay right).
    let mut from = 1;
    while let Some(at) = text.get(from..).and_then(|t| t.find("<?xml")) {
        let start = from + at;
        let end = match text[start..].find("?>") {
            Some(e) => start + e + 2,
            None => break,
        };
        let after = text.as_bytes().get(start + 5).copied();
        if after.is_some_and(|c| c.is_ascii_whitespace() || c == b'?') {
            let line = text[..start].matches('\n').count() + 1;
            let blank: String = text[start..end]
                .chars()
                .map(|c| if c == '\n' { '\n' } else { ' ' })
                .collect();
            text.replace_range(start..end, &blank);
            warnings.push(format!(
                "line {line}: the XML declaration is not at the start of the file (a comment or blank line comes first); ignored"
            ));
        }
        from = end;
    }
    // Prefixes used but never declared (xacro's, most often): declared on the root, so the
    // elements that carry them parse and are then ignored.
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    for _ in 0..16 {
        match Document::parse_with_options(&text, options) {
            Err(roxmltree::Error::UnknownNamespace(prefix, pos)) => {
                let Some(root) = root_tag_end(&text) else {
                    break;
                };
                text.insert_str(
                    root,
                    &format!(" xmlns:{prefix}=\"urn:undeclared:{prefix}\""),
                );
                warnings.push(format!(
                    "line {}: the namespace prefix `{prefix}` is used but never declared; its elements are ignored",
                    pos.row
                ));
            }
            _ => break,
        }
    }
    Ok(text)
}

/// Where the root element's name ends (to add attributes after it).
fn root_tag_end(text: &str) -> Option<usize> {
    let mut at = 0;
    while let Some(i) = text[at..].find('<') {
        let start = at + i;
        let rest = &text[start + 1..];
        if rest.starts_with('?') || rest.starts_with('!') {
            at = start + 1;
            continue;
        }
        let len = rest
            .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
            .unwrap_or(rest.len());
        return Some(start + 1 + len);
    }
    None
}
