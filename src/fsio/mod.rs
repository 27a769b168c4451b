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
//!   ([`crate::tol::MAX_INPUT_BYTES`]); a NUL byte or invalid UTF-8 stops the read at once (so
//!   `/dev/zero` is refused after its first block); a UTF-8 byte-order mark is dropped.
//! - **Outputs are not inputs** ([`check_not_input`], [`check_dir_holds_no_input`]): an output
//!   path that names an input file (after resolving links, or the same file by another name) is
//!   refused before anything is computed.

mod dir;
mod not_input;
mod read;
mod write;

pub use dir::{replace_dir, replace_dir_check};
pub use not_input::{check_dir_holds_no_input, check_not_input};
pub use read::{read_text, strip_bom};
#[cfg(feature = "report")]
pub(crate) use write::write_file_unsynced;
pub use write::{write_atomic, write_file};

#[cfg(test)]
mod tests {
    // The writers under injected failures: a full disk at every byte of a file keeps the old file,
    // a failure while building a report folder keeps the old folder.

    use std::collections::BTreeMap;
    use std::io::Write;
    use std::path::{Path, PathBuf};

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("ikpath-fsio-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// Every file in a folder tree with its bytes, relative paths.
    fn tree(root: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
        let mut out = BTreeMap::new();
        let mut stack = vec![root.to_path_buf()];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    stack.push(p);
                } else {
                    out.insert(p.strip_prefix(root).unwrap().to_path_buf(), std::fs::read(&p).unwrap());
                }
            }
        }
        out
    }

    /// A writer that accepts `left` bytes, then fails as a full disk does.
    struct FailAfter<'a> {
        inner: &'a mut dyn Write,
        left: usize,
    }

    impl Write for FailAfter<'_> {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            if self.left == 0 {
                return Err(std::io::Error::other("injected: no space left"));
            }
            let n = buf.len().min(self.left);
            self.left -= n;
            self.inner.write(&buf[..n])
        }
        fn flush(&mut self) -> std::io::Result<()> {
            self.inner.flush()
        }
    }

    #[test]
    fn injected_disk_full_keeps_the_old_file_at_every_byte() {
        let d = scratch("inject");
        let f = d.join("traj.csv");
        let old = crate::path::io::to_csv(&crate::path::experiments::experiment(1, 20).unwrap());
        super::write_file(&f, old.as_bytes()).unwrap();
        let new = crate::path::io::to_csv(&crate::path::experiments::experiment(2, 40).unwrap());
        for n in (0..new.len()).step_by(97).chain([new.len() - 1]) {
            let e = super::write_atomic(&f, |w| {
                let mut w = FailAfter { inner: w, left: n };
                w.write_all(new.as_bytes())
            })
            .unwrap_err();
            assert!(
                e.to_string().contains("traj.csv") && e.to_string().contains("no space"),
                "{e}"
            );
            assert_eq!(std::fs::read_to_string(&f).unwrap(), old, "after a failure at byte {n}");
            let names: Vec<_> = std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name()).collect();
            assert_eq!(
                names,
                vec![std::ffi::OsString::from("traj.csv")],
                "no temporary file is left"
            );
        }
        // The same writer given room for all of it writes the new file whole.
        super::write_atomic(&f, |w| {
            let mut w = FailAfter {
                inner: w,
                left: new.len(),
            };
            w.write_all(new.as_bytes())
        })
        .unwrap();
        assert_eq!(std::fs::read_to_string(&f).unwrap(), new);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn injected_failure_while_building_a_report_folder_keeps_the_old_one() {
        let d = scratch("inject-dir");
        let out = d.join("report");
        super::replace_dir(&out, "reproduce", "--out", |dir| {
            super::write_file(dir.join("REPORT.md"), b"old report\n")?;
            super::write_file(dir.join("data.csv"), b"a,b\n1,2\n")
        })
        .unwrap();
        let before = tree(&out);
        let e = super::replace_dir(&out, "reproduce", "--out", |dir| {
            super::write_file(dir.join("REPORT.md"), b"new report\n")?;
            super::write_atomic(dir.join("data.csv"), |w| {
                FailAfter { inner: w, left: 3 }.write_all(b"a,b\n3,4\n")
            })
        })
        .unwrap_err();
        assert!(e.to_string().contains("data.csv"), "{e}");
        assert_eq!(tree(&out), before, "the old report folder is untouched");
        let names: Vec<_> = std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(
            names,
            vec![std::ffi::OsString::from("report")],
            "the new folder is removed"
        );
        std::fs::remove_dir_all(&d).unwrap();
    }
}
