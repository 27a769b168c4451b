//! Scene files: the cell of `tests/data/cells/` as written, and the hostile corpus of
//! `tests/data/bad_scenes/` (each file's first line is `# expect: <message>`, `{path}` standing for
//! the file's path and `{dir}` for its folder), each refused with exactly its one-line message.

use std::path::{Path, PathBuf};

use ikpath::geometry::Shape;
use ikpath::scene::Scene;

fn data(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(p)
}

#[test]
fn the_cell_reads_as_written() {
    let s = Scene::from_file(data("cells/irb2400_cell.toml")).unwrap();
    assert_eq!((s.clearance, s.self_clearance), (0.01, 0.0));
    assert_eq!(s.allow, vec![("torch".to_string(), "fixture".to_string())]);
    let names: Vec<&str> = s.names().collect();
    assert_eq!(names, ["table", "post", "fixture", "torch"]);
    assert_eq!(s.objects[0].placed.shape, Shape::Box { size: [0.8, 1.6, 0.05] });
    assert_eq!(
        s.objects[0].placed.origin.translation.vector,
        nalgebra::Vector3::new(1.2, 0.0, 0.375)
    );
    let Shape::Mesh(m) = &s.objects[2].placed.shape else {
        panic!("fixture is a mesh")
    };
    // the unit cube scaled per axis, relative to the scene file
    let max = |i: usize| m.vertices().iter().map(|v| v[i]).fold(f64::MIN, f64::max);
    assert!((max(0) - 0.1).abs() < 1e-7 && (max(1) - 0.15).abs() < 1e-7 && (max(2) - 0.075).abs() < 1e-7);
    assert_eq!(
        s.objects[2].file.as_deref(),
        Some(data("cells/../meshes/cube.stl").as_path())
    );
    let yaw = s.objects[2].placed.origin.rotation.euler_angles().2;
    assert!((yaw - 0.3).abs() < 1e-12);
    let t = s.tool.as_ref().unwrap();
    assert_eq!(
        t.placed.shape,
        Shape::Cylinder {
            radius: 0.02,
            length: 0.12
        }
    );
}

#[test]
fn bad_scenes_each_with_its_message() {
    let dir = data("bad_scenes");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 20);
    let print = std::env::var("IKPATH_PRINT_ERRORS").is_ok();
    let mut wrong = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{}: no '# expect:' line", f.display()))
            .replace("{path}", &f.display().to_string())
            .replace("{dir}", &dir.display().to_string());
        let got = match Scene::from_file(f) {
            Ok(_) => "accepted".to_string(),
            Err(e) => e.to_string(),
        };
        if print {
            println!("{}: {got}", f.display());
        }
        assert!(!got.contains('\n'), "{}: a message of more than one line", f.display());
        assert!(
            got.chars().count() <= ikpath::tol::MAX_MESSAGE_CHARS,
            "{}: {got}",
            f.display()
        );
        if got != expect {
            wrong.push(format!("{}:\n  expected {expect}\n  got      {got}", f.display()));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
