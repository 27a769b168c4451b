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

#[cfg(test)]
mod tests;

pub use dir::{replace_dir, replace_dir_check};
pub use not_input::{check_dir_holds_no_input, check_not_input};
pub use read::{read_text, strip_bom};
#[cfg(feature = "report")]
pub(crate) use write::write_file_unsynced;
pub use write::{write_atomic, write_file};
