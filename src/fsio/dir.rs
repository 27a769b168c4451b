//! Output folders built beside their target and swapped in whole.

use std::path::{Path, PathBuf};

use super::write::{io_error, parent_of, write_file};
use crate::error::{Error, Result};

/// The manifest file every output folder of ikpath carries: `{"command": "<command>"}`, naming the
/// command that wrote the folder (`reproduce`, `run`). A folder is replaced only by the command that
/// wrote it.
pub const MANIFEST: &str = "ikpath-manifest.json";

/// Who wrote a folder, as far as ikpath can tell.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FolderOwner {
    /// Nothing at that path.
    Missing,
    /// An empty folder.
    Empty,
    /// A folder whose manifest names this command; a folder without a manifest whose `REPORT.md`
    /// starts with `# ikpath comparison report` (written before manifests existed, by `reproduce`)
    /// counts as `reproduce`'s.
    Command(String),
    /// Anything else: a file, or a folder ikpath did not write.
    Foreign,
}

#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Manifest {
    command: String,
}

/// Who wrote the folder `dir` (see [`FolderOwner`]).
pub fn folder_owner(dir: &Path) -> FolderOwner {
    let Ok(meta) = std::fs::symlink_metadata(dir) else {
        return FolderOwner::Missing;
    };
    if !meta.is_dir() {
        return FolderOwner::Foreign;
    }
    if let Ok(text) = std::fs::read_to_string(dir.join(MANIFEST)) {
        return match serde_json::from_str::<Manifest>(&text) {
            Ok(m) => FolderOwner::Command(m.command),
            Err(_) => FolderOwner::Foreign,
        };
    }
    if std::fs::read_dir(dir).is_ok_and(|mut d| d.next().is_none()) {
        return FolderOwner::Empty;
    }
    let legacy =
        std::fs::read_to_string(dir.join("REPORT.md")).is_ok_and(|t| t.starts_with("# ikpath comparison report"));
    if legacy {
        FolderOwner::Command("reproduce".into())
    } else {
        FolderOwner::Foreign
    }
}

/// Whether `command` may replace the folder in state `owner`; the refusal names `flag` and `target`.
fn may_replace(owner: &FolderOwner, command: &str, target: &Path, flag: &str) -> Result<()> {
    let refuse = |reason: String| Error::invalid_setting(flag, target.display(), reason);
    match owner {
        FolderOwner::Missing | FolderOwner::Empty => Ok(()),
        FolderOwner::Command(c) if c == command => Ok(()),
        FolderOwner::Command(c) => Err(refuse(format!(
            "holds the report of `ikpath {c}`, which `ikpath {command}` does not replace; give another folder"
        ))),
        FolderOwner::Foreign => Err(refuse(format!(
            "exists and is not a folder ikpath wrote (no {MANIFEST}); give a new or empty folder"
        ))),
    }
}

/// Whether `command` may replace the folder `target` ([`replace_dir`]'s first step, to call before
/// a long computation whose output would be refused).
///
/// # Errors
/// As [`replace_dir`]'s refusal.
pub fn replace_dir_check(target: &Path, command: &str, flag: &str) -> Result<()> {
    may_replace(&folder_owner(target), command, target, flag)
}

/// Builds an output folder beside `target` and swaps it in, so that `target` is always either its
/// old content, whole, or the new content, whole.
///
/// 1. The folder `target` must be absent, empty, or written by the same `command` (its
///    [`MANIFEST`]); otherwise nothing is computed and the call fails (so `ikpath run` never
///    replaces `reproduce`'s report, and no other folder is ever deleted).
/// 2. `build` writes the new content into a fresh hidden folder `.NAME.new-XXXXXX` beside `target`
///    (same file system); the manifest is added after it. If `build` fails, the folder is removed and
///    `target` is untouched.
/// 3. The swap: when `target` does not exist, one rename puts the new folder in place. Otherwise the
///    old folder is first renamed to `.NAME.old-XXXXXX/NAME`, then the new one to `target`, then the
///    old one is deleted. Between these two renames (microseconds) `target` is absent: a process
///    killed exactly there leaves the old folder, whole, at `.NAME.old-XXXXXX/NAME`; this is the one
///    rename window (POSIX has no portable atomic exchange of two folders). Concurrent runs into one
///    folder each swap their own complete folder; the last swap wins and the others' folders are
///    deleted, so `target` is never a mix. A killed run may leave its hidden `.NAME.new-XXXXXX`
///    folder beside `target`; it is never read.
///
/// Files inside the new folder need no `fsync` each: the folder becomes visible only by the rename,
/// after every file is complete. (After a power loss the file system may not have the content on
/// disk yet; an interrupt, a full disk or a crash of ikpath cannot produce a mix.)
///
/// Returns what `build` returned. `flag` names `target` in errors (for example `--out`).
///
/// # Errors
/// [`Error::InvalidSetting`] naming `flag` when `target` holds another command's output or a
/// folder ikpath did not write; [`Error::Io`] when the parent folder cannot be created or a rename
/// fails; `build`'s own error.
pub fn replace_dir<T>(
    target: impl AsRef<Path>,
    command: &str,
    flag: &str,
    build: impl FnOnce(&Path) -> Result<T>,
) -> Result<T> {
    let target = target.as_ref();
    may_replace(&folder_owner(target), command, target, flag)?;
    let parent = parent_of(target);
    std::fs::create_dir_all(parent).map_err(|e| io_error(parent, e))?;
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| Error::invalid_setting(flag, target.display(), "names no folder"))?;
    let staging = hidden_dir(parent, &format!(".{name}.new-"))?;
    let value = build(staging.path())?;
    let manifest = serde_json::to_string(&Manifest {
        command: command.into(),
    })
    .map_err(std::io::Error::other);
    write_file(
        staging.path().join(MANIFEST),
        (manifest.map_err(|e| io_error(target, e))? + "\n").as_bytes(),
    )?;
    swap_in(staging, target, parent, &name, command, flag)?;
    Ok(value)
}

/// A fresh hidden folder in `parent`, with the mode a plain `create_dir` gives (tempfile's default
/// is `0700`, which would make the swapped-in report private).
fn hidden_dir(parent: &Path, prefix: &str) -> Result<tempfile::TempDir> {
    let mut b = tempfile::Builder::new();
    b.prefix(prefix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(0o777));
    }
    b.tempdir_in(parent).map_err(|e| io_error(parent, e))
}

/// The most times one swap is retried while concurrent runs keep putting their folders in place.
const SWAP_ATTEMPTS: usize = 64;

fn swap_in(
    staging: tempfile::TempDir,
    target: &Path,
    parent: &Path,
    name: &str,
    command: &str,
    flag: &str,
) -> Result<()> {
    let new: PathBuf = staging.path().to_path_buf();
    for _ in 0..SWAP_ATTEMPTS {
        match std::fs::rename(&new, target) {
            Ok(()) => {
                let _ = staging.keep();
                return Ok(());
            }
            // The target exists (a non-empty folder): move it aside first.
            Err(_) if std::fs::symlink_metadata(target).is_ok() => {}
            Err(e) => return Err(io_error(target, e)),
        }
        let aside = hidden_dir(parent, &format!(".{name}.old-"))?;
        let old = aside.path().join(name);
        match std::fs::rename(target, &old) {
            Ok(()) => {}
            // Another run moved it away in the meantime: try again.
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
            Err(e) => return Err(io_error(target, e)),
        }
        // What was moved aside may have been replaced since the first check (a concurrent run of
        // another command): put it back untouched rather than delete it.
        if let Err(e) = may_replace(&folder_owner(&old), command, target, flag) {
            put_back(aside, &old, target);
            return Err(e);
        }
        // The rename window: `target` is absent until the next line succeeds.
        match std::fs::rename(&new, target) {
            Ok(()) => {
                let _ = staging.keep();
                drop(aside); // deletes the old folder
                return Ok(());
            }
            // A concurrent run put its folder in place inside the window: its folder is complete
            // too; ours replaces it on the next round.
            Err(_) if std::fs::symlink_metadata(target).is_ok() => continue,
            Err(e) => {
                put_back(aside, &old, target);
                return Err(io_error(target, e));
            }
        }
    }
    Err(Error::invalid_setting(
        flag,
        target.display(),
        format!("other runs replaced it {SWAP_ATTEMPTS} times while this one tried to swap its report in"),
    ))
}

/// Renames the folder moved aside back to `target`; if that fails, the aside folder is kept (it
/// holds the old content), else removed.
fn put_back(aside: tempfile::TempDir, old: &Path, target: &Path) {
    if std::fs::rename(old, target).is_err() {
        let _ = aside.keep();
    }
}

#[cfg(test)]
mod doc_examples {
    #[allow(unused_imports)]
    use super::*;

    #[test]
    fn folder_owner_37() {
        let dir = std::env::temp_dir().join(format!("ikpath-doc-owner-{}", std::process::id()));
        assert_eq!(folder_owner(&dir), FolderOwner::Missing);
        std::fs::create_dir_all(&dir).unwrap();
        assert_eq!(folder_owner(&dir), FolderOwner::Empty);
        std::fs::write(dir.join("notes.txt"), "mine").unwrap();
        assert_eq!(folder_owner(&dir), FolderOwner::Foreign);
        std::fs::remove_dir_all(&dir).unwrap();
    }
    #[test]
    fn replace_dir_check_94() {
        let dir = std::env::temp_dir().join(format!("ikpath-doc-check-{}", std::process::id()));
        assert!(super::replace_dir_check(&dir, "run", "--out").is_ok()); // absent
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("notes.txt"), "mine").unwrap();
        assert!(super::replace_dir_check(&dir, "run", "--out").is_err()); // not ikpath's
        std::fs::remove_dir_all(&dir).unwrap();
    }
    #[test]
    fn replace_dir_136() {
        use crate::fsio::{replace_dir, write_file};
        let out = std::env::temp_dir().join(format!("ikpath-doc-replace-dir-{}", std::process::id()));
        for round in ["old", "new"] {
            replace_dir(&out, "demo", "--out", |dir| {
                write_file(dir.join("a.txt"), round.as_bytes())
            })
            .unwrap();
        }
        assert_eq!(std::fs::read_to_string(out.join("a.txt")).unwrap(), "new");
        // Another command does not replace it.
        assert!(replace_dir(&out, "other", "--out", |_| Ok(())).is_err());
        std::fs::remove_dir_all(&out).unwrap();
    }
}
