//! The report folder being written ([`Writer`]): each file atomically, its path recorded in order,
//! tables as CSV and JSON, figures numbered as `REPORT.md` embeds them.

use std::fmt::Write as _;
use std::path::{Path as FsPath, PathBuf};

use super::table::Table;
use super::text::json;
use crate::error::{Error, Result};

/// The report folder being written: its files, in order, and the figure counter of `REPORT.md`.
pub(crate) struct Writer {
    root: PathBuf,
    files: Vec<PathBuf>,
    figures: usize,
}

impl Writer {
    /// A writer into the folder `root`, which holds nothing yet.
    pub(crate) fn new(root: &FsPath) -> Writer {
        Writer {
            root: root.to_path_buf(),
            files: Vec::new(),
            figures: 0,
        }
    }

    /// The files written, in order.
    pub(crate) fn into_files(self) -> Vec<PathBuf> {
        self.files
    }

    /// The folder written into.
    pub(crate) fn root(&self) -> &FsPath {
        &self.root
    }

    /// Writes `content` to `rel` (a `/`-separated path inside the folder).
    pub(crate) fn put(&mut self, rel: &str, content: &str) -> Result<()> {
        let p = self.root.join(rel);
        if let Some(dir) = p.parent() {
            std::fs::create_dir_all(dir).map_err(|cause| Error::Io {
                path: dir.display().to_string(),
                cause,
            })?;
        }
        // Each file atomically; no fsync each: `reproduce` and `run` build the folder beside the
        // target and swap it in whole (`fsio::replace_dir`).
        crate::fsio::write_file_unsynced(&p, content.as_bytes())?;
        self.files.push(p);
        Ok(())
    }

    /// Records files written by someone else (the survey's SVG writer) into the folder.
    pub(crate) fn extend(&mut self, files: impl IntoIterator<Item = PathBuf>) {
        self.files.extend(files);
    }

    /// Writes a table as `rel_stem.csv` and `rel_stem.json`.
    pub(crate) fn table(&mut self, rel_stem: &str, t: &Table) -> Result<()> {
        self.put(&format!("{rel_stem}.csv"), &t.csv())?;
        self.put(&format!("{rel_stem}.json"), &json(&t.json())?)
    }

    /// Writes a figure to `rel` and embeds it in `md`: the image (with `alt` as its text), then its
    /// numbered caption on the line below.
    pub(crate) fn figure(&mut self, md: &mut String, rel: &str, svg: &str, alt: &str, caption: &str) -> Result<()> {
        self.put(rel, svg)?;
        self.embed(md, rel, alt, caption);
        Ok(())
    }

    /// Embeds the figure at `rel` (already written) in `md` with its numbered caption.
    pub(crate) fn embed(&mut self, md: &mut String, rel: &str, alt: &str, caption: &str) {
        self.figures += 1;
        let alt = alt.replace(['[', ']'], "");
        let _ = writeln!(md, "![{alt}]({rel})\n*Figure {}. {caption}*\n", self.figures);
    }
}
