//! File input and output that never loses data and never reads without bound.
//!
//! - **Output** ([`write_atomic`], [`write_file`]): every output file of ikpath (paths, plans,
//!   trajectories, survey shards, CSV, JSON, SVG, report files) is written to a temporary file in the
//!   target's own folder, flushed, synced to disk and renamed over the target. A rename within one
//!   file system is atomic, so a reader (or the next run after a full disk, an interrupt or a crash)
//!   finds either the old file whole or the new file whole, never a truncated mix; a failed write
//!   removes its temporary file and leaves the target as it was.
//! - **Folders** ([`replace_dir`]): a report folder is built beside its target and swapped in (see
//!   there for the one rename window); folders are marked with a manifest naming the command that
//!   wrote them, and a folder holding another command's output is never replaced.
//! - **Input** ([`read_text`]): every input file is read with a size cap
//!   ([`crate::limits::MAX_INPUT_BYTES`]); a NUL byte or invalid UTF-8 stops the read at once (so
//!   `/dev/zero` is refused after its first block); a UTF-8 byte-order mark is dropped.
//! - **Outputs are not inputs** ([`check_not_input`], [`check_dir_holds_no_input`]): an output
//!   path that names an input file (after resolving links, or the same file by another name) is
//!   refused before anything is computed.

use std::fs::File;
use std::io::{BufWriter, Read, Write};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::limits::MAX_INPUT_BYTES;

mod dir;

pub use dir::{folder_owner, replace_dir, replace_dir_check, FolderOwner, MANIFEST};

fn io_error(path: &Path, cause: std::io::Error) -> Error {
    Error::Io {
        path: path.display().to_string(),
        cause,
    }
}

/// The folder a file lives in, `.` for a bare file name.
fn parent_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// The target a write goes to: a symbolic link is followed (the link stays a link and its target
/// gets the new content), anything else is written as named.
fn resolve_target(path: &Path) -> PathBuf {
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()),
        _ => path.to_path_buf(),
    }
}

/// A temporary file in `dir`, named after `target` (`.NAME.XXXXXX.tmp`), readable as a normal output
/// file would be (mode `0666` less the umask; tempfile's default is `0600`).
fn temp_beside(dir: &Path, target: &Path) -> std::io::Result<tempfile::NamedTempFile> {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let prefix = format!(".{name}.");
    let mut b = tempfile::Builder::new();
    b.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(0o666));
    }
    b.tempfile_in(dir)
}

/// Writes `path` atomically: `write` fills a buffered temporary file in the same folder, which is
/// then flushed, synced (`fsync` of its data) and renamed over `path`. If `write` fails, or the
/// disk fills, or the process is interrupted, `path` keeps its old content (or stays absent) and
/// the temporary file is removed (after a kill it may remain, hidden, as `.NAME.XXXXXX.tmp`). A
/// symbolic link at `path` is followed.
///
/// # Errors
/// [`Error::Io`] naming `path` when the folder does not exist or is not writable, when `write`
/// returns an error (its cause is kept), or when flushing, syncing or renaming fails.
///
/// # Complexity
/// The writes of `write`, one `fsync` and one rename.
///
/// # Example
/// ```
/// use std::io::Write;
/// let dir = std::env::temp_dir().join(format!("ikpath-doc-fsio-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let f = dir.join("table.csv");
/// ikpath::fsio::write_atomic(&f, |w| writeln!(w, "a,b\n1,2")).unwrap();
/// assert_eq!(std::fs::read_to_string(&f).unwrap(), "a,b\n1,2\n");
/// // A failing writer leaves the old content in place.
/// let e = ikpath::fsio::write_atomic(&f, |w| {
///     w.write_all(b"half")?;
///     Err(std::io::Error::other("disk full"))
/// });
/// assert!(e.is_err());
/// assert_eq!(std::fs::read_to_string(&f).unwrap(), "a,b\n1,2\n");
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn write_atomic<F>(path: impl AsRef<Path>, write: F) -> Result<()>
where
    F: FnOnce(&mut dyn Write) -> std::io::Result<()>,
{
    write_atomic_impl(path.as_ref(), true, write)
}

/// [`write_file`] without the `fsync`, for the files of a folder that [`replace_dir`] swaps in
/// whole: the folder becomes visible only after every file in it is complete, and a report of a
/// hundred files would spend about a second in `fsync` alone.
#[cfg(feature = "report")]
pub(crate) fn write_file_unsynced(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic_impl(path, false, |w| w.write_all(bytes))
}

fn write_atomic_impl<F>(named: &Path, sync: bool, write: F) -> Result<()>
where
    F: FnOnce(&mut dyn Write) -> std::io::Result<()>,
{
    let target = resolve_target(named);
    let err = |cause| io_error(named, cause);
    let tmp = temp_beside(parent_of(&target), &target).map_err(err)?;
    if let Ok(m) = std::fs::metadata(&target) {
        // Replacing a file keeps its permissions.
        tmp.as_file().set_permissions(m.permissions()).map_err(err)?;
    }
    let mut w = BufWriter::new(tmp);
    write(&mut w).map_err(err)?;
    let tmp = w.into_inner().map_err(|e| err(e.into_error()))?;
    if sync {
        tmp.as_file().sync_data().map_err(err)?;
    }
    tmp.persist(&target).map_err(|e| err(e.error))?;
    Ok(())
}

/// Writes `bytes` to `path` atomically ([`write_atomic`]).
///
/// # Errors
/// As [`write_atomic`].
///
/// # Example
/// ```
/// let f = std::env::temp_dir().join(format!("ikpath-doc-write-file-{}.txt", std::process::id()));
/// ikpath::fsio::write_file(&f, b"hello\n").unwrap();
/// assert_eq!(std::fs::read(&f).unwrap(), b"hello\n");
/// # std::fs::remove_file(&f).unwrap();
/// ```
pub fn write_file(path: impl AsRef<Path>, bytes: &[u8]) -> Result<()> {
    write_atomic(path, |w| w.write_all(bytes))
}

/// `text` without a leading UTF-8 byte-order mark (some editors write one; it is not part of any
/// ikpath format).
///
/// # Example
/// ```
/// assert_eq!(ikpath::fsio::strip_bom("\u{feff}x,y"), "x,y");
/// assert_eq!(ikpath::fsio::strip_bom("x,y"), "x,y");
/// ```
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
///
/// # Example
/// ```
/// let f = std::env::temp_dir().join(format!("ikpath-doc-read-text-{}.csv", std::process::id()));
/// std::fs::write(&f, "\u{feff}x,y\n").unwrap();
/// assert_eq!(ikpath::fsio::read_text(&f).unwrap(), "x,y\n");
/// # #[cfg(target_os = "linux")]
/// assert!(ikpath::fsio::read_text("/dev/zero").unwrap_err().to_string().contains("NUL"));
/// # std::fs::remove_file(&f).unwrap();
/// ```
pub fn read_text(path: impl AsRef<Path>) -> Result<String> {
    read_text_capped(path.as_ref(), MAX_INPUT_BYTES)
}

/// [`read_text`] with another cap (tests use a small one).
pub(crate) fn read_text_capped(path: &Path, cap: u64) -> Result<String> {
    let mut f = File::open(path).map_err(|e| io_error(path, e))?;
    let too_big = |size: String| Error::InputFile {
        path: path.display().to_string(),
        message: format!("{size} bytes: larger than the {cap} bytes an input file may have (limits::MAX_INPUT_BYTES)"),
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

/// The identity of an existing file: (device, inode) on Unix, its canonical path elsewhere.
fn identity(path: &Path) -> Option<(u64, u64, PathBuf)> {
    let canon = std::fs::canonicalize(path).ok()?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        let m = std::fs::metadata(&canon).ok()?;
        Some((m.dev(), m.ino(), PathBuf::new()))
    }
    #[cfg(not(unix))]
    {
        Some((0, 0, canon))
    }
}

/// Refuses an output file that is one of the input files: the same path, the same file through a
/// symbolic link or another hard link. `flag` names the output on the command line (`--out`).
///
/// # Errors
/// [`Error::InvalidSetting`] naming `flag` and both paths.
///
/// # Example
/// ```
/// let f = std::env::temp_dir().join(format!("ikpath-doc-same-{}.csv", std::process::id()));
/// std::fs::write(&f, "x").unwrap();
/// assert!(ikpath::fsio::check_not_input("--out", &f, &[f.as_path()]).is_err());
/// assert!(ikpath::fsio::check_not_input("--out", &f.with_extension("json"), &[f.as_path()]).is_ok());
/// # std::fs::remove_file(&f).unwrap();
/// ```
pub fn check_not_input(flag: &str, output: &Path, inputs: &[&Path]) -> Result<()> {
    let Some(out) = identity(output) else {
        return Ok(()); // an output that does not exist yet is no input
    };
    for input in inputs {
        if identity(input).is_some_and(|i| i == out) {
            return Err(Error::invalid_setting(
                flag,
                output.display(),
                format!("is the input file {}; write the output elsewhere", input.display()),
            ));
        }
    }
    Ok(())
}

/// Refuses an output folder that holds one of the inputs (a scenario file, the scenario folder, a
/// robot or path file it names): replacing the folder would delete them. `flag` names the folder on
/// the command line (`--out`).
///
/// # Errors
/// [`Error::InvalidSetting`] naming `flag`, the folder and the input.
///
/// # Example
/// ```
/// use std::path::Path;
/// let here = std::env::current_dir().unwrap();
/// assert!(ikpath::fsio::check_dir_holds_no_input("--out", &here, &[Path::new("Cargo.toml")]).is_err());
/// assert!(ikpath::fsio::check_dir_holds_no_input("--out", &here.join("no-such-dir"), &[Path::new("Cargo.toml")]).is_ok());
/// ```
pub fn check_dir_holds_no_input(flag: &str, dir: &Path, inputs: &[&Path]) -> Result<()> {
    let Ok(d) = std::fs::canonicalize(dir) else {
        return Ok(()); // a folder that does not exist yet holds nothing
    };
    for input in inputs {
        if let Ok(i) = std::fs::canonicalize(input) {
            if i.starts_with(&d) {
                return Err(Error::invalid_setting(
                    flag,
                    dir.display(),
                    format!(
                        "holds the input {}; the folder is replaced as a whole, choose another",
                        input.display()
                    ),
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn failed_write_leaves_no_temporary_file() {
        let d = scratch("tmp");
        let f = d.join("x.csv");
        assert!(write_atomic(&f, |_| Err(std::io::Error::other("boom"))).is_err());
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn output_is_not_private_and_links_are_followed() {
        use std::os::unix::fs::PermissionsExt;
        let d = scratch("perm");
        let real = d.join("real.csv");
        std::fs::write(&real, "old").unwrap();
        let link = d.join("link.csv");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write_file(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read_to_string(&real).unwrap(), "new");
        let reference = d.join("plain.csv");
        std::fs::write(&reference, "plain").unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(
            mode(&real),
            mode(&reference),
            "an atomic write gets the mode a plain write gets"
        );
        assert!(check_not_input("--out", &link, &[real.as_path()]).is_err());
        std::fs::remove_dir_all(&d).unwrap();
    }
}
