//! `fmuResourceLocation`: a `file:` URI (RFC 8089) to a local directory.
//!
//! Importers differ in how they spell it: fmpy gives `file:///tmp/x%20y`,
//! some tools `file:/tmp/x y`, others `file://localhost/...`. All are
//! accepted, percent-escapes are decoded (to bytes, so multi-byte UTF-8 and
//! non-UTF-8 Unix paths both work) and raw non-ASCII characters are kept.
//! A plain absolute path without scheme is accepted too, undecoded, because
//! some older importers pass one.

use std::borrow::Cow;
use std::path::{Path, PathBuf};

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Decode `%XX` escapes into bytes; a malformed escape is an error.
pub fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hi = b.get(i + 1).copied().and_then(hex);
            let lo = b.get(i + 2).copied().and_then(hex);
            match (hi, lo) {
                (Some(h), Some(l)) => out.push(h * 16 + l),
                _ => {
                    let end = (i + 3).min(b.len());
                    return Err(format!(
                        "malformed percent-escape '{}' at byte {i}; a '%' must be followed by two hex digits (write %25 for '%')",
                        String::from_utf8_lossy(&b[i..end])
                    ));
                }
            }
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// Percent-encode a path for a `file:` URI, the inverse of
/// [`percent_decode`]: RFC 3986 unreserved characters and '/' are kept,
/// every other byte becomes `%XX`. The tests and the fuzz target build their
/// resource locations with it.
pub fn percent_encode_path(path: &Path) -> String {
    let mut s = String::new();
    for &b in path_bytes(path).iter() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

#[cfg(unix)]
fn path_bytes(p: &Path) -> Cow<'_, [u8]> {
    use std::os::unix::ffi::OsStrExt;
    Cow::Borrowed(p.as_os_str().as_bytes())
}

#[cfg(not(unix))]
fn path_bytes(p: &Path) -> Cow<'_, [u8]> {
    match p.to_string_lossy() {
        Cow::Borrowed(s) => Cow::Borrowed(s.as_bytes()),
        Cow::Owned(s) => Cow::Owned(s.into_bytes()),
    }
}

#[cfg(unix)]
fn bytes_to_path(b: Vec<u8>) -> Result<PathBuf, String> {
    use std::os::unix::ffi::OsStringExt;
    Ok(PathBuf::from(std::ffi::OsString::from_vec(b)))
}

#[cfg(not(unix))]
fn bytes_to_path(b: Vec<u8>) -> Result<PathBuf, String> {
    let s = String::from_utf8(b).map_err(|_| "decoded path is not valid UTF-8".to_string())?;
    // file:///C:/dir decodes to "/C:/dir"; Windows wants "C:/dir".
    let bytes = s.as_bytes();
    let s = if bytes.len() >= 3
        && bytes[0] == b'/'
        && bytes[1].is_ascii_alphabetic()
        && bytes[2] == b':'
    {
        s[1..].to_string()
    } else {
        s
    };
    Ok(PathBuf::from(s))
}

/// True if `s` starts with a URI scheme (`letter *(letter/digit/+/-/.) ":"`)
/// of two or more characters (one letter would be a Windows drive).
fn has_scheme(s: &str) -> bool {
    match s.find(':') {
        Some(n) if n >= 2 => {
            let sch = &s.as_bytes()[..n];
            sch[0].is_ascii_alphabetic()
                && sch
                    .iter()
                    .all(|c| c.is_ascii_alphanumeric() || b"+-.".contains(c))
        }
        _ => false,
    }
}

/// The local directory a resource location names.
pub fn resource_dir(location: &str) -> Result<PathBuf, String> {
    let head = location.get(..5).unwrap_or("");
    if head.eq_ignore_ascii_case("file:") {
        let rest = &location[5..];
        let path = if let Some(after) = rest.strip_prefix("//") {
            let host_end = after.find('/').unwrap_or(after.len());
            let host = &after[..host_end];
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(format!(
                    "resource location '{location}' names host '{host}'; only local files are supported (file:///path)"
                ));
            }
            &after[host_end..]
        } else {
            rest
        };
        if !path.starts_with('/') {
            return Err(format!(
                "resource location '{location}' is not an absolute file URI; expected file:///path or file:/path"
            ));
        }
        let bytes =
            percent_decode(path).map_err(|e| format!("resource location '{location}': {e}"))?;
        bytes_to_path(bytes).map_err(|e| format!("resource location '{location}': {e}"))
    } else if has_scheme(location) {
        Err(format!(
            "resource location '{location}' is not a file: URI; only local files are supported"
        ))
    } else {
        let p = PathBuf::from(location);
        if p.is_absolute() {
            Ok(p)
        } else {
            Err(format!(
                "resource location '{location}' is neither a file: URI nor an absolute path"
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings_agree() {
        let want = PathBuf::from("/tmp/a b/ü%/res");
        for uri in [
            "file:/tmp/a%20b/%C3%BC%25/res",
            "file:///tmp/a%20b/%C3%BC%25/res",
            "file://localhost/tmp/a%20b/%C3%BC%25/res",
            "FILE://LOCALHOST/tmp/a%20b/%c3%bc%25/res",
            "file:///tmp/a b/ü%25/res",
        ] {
            assert_eq!(resource_dir(uri).unwrap(), want, "{uri}");
        }
        assert_eq!(resource_dir("/tmp/a b/ü%/res").unwrap(), want);
    }

    #[test]
    fn bad_locations_named() {
        for (uri, needle) in [
            ("file://server/share/x", "host 'server'"),
            ("http://example.com/x", "not a file: URI"),
            ("file:relative/x", "not an absolute"),
            ("file:///tmp/100%", "malformed percent-escape"),
            ("file:///tmp/%zz", "malformed percent-escape"),
            ("relative/dir", "neither"),
        ] {
            let e = resource_dir(uri).unwrap_err();
            assert!(e.contains(needle) && e.contains(uri), "{uri}: {e}");
        }
    }

    #[test]
    fn encoding_round_trips() {
        let p = PathBuf::from("/tmp/a b/ü%/r-e._s~");
        let enc = percent_encode_path(&p);
        assert_eq!(enc, "/tmp/a%20b/%C3%BC%25/r-e._s~");
        assert_eq!(resource_dir(&format!("file://{enc}")).unwrap(), p);
    }

    #[cfg(unix)]
    #[test]
    fn non_utf8_bytes_survive() {
        use std::os::unix::ffi::OsStrExt;
        let p = resource_dir("file:///tmp/%FF").unwrap();
        assert_eq!(p.as_os_str().as_bytes(), b"/tmp/\xff");
    }
}
