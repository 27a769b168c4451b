//! Input that never reads without bound: a size cap, text only (no NUL byte, valid UTF-8, checked
//! block by block), a byte-order mark dropped.

use std::fs::File;
use std::io::Read;
use std::path::Path;

use super::write::io_error;
use crate::error::{Error, Result};
use crate::tol::MAX_INPUT_BYTES;

/// `text` without a leading UTF-8 byte-order mark (some editors write one; it is not part of any
/// ikpath format).
pub fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Reads a text input file whole, with the cap [`MAX_INPUT_BYTES`]: a regular file larger than
/// the cap is refused before reading; any other file (a device, a pipe) is read in blocks and
/// refused as soon as it exceeds the cap, holds a NUL byte, or holds bytes that are not UTF-8. A
/// leading byte-order mark is dropped ([`strip_bom`]).
///
/// # Errors
/// [`Error::Io`] naming `path` when it cannot be opened or read; [`Error::InputFile`] naming `path`
/// (and the line, for NUL bytes and invalid UTF-8) for a file over the cap or one that is not
/// UTF-8 text.
///
/// # Complexity
/// `O(size)` time and memory, size at most [`MAX_INPUT_BYTES`].
pub fn read_text(path: impl AsRef<Path>) -> Result<String> {
    read_text_capped(path.as_ref(), MAX_INPUT_BYTES)
}

/// [`read_text`] with another cap (tests use a small one).
fn read_text_capped(path: &Path, cap: u64) -> Result<String> {
    let mut f = File::open(path).map_err(|e| io_error(path, e))?;
    let too_big = |size: String| Error::InputFile {
        path: path.display().to_string(),
        message: format!("{size} bytes: larger than the {cap} bytes an input file may have (tol::MAX_INPUT_BYTES)"),
    };
    let meta = f.metadata().map_err(|e| io_error(path, e))?;
    if meta.is_file() && meta.len() > cap {
        return Err(too_big(meta.len().to_string()));
    }
    if meta.is_dir() {
        return Err(Error::InputFile {
            path: path.display().to_string(),
            message: "is a folder, not a file".into(),
        });
    }
    let mut buf: Vec<u8> = Vec::with_capacity(if meta.is_file() { meta.len() as usize } else { 1 << 16 });
    let mut checked = 0; // bytes before this offset are known to be valid UTF-8 without NUL
    let mut block = vec![0u8; 1 << 16];
    loop {
        let n = match f.read(&mut block) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(io_error(path, e)),
        };
        if buf.len() as u64 + n as u64 > cap {
            return Err(too_big(format!("more than {cap}")));
        }
        buf.extend_from_slice(&block[..n]);
        checked = check_text(path, &buf, checked)?;
    }
    if checked != buf.len() {
        // Only an incomplete UTF-8 sequence at the very end can be left unchecked.
        return Err(not_text(path, &buf, checked, "ends inside a UTF-8 sequence"));
    }
    let text = String::from_utf8(buf)
        .map_err(|e| not_text(path, e.as_bytes(), e.utf8_error().valid_up_to(), "is not UTF-8"))?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

/// Checks `buf[from..]` for NUL bytes and invalid UTF-8; returns how far the buffer is known good
/// (an incomplete sequence at the end is left for the next block).
fn check_text(path: &Path, buf: &[u8], from: usize) -> Result<usize> {
    if let Some(i) = buf[from..].iter().position(|&b| b == 0) {
        return Err(not_text(path, buf, from + i, "holds a NUL byte: not a text file"));
    }
    match std::str::from_utf8(&buf[from..]) {
        Ok(_) => Ok(buf.len()),
        Err(e) if e.error_len().is_none() => Ok(from + e.valid_up_to()),
        Err(e) => Err(not_text(path, buf, from + e.valid_up_to(), "is not UTF-8 text")),
    }
}

fn not_text(path: &Path, buf: &[u8], at: usize, what: &str) -> Error {
    let line = buf[..at.min(buf.len())].iter().filter(|&&b| b == b'\n').count() + 1;
    Error::InputFile {
        path: path.display().to_string(),
        message: format!("line {line} (byte {}) {what}", at + 1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("ikpath-fsio-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn cap_refuses_a_big_file_before_reading_and_a_stream_at_the_cap() {
        let d = scratch("cap");
        let f = d.join("big.csv");
        std::fs::write(&f, "x".repeat(100)).unwrap();
        let e = read_text_capped(&f, 99).unwrap_err().to_string();
        assert!(e.contains("100 bytes") && e.contains("MAX_INPUT_BYTES"), "{e}");
        assert_eq!(read_text_capped(&f, 100).unwrap().len(), 100);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn utf8_split_across_blocks_is_accepted_and_bad_bytes_are_named() {
        let d = scratch("utf8");
        let f = d.join("t.txt");
        // 'é' straddles the 64 KiB block boundary.
        let mut text = "a".repeat((1 << 16) - 1);
        text.push('é');
        text.push('\n');
        std::fs::write(&f, &text).unwrap();
        assert_eq!(read_text(&f).unwrap(), text);
        std::fs::write(&f, b"ok\nbad \xff\n").unwrap();
        let e = read_text(&f).unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("not UTF-8"), "{e}");
        std::fs::write(&f, b"ok\n\xc3").unwrap();
        assert!(read_text(&f).unwrap_err().to_string().contains("UTF-8"));
        std::fs::remove_dir_all(&d).unwrap();
    }
}

#[cfg(test)]
mod doc_examples {
    #[test]
    fn strip_bom_16() {
        assert_eq!(super::strip_bom("\u{feff}x,y"), "x,y");
        assert_eq!(super::strip_bom("x,y"), "x,y");
    }
    #[test]
    fn read_text_38() {
        let f = std::env::temp_dir().join(format!("ikpath-doc-read-text-{}.csv", std::process::id()));
        std::fs::write(&f, "\u{feff}x,y\n").unwrap();
        assert_eq!(super::read_text(&f).unwrap(), "x,y\n");
        #[cfg(target_os = "linux")]
        assert!(super::read_text("/dev/zero").unwrap_err().to_string().contains("NUL"));
        std::fs::remove_file(&f).unwrap();
    }
}
