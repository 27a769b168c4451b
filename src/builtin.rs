//! Files compiled into the library: the paper's published data (`baselines/data/`), the experiment
//! scenario files that `ikpath reproduce` runs (`experiments/`) and the AKB-IRV1 robot file, so that the
//! binary works from any directory and a dependent crate needs no checkout of this repository.
//!
//! Each file keeps its repository path (`baselines/data/table5.json`). Scenario files refer to data
//! files by relative paths (`availability = "../baselines/data/table5.json"`); a built-in scenario is
//! named `<built-in>/experiments/NAME.toml` ([`ROOT`]), so its relative paths resolve, lexically, to
//! `<built-in>/baselines/data/...`, which [`lookup`] finds here. A file on disk always wins over a
//! built-in one: [`lookup`] only answers for paths under [`ROOT`].

use std::path::{Component, Path, PathBuf};

use crate::error::Result;

/// One compiled-in file: its path in the repository and its text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BuiltinFile {
    /// Path relative to the repository root, `/`-separated (for example `baselines/data/table5.json`).
    pub path: &'static str,
    /// The file's text, as in the repository when the library was built.
    pub text: &'static str,
}

impl BuiltinFile {
    /// The file name without its folder (`table5.json`).
    pub fn file_name(&self) -> &'static str {
        self.path.rsplit('/').next().unwrap_or(self.path)
    }

    /// The path under which this file is known: [`ROOT`] joined with its repository path.
    pub fn virtual_path(&self) -> PathBuf {
        Path::new(ROOT).join(self.path)
    }
}

macro_rules! embed {
    ($path:literal) => {
        BuiltinFile {
            path: $path,
            text: include_str!(concat!("../", $path)),
        }
    };
}

/// The first component of every built-in file's [virtual path](BuiltinFile::virtual_path). It
/// cannot be mistaken for a relative path a user means: error messages show it as is
/// (`<built-in>/experiments/table5.toml: ...`).
pub const ROOT: &str = "<built-in>";

/// The paper's published data: its Table 5 availability (`table5.json`, the input of the `table5`
/// scenario), its Tables 3-4 (`paper_tables_3_4.json`) and its selected sequences
/// (`paper_sequences.json`), each with its `source` field naming where in the paper it is from.
pub const DATA: &[BuiltinFile] = &[
    embed!("baselines/data/paper_sequences.json"),
    embed!("baselines/data/paper_tables_3_4.json"),
    embed!("baselines/data/table5.json"),
];

/// The scenario files of `experiments/`, sorted by file name: what `ikpath reproduce` runs unless
/// `--experiments DIR` names another folder.
#[cfg(feature = "report")]
pub const EXPERIMENTS: &[BuiltinFile] = &[
    embed!("experiments/cell-irb2400-detour.toml"),
    embed!("experiments/cell-irb2400-seam.toml"),
    embed!("experiments/exp1-n1000-survey-c4.toml"),
    embed!("experiments/exp1-n1000-survey-c8-reconfiguration.toml"),
    embed!("experiments/exp1-n1000-survey-c8.toml"),
    embed!("experiments/exp1-n1000-table1-c4.toml"),
    embed!("experiments/exp1-n1000-table1-c8.toml"),
    embed!("experiments/exp1-n20-survey-c4.toml"),
    embed!("experiments/exp1-n20-survey-c8-reconfiguration.toml"),
    embed!("experiments/exp1-n20-survey-c8.toml"),
    embed!("experiments/exp1-n20-table1-c4.toml"),
    embed!("experiments/exp1-n20-table1-c8.toml"),
    embed!("experiments/exp2-n1000-survey-c4.toml"),
    embed!("experiments/exp2-n1000-survey-c8-reconfiguration.toml"),
    embed!("experiments/exp2-n1000-survey-c8.toml"),
    embed!("experiments/exp2-n1000-table1-c4.toml"),
    embed!("experiments/exp2-n1000-table1-c8.toml"),
    embed!("experiments/exp2-n20-survey-c4.toml"),
    embed!("experiments/exp2-n20-survey-c8.toml"),
    embed!("experiments/exp2-n20-table1-c4.toml"),
    embed!("experiments/exp2-n20-table1-c8.toml"),
    embed!("experiments/exp3-n1000-survey-c4.toml"),
    embed!("experiments/exp3-n1000-survey-c8-reconfiguration.toml"),
    embed!("experiments/exp3-n1000-survey-c8.toml"),
    embed!("experiments/exp3-n1000-table1-c4.toml"),
    embed!("experiments/exp3-n1000-table1-c8.toml"),
    embed!("experiments/exp3-n20-survey-c4.toml"),
    embed!("experiments/exp3-n20-survey-c8.toml"),
    embed!("experiments/exp3-n20-table1-c4.toml"),
    embed!("experiments/exp3-n20-table1-c8.toml"),
    embed!("experiments/exp4-n1000-survey-c4.toml"),
    embed!("experiments/exp4-n1000-survey-c8-reconfiguration.toml"),
    embed!("experiments/exp4-n1000-survey-c8.toml"),
    embed!("experiments/exp4-n1000-table1-c4.toml"),
    embed!("experiments/exp4-n1000-table1-c8.toml"),
    embed!("experiments/exp4-n20-survey-c4.toml"),
    embed!("experiments/exp4-n20-survey-c8.toml"),
    embed!("experiments/exp4-n20-table1-c4.toml"),
    embed!("experiments/exp4-n20-table1-c8.toml"),
    embed!("experiments/random-survey-c4.toml"),
    embed!("experiments/random-survey-c8-reconfiguration-free-axis.toml"),
    embed!("experiments/random-survey-c8-reconfiguration.toml"),
    embed!("experiments/random-survey-c8.toml"),
    embed!("experiments/random-table1-c4.toml"),
    embed!("experiments/random-table1-c8-reconfiguration-free-axis.toml"),
    embed!("experiments/random-table1-c8-reconfiguration.toml"),
    embed!("experiments/random-table1-c8.toml"),
    embed!("experiments/random-tables-c4.toml"),
    embed!("experiments/random-tables-c8.toml"),
    embed!("experiments/table5.toml"),
    embed!("experiments/weld-box-kr10-c8-reconfiguration.toml"),
];

/// The files the scenarios of [`EXPERIMENTS`] read besides the paper's data: path files
/// (`experiments/paths/`) and robot files (`experiments/robots/`), found by the scenarios' relative
/// paths as [`DATA`] is.
#[cfg(feature = "report")]
pub const EXPERIMENT_INPUTS: &[BuiltinFile] = &[
    embed!("experiments/cells/irb2400-detour.toml"),
    embed!("experiments/cells/irb2400-seam.toml"),
    embed!("experiments/paths/irb2400-seam.csv"),
    embed!("experiments/paths/weld-box-seam.csv"),
    embed!("experiments/robots/kuka-kr10-r1420-torch.toml"),
    embed!("robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf"),
    embed!("robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml"),
    embed!("robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf"),
];

/// A compiled-in binary file: its path in the repository and its bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BuiltinBytes {
    /// Path relative to the repository root, `/`-separated.
    pub path: &'static str,
    /// The file's bytes, as in the repository when the library was built.
    pub bytes: &'static [u8],
}

#[cfg(feature = "report")]
macro_rules! embed_bytes {
    ($path:literal) => {
        BuiltinBytes {
            path: $path,
            bytes: include_bytes!(concat!("../", $path)),
        }
    };
}

/// The binary files the scenarios of [`EXPERIMENTS`] read: the IRB 2400's collision meshes (binary
/// STL, 120 kB), found through its compiled-in URDF's `package://` references
/// ([`crate::geometry::PackageResolver::with_embedded`] with [`bytes`]). Its visual meshes are not
/// compiled in.
#[cfg(feature = "report")]
pub const EXPERIMENT_BINARIES: &[BuiltinBytes] = &[
    embed_bytes!("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/base_link.stl"),
    embed_bytes!("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/link_1.stl"),
    embed_bytes!("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/link_2_whole.stl"),
    embed_bytes!("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/link_3.stl"),
    embed_bytes!("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/link_4.stl"),
    embed_bytes!("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/link_5.stl"),
    embed_bytes!("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/link_6.stl"),
];

/// The repository path (`/`-separated) a path under [`ROOT`] names, `..` and `.` resolved
/// lexically; `None` for a path not under [`ROOT`].
fn relative(path: &Path) -> Option<String> {
    let mut parts = path.components();
    if parts.next() != Some(Component::Normal(ROOT.as_ref())) {
        return None;
    }
    let mut rel: Vec<&str> = Vec::new();
    for c in parts {
        match c {
            Component::Normal(s) => rel.push(s.to_str()?),
            Component::ParentDir => {
                rel.pop()?;
            }
            Component::CurDir => {}
            Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(rel.join("/"))
}

/// The bytes of the built-in file at `path` (a binary one of [`EXPERIMENT_BINARIES`], or a text
/// one), if `path` lies under [`ROOT`] and names one: the lookup a
/// [`crate::geometry::PackageResolver`] of a compiled-in robot file takes.
pub fn bytes(path: &Path) -> Option<&'static [u8]> {
    if let Some(f) = lookup(path) {
        return Some(f.text.as_bytes());
    }
    #[cfg(feature = "report")]
    {
        let rel = relative(path)?;
        EXPERIMENT_BINARIES.iter().find(|f| f.path == rel).map(|f| f.bytes)
    }
    #[cfg(not(feature = "report"))]
    {
        let _ = relative(path)?;
        None
    }
}

/// A data file of [`DATA`] by file name (`table5.json`) or by name without the extension (`table5`).
pub fn data(name: &str) -> Option<&'static BuiltinFile> {
    DATA.iter()
        .find(|f| f.file_name() == name || f.file_name().strip_suffix(".json") == Some(name))
}

/// The built-in file at `path`, if `path` lies under [`ROOT`] and names one (`..` and `.` are
/// resolved lexically, so a scenario's `../baselines/data/table5.json` is found).
pub fn lookup(path: &Path) -> Option<&'static BuiltinFile> {
    let rel = relative(path)?;
    let all = DATA.iter();
    #[cfg(feature = "report")]
    let all = all.chain(EXPERIMENTS).chain(EXPERIMENT_INPUTS);
    all.into_iter().find(|f| f.path == rel)
}

/// Whether `path` names a built-in file ([`lookup`]) or a file on disk.
pub fn is_file(path: &Path) -> bool {
    lookup(path).is_some() || path.is_file()
}

/// The text of `path`: the built-in file it names ([`lookup`]), else the file on disk, read with the
/// caps and checks of [`crate::fsio::read_text`].
///
/// # Errors
/// As [`crate::fsio::read_text`] (naming the path) when it is not built in.
pub fn read_to_string(path: &Path) -> Result<String> {
    match lookup(path) {
        Some(f) => Ok(f.text.to_string()),
        None => crate::fsio::read_text(path),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::candidates::Availability;

    fn root() -> &'static Path {
        Path::new(env!("CARGO_MANIFEST_DIR"))
    }

    #[cfg(feature = "report")]
    fn same_as_folder(files: &[BuiltinFile], folder: &str, ext: &str) {
        let mut on_disk: Vec<String> = std::fs::read_dir(root().join(folder))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(ext))
            .map(|n| format!("{folder}/{n}"))
            .collect();
        on_disk.sort();
        let built_in: Vec<String> = files.iter().map(|f| f.path.to_string()).collect();
        assert_eq!(
            built_in, on_disk,
            "the compiled-in list of {folder}/ is out of date (src/builtin.rs)"
        );
        for f in files {
            assert_eq!(
                f.text,
                std::fs::read_to_string(root().join(f.path)).unwrap(),
                "{}",
                f.path
            );
        }
    }

    #[test]
    #[cfg(feature = "report")]
    fn compiled_in_files_are_the_repository_files() {
        same_as_folder(EXPERIMENTS, "experiments", ".toml");
        same_as_folder(DATA, "baselines/data", ".json");
        let inside = |folder: &str| -> Vec<BuiltinFile> {
            EXPERIMENT_INPUTS
                .iter()
                .filter(|f| f.path.starts_with(folder))
                .copied()
                .collect()
        };
        same_as_folder(&inside("experiments/paths/"), "experiments/paths", "");
        same_as_folder(&inside("experiments/robots/"), "experiments/robots", "");
        same_as_folder(&inside("experiments/cells/"), "experiments/cells", "");
        // the IRB 2400's files the cell scenario reads, as in robots/abb_irb2400
        for f in inside("robots/") {
            assert_eq!(
                f.text,
                std::fs::read_to_string(root().join(f.path)).unwrap(),
                "{}",
                f.path
            );
        }
        let urdf =
            std::fs::read_to_string(root().join("robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf")).unwrap();
        let collision: Vec<&str> = urdf
            .split("<collision>")
            .skip(1)
            .filter_map(|c| c.split("filename=\"package://").nth(1)?.split('"').next())
            .collect();
        let mut meshes: Vec<String> = collision.iter().map(|m| format!("robots/abb_irb2400/{m}")).collect();
        meshes.sort();
        let binaries: Vec<String> = EXPERIMENT_BINARIES.iter().map(|b| b.path.to_string()).collect();
        assert_eq!(
            binaries, meshes,
            "the compiled-in meshes are the URDF's collision meshes (src/builtin.rs)"
        );
        for b in EXPERIMENT_BINARIES {
            assert_eq!(
                b.bytes,
                std::fs::read(root().join(b.path)).unwrap().as_slice(),
                "{}",
                b.path
            );
        }
        assert_eq!(
            include_str!("../robots/akb-irv1.toml"),
            std::fs::read_to_string(root().join("robots/akb-irv1.toml")).unwrap()
        );
    }

    #[test]
    fn every_data_file_is_found_by_its_virtual_path() {
        for f in DATA {
            assert_eq!(lookup(&f.virtual_path()), Some(f));
        }
        assert!(lookup(Path::new("<built-in>/../baselines/data/table5.json")).is_none());
        assert!(lookup(Path::new("<built-in>/baselines/data/nothing.json")).is_none());
    }

    #[test]
    fn table5_parses() {
        let f = data("table5.json").unwrap();
        let a = Availability::parse_json(f.text, f.path).unwrap();
        assert_eq!(a.set(), crate::candidates::CandidateSet::Paper4);
        assert_eq!(a.len(), 1000);
        assert_eq!(
            a.runs()[&crate::kinematics::Branch::PAPER[1]],
            vec![crate::candidates::Run { first: 1, last: 457 }]
        );
    }
}

#[cfg(all(test, feature = "report"))]
mod doc_examples {
    #[test]
    fn experiment_inputs_121() {
        let p = std::path::Path::new(super::ROOT).join("experiments/paths/weld-box-seam.csv");
        assert!(super::read_to_string(&p).unwrap().starts_with("x,y,z,roll,pitch,yaw"));
    }
    #[test]
    fn bytes_196() {
        let p = std::path::Path::new(super::ROOT)
            .join("robots/abb_irb2400/abb_irb2400_support/meshes/irb2400/collision/link_3.stl");
        assert_eq!(super::bytes(&p).unwrap().len(), 12184);
        assert!(super::bytes(std::path::Path::new("robots/x.stl")).is_none());
    }
    #[test]
    fn data_221() {
        assert_eq!(super::data("table5").unwrap().path, "baselines/data/table5.json");
        assert!(super::data("table6").is_none());
    }
    #[test]
    fn lookup_234() {
        use std::path::Path;
        let p = Path::new(super::ROOT).join("experiments/../baselines/data/table5.json");
        assert!(super::lookup(&p).is_some());
        assert!(super::lookup(Path::new("baselines/data/table5.json")).is_none());
        // a disk path
    }
    #[test]
    fn read_to_string_260() {
        let p = std::path::Path::new(super::ROOT).join("baselines/data/table5.json");
        assert!(super::read_to_string(&p).unwrap().contains("\"points\": 1000"));
    }
}
