//! Nothing lost: a full disk, an interrupt, a concurrent run or an output named like an input never
//! destroys an earlier output. In each case the previous outputs are byte-identical afterwards, or
//! the new outputs are complete.
//!
//! - disk full: the binary on a tiny tmpfs mounted in a user namespace (`unshare -rm`, no root
//!   needed; where user namespaces are not allowed the test says so and checks nothing more; the
//!   writer itself with an injected failure at every byte is a unit test of `src/fsio/`);
//! - interrupt: `reproduce --quick` killed (SIGKILL and SIGINT) at several points of its run;
//! - concurrent runs of `reproduce --quick` into one folder;
//! - an output equal to an input, and `run` into `reproduce`'s folder, refused.
//!
//! The `reproduce` runs report two of the repository's quick scenarios (`--experiments`): the
//! report folder is written the same way whatever it holds.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

const BIN: &str = env!("CARGO_BIN_EXE_ikpath");

fn bin() -> Command {
    let mut c = Command::new(BIN);
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ikpath-nothing-lost-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Every file in a folder tree with its bytes, relative paths.
fn tree(root: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(dir: &Path, root: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, root, out);
            } else {
                out.insert(p.strip_prefix(root).unwrap().to_path_buf(), std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(root, root, &mut out);
    out
}

/// The tree without the two run-dependent files.
fn stable(t: &BTreeMap<PathBuf, Vec<u8>>) -> BTreeMap<PathBuf, Vec<u8>> {
    t.iter()
        .filter(|(p, _)| !p.starts_with("timings.json") && !p.starts_with("timings.md"))
        .map(|(p, b)| (p.clone(), b.clone()))
        .collect()
}

#[test]
fn smooth_out_equal_to_its_path_is_refused() {
    let d = scratch("same");
    let f = d.join("f.csv");
    ikpath::path::io::write(&ikpath::path::experiments::experiment(1, 20).unwrap(), &f).unwrap();
    let before = std::fs::read(&f).unwrap();
    let link = d.join("link.csv");
    #[cfg(unix)]
    std::os::unix::fs::symlink(&f, &link).unwrap();
    for out in [f.clone(), d.join(".").join("f.csv"), link] {
        if !out.exists() {
            continue;
        }
        let o = bin()
            .args(["smooth", "--limits", "survey", "--candidates", "8", "--path"])
            .arg(&f)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains("--out") && err.contains("input"), "{err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert_eq!(std::fs::read(&f).unwrap(), before, "the input is untouched");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn survey_merge_out_equal_to_a_shard_is_refused() {
    let d = scratch("merge-same");
    let shard = |k: u32| d.join(format!("s{k}.json"));
    for k in 1..=2 {
        let o = bin()
            .args([
                "survey", "position", "--limits", "survey", "--x", "0.3", "0.6", "4", "--y", "-0.2", "0.2", "3",
            ])
            .args([
                "--z",
                "0.2",
                "0.6",
                "3",
                "--quiet",
                "--shard",
                &format!("{k}/2"),
                "--out",
            ])
            .arg(shard(k))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let before = std::fs::read(shard(1)).unwrap();
    let o = bin()
        .args(["survey", "merge"])
        .arg(shard(1))
        .arg(shard(2))
        .arg("--out")
        .arg(shard(1))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read(shard(1)).unwrap(), before);
    std::fs::remove_dir_all(&d).unwrap();
}

/// A folder of two of the repository's quick scenarios: what these tests check is how the report
/// folder is written, which a small report shows as well as the whole one (and many times faster).
fn small_experiments() -> &'static Path {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let d = scratch("experiments");
        let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments");
        for f in ["exp1-n20-survey-c4.toml", "exp3-n20-table1-c8.toml"] {
            std::fs::copy(repo.join(f), d.join(f)).unwrap();
        }
        d
    })
}

fn reproduce(out: &Path, survey: bool) -> std::process::Output {
    let mut c = bin();
    c.args(["reproduce", "--quick", "--experiments"])
        .arg(small_experiments())
        .arg("--out")
        .arg(out);
    if !survey {
        c.arg("--no-survey");
    }
    c.output().unwrap()
}

#[test]
fn run_never_replaces_reproduces_report() {
    let d = scratch("run-vs-reproduce");
    let out = d.join("report");
    let o = reproduce(&out, false);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let before = tree(&out);
    assert!(before.contains_key(Path::new("ikpath-manifest.json")));
    let o = bin()
        .args(["run", "experiments/table5.toml", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("ikpath reproduce") && err.contains("--out"), "{err}");
    assert_eq!(tree(&out), before, "reproduce's report is byte-identical");
    // A folder ikpath did not write is refused too (and kept).
    let mine = d.join("mine");
    std::fs::create_dir_all(&mine).unwrap();
    std::fs::write(mine.join("notes.txt"), "precious").unwrap();
    for args in [
        vec!["run", "experiments/table5.toml"],
        vec!["reproduce", "--quick", "--no-survey"],
    ] {
        let o = bin().args(&args).arg("--out").arg(&mine).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
    }
    assert_eq!(std::fs::read_to_string(mine.join("notes.txt")).unwrap(), "precious");
    // `run` without --out writes its own folder, and replaces its own report.
    let o = bin()
        .current_dir(&d)
        .args(["run"])
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/table5.toml"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(d.join("runs/table5/REPORT.md").is_file());
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn an_output_folder_holding_an_input_is_refused() {
    let d = scratch("out-holds-input");
    let exp = d.join("experiments");
    std::fs::create_dir_all(&exp).unwrap();
    std::fs::write(
        exp.join("t.toml"),
        "name = \"t\"\nlimits = \"survey\"\n[path]\nexperiment = 1\npoints = 20\n[smoothing]\nenabled = false\n",
    )
    .unwrap();
    let o = bin()
        .args(["run"])
        .arg(exp.join("t.toml"))
        .arg("--out")
        .arg(&exp)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("holds the input"), "{err}");
    assert!(exp.join("t.toml").is_file());
    std::fs::remove_dir_all(&d).unwrap();
}

/// Whether `unshare -rm` (an unprivileged user and mount namespace) works here.
fn user_namespaces() -> bool {
    Command::new("unshare")
        .args(["--user", "--map-root-user", "--mount", "true"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

#[test]
fn tmpfs_disk_full_keeps_old_outputs() {
    if !user_namespaces() {
        eprintln!("unshare --user --mount is not allowed here: the tmpfs case is not run (the injected-writer tests still are)");
        return;
    }
    let d = scratch("tmpfs");
    let mnt = d.join("mnt");
    let save = d.join("save");
    std::fs::create_dir_all(&mnt).unwrap();
    std::fs::create_dir_all(&save).unwrap();
    let grid = "--limits survey --x 0.3 0.6 4 --y -0.2 0.2 3 --z 0.2 0.6 3 --quiet";
    let script = format!(
        r#"set -e
mount -t tmpfs -o size=32m tmpfs "$MNT"
cd "$ROOT"
"$BIN" smooth --experiment 1 --points 20 --limits survey --candidates 8 --out "$MNT/traj.csv" > /dev/null
"$BIN" survey position {grid} --out "$MNT/shard.json" > /dev/null
"$BIN" reproduce --quick --no-survey --out "$MNT/report" 2> /dev/null
cp "$MNT/traj.csv" "$MNT/shard.json" "$SAVE/"
cp -r "$MNT/report" "$SAVE/report"
head -c 100000000 /dev/zero > "$MNT/fill" 2> /dev/null || true
set +e
"$BIN" smooth --experiment 1 --points 400 --limits survey --candidates 8 --out "$MNT/traj.csv" > /dev/null 2> "$SAVE/smooth.err"
echo "smooth=$?"
"$BIN" survey position --limits survey --quiet --out "$MNT/shard.json" > /dev/null 2> "$SAVE/survey.err"
echo "survey=$?"
"$BIN" reproduce --quick --out "$MNT/report" 2> "$SAVE/reproduce.err"
echo "reproduce=$?"
cmp -s "$MNT/traj.csv" "$SAVE/traj.csv" && echo traj-same
cmp -s "$MNT/shard.json" "$SAVE/shard.json" && echo shard-same
diff -r "$MNT/report" "$SAVE/report" > /dev/null && echo report-same
ls -A "$MNT" | tr '\n' ' '
"#
    );
    let o = Command::new("unshare")
        .args(["--user", "--map-root-user", "--mount", "sh", "-c", &script])
        .env("MNT", &mnt)
        .env("SAVE", &save)
        .env("BIN", BIN)
        .env("ROOT", env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    let stderr = String::from_utf8_lossy(&o.stderr);
    for want in [
        "smooth=2",
        "survey=2",
        "reproduce=2",
        "traj-same",
        "shard-same",
        "report-same",
    ] {
        assert!(stdout.contains(want), "'{want}' missing in:\n{stdout}\n{stderr}");
    }
    let listing = stdout.lines().last().unwrap_or("");
    assert_eq!(
        listing.trim(),
        "fill report shard.json traj.csv",
        "no temporary file or folder is left"
    );
    for f in ["smooth.err", "survey.err", "reproduce.err"] {
        let e = std::fs::read_to_string(save.join(f)).unwrap();
        assert_eq!(e.trim().lines().count(), 1, "{f}: {e}");
        assert!(e.contains("No space left"), "{f}: {e}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// Kills `reproduce --quick` at fractions of its duration; the folder must be the old report or
/// the new one, whole (or, killed inside the one rename window, absent with the old report whole
/// in the hidden `.report.old-*` folder beside it).
#[test]
fn interrupted_reproduce_leaves_old_or_new_report() {
    let d = scratch("interrupt");
    let old_ref = d.join("old-ref");
    let new_ref = d.join("new-ref");
    assert!(reproduce(&old_ref, false).status.success());
    let t = Instant::now();
    assert!(reproduce(&new_ref, true).status.success());
    let duration = t.elapsed();
    let old = stable(&tree(&old_ref));
    let new = stable(&tree(&new_ref));
    assert_ne!(old, new);
    let out = d.join("report");
    let mut outcomes = BTreeMap::new();
    for (k, frac) in [0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 1.0, 1.05, 1.2].iter().enumerate() {
        let _ = std::fs::remove_dir_all(&out);
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.file_name().unwrap().to_string_lossy().starts_with(".report.") {
                std::fs::remove_dir_all(&p).unwrap();
            }
        }
        assert!(reproduce(&out, false).status.success());
        let mut child = bin()
            .args(["reproduce", "--quick", "--out"])
            .arg(&out)
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(duration.mul_f64(*frac));
        if k % 2 == 0 {
            let _ = child.kill();
        } else {
            let _ = Command::new("kill").args(["-INT", &child.id().to_string()]).status();
        }
        let _ = child.wait();
        let outcome = if out.exists() {
            let now = stable(&tree(&out));
            assert!(now == old || now == new, "killed at {frac}: a mix of old and new");
            if now == old {
                "old"
            } else {
                "new"
            }
        } else {
            let aside: Vec<PathBuf> = std::fs::read_dir(&d)
                .unwrap()
                .map(|e| e.unwrap().path())
                .filter(|p| p.file_name().unwrap().to_string_lossy().starts_with(".report.old-"))
                .collect();
            assert_eq!(aside.len(), 1, "killed at {frac}: the report is gone");
            assert_eq!(stable(&tree(&aside[0].join("report"))), old);
            "window"
        };
        *outcomes.entry(outcome).or_insert(0) += 1;
    }
    eprintln!("outcomes of the interrupted runs: {outcomes:?}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn concurrent_reproduce_runs_into_one_folder_leave_one_whole_report() {
    let d = scratch("concurrent");
    let with = d.join("with-survey");
    let without = d.join("without-survey");
    assert!(reproduce(&with, true).status.success());
    assert!(reproduce(&without, false).status.success());
    let a = stable(&tree(&with));
    let b = stable(&tree(&without));
    let out = d.join("report");
    for round in 0..3 {
        let children: Vec<_> = (0..4)
            .map(|k| {
                let mut c = bin();
                c.args(["reproduce", "--quick", "--experiments"])
                    .arg(small_experiments())
                    .arg("--out")
                    .arg(&out);
                if k % 2 == 1 {
                    c.arg("--no-survey");
                }
                c.stderr(Stdio::piped()).spawn().unwrap()
            })
            .collect();
        for c in children {
            let o = c.wait_with_output().unwrap();
            assert!(
                o.status.success(),
                "round {round}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
        }
        let now = stable(&tree(&out));
        assert!(now == a || now == b, "round {round}: the folder mixes two runs");
        let left: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with(".report."))
            .collect();
        assert!(left.is_empty(), "round {round}: left behind {left:?}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}
