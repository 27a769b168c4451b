//! Outputs are not inputs: an output path that names an input file (after resolving links, or the
//! same file by another name), or a folder to be replaced that holds one, is refused before
//! anything is computed.

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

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
mod doc_examples {
    #[test]
    fn check_not_input_31() {
        let f = std::env::temp_dir().join(format!("ikpath-doc-same-{}.csv", std::process::id()));
        std::fs::write(&f, "x").unwrap();
        assert!(super::check_not_input("--out", &f, &[f.as_path()]).is_err());
        assert!(super::check_not_input("--out", &f.with_extension("json"), &[f.as_path()]).is_ok());
        std::fs::remove_file(&f).unwrap();
    }
    #[test]
    fn check_dir_holds_no_input_62() {
        use std::path::Path;
        let here = std::env::current_dir().unwrap();
        assert!(super::check_dir_holds_no_input("--out", &here, &[Path::new("Cargo.toml")]).is_err());
        assert!(
            super::check_dir_holds_no_input("--out", &here.join("no-such-dir"), &[Path::new("Cargo.toml")]).is_ok()
        );
    }
}
