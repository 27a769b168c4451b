//! Output that never loses data: every file is written to a temporary file in the target's own
//! folder, flushed, synced to disk and renamed over the target (see the module docs of
//! [`crate::fsio`]).

use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

pub(super) fn io_error(path: &Path, cause: std::io::Error) -> Error {
    Error::Io {
        path: path.display().to_string(),
        cause,
    }
}

/// The folder a file lives in, `.` for a bare file name.
pub(super) fn parent_of(path: &Path) -> &Path {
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
pub fn write_file(path: impl AsRef<Path>, bytes: &[u8]) -> Result<()> {
    write_atomic(path, |w| w.write_all(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fsio::check_not_input;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("ikpath-fsio-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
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

#[cfg(test)]
mod doc_examples {
    #[test]
    fn write_atomic_66() -> Result<(), Box<dyn std::error::Error>> {
        let dir = std::env::temp_dir().join(format!("ikpath-doc-fsio-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("table.csv");
        super::write_atomic(&f, |w| writeln!(w, "a,b\n1,2")).unwrap();
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "a,b\n1,2\n");
        // A failing writer leaves the old content in place.
        let e = super::write_atomic(&f, |w| {
            w.write_all(b"half")?;
            Err(std::io::Error::other("disk full"))
        });
        assert!(e.is_err());
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "a,b\n1,2\n");
        std::fs::remove_dir_all(&dir).unwrap();
        Ok(())
    }
    #[test]
    fn write_file_124() {
        let f = std::env::temp_dir().join(format!("ikpath-doc-write-file-{}.txt", std::process::id()));
        super::write_file(&f, b"hello\n").unwrap();
        assert_eq!(std::fs::read(&f).unwrap(), b"hello\n");
        std::fs::remove_file(&f).unwrap();
    }
}
