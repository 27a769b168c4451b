//! The crate's architecture, checked from its own source: every file of the library (`src/`, with
//! `baselines/`), of the binary (`src/main.rs`, `src/cli/`) and of the Python module (`python/src/`)
//! is read, its imports are resolved to the files that define what they name, and the resulting
//! file graph must have
//!
//! - no cycle (two files, or a loop of files, that import each other), and
//! - no import from a lower layer into a higher one, by the layer table of `docs/architecture.md`.
//!
//! What counts as an import: every `use` declaration (also inside functions) and every path in code
//! that starts at `crate`, `super`, `self`, a child module or a name a `use` brought in
//! (`urdf::parse(..)`, `crate::kinematics::fk(..)`). A path is followed through re-exports to the
//! file that defines the item, and every file whose re-export it passes through is imported too:
//! `use crate::kinematics::Pose` imports `kinematics/mod.rs` (the face it names) and the file that
//! defines `Pose`. A `mod` declaration alone is containment, not an import (it builds the module
//! tree, with `#[path]` honoured). Comments, doc comments (their intra-doc links), string literals
//! and `#[cfg(test)]` items (unit tests look at their file from above, as `tests/` does) are not
//! read. Paths into other crates (`std`, `nalgebra`, and `ikpath::` from the binary and the Python
//! module) are not edges of this graph.
//!
//! `IKPATH_PRINT_IMPORTS=1 cargo test --test architecture -- --nocapture` prints the whole graph.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Component, Path, PathBuf};

/// Imports tolerated while the files that make them are being reworked elsewhere: `(importer,
/// imported)`. Each one is refused once it no longer exists, so this list only shrinks.
///
/// THE LEAD EMPTIES THIS LIST when the branches that move these files are merged.
const KNOWN_EXCEPTIONS: &[(&str, &str)] = &[];

// ---------------------------------------------------------------------------------------------
// Tokens

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Ident,
    Str,
    Punct,
    Other,
}

#[derive(Debug, Clone)]
struct Tok {
    kind: Kind,
    text: String,
    line: usize,
}

impl Tok {
    fn is(&self, s: &str) -> bool {
        self.kind != Kind::Str && self.text == s
    }
    fn ident(&self) -> Option<&str> {
        (self.kind == Kind::Ident).then_some(self.text.as_str())
    }
}

/// Rust source as tokens: comments dropped, string and character literals as one token each.
fn tokenize(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    let is_id_start = |ch: char| ch.is_alphabetic() || ch == '_';
    let is_id = |ch: char| ch.is_alphanumeric() || ch == '_';
    let push = |out: &mut Vec<Tok>, kind, text: String, line| out.push(Tok { kind, text, line });
    while i < c.len() {
        let ch = c[i];
        let next = c.get(i + 1).copied().unwrap_or('\0');
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && next == '/' {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && next == '*' {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if c[i] == '\n' {
                        line += 1;
                    }
                    i += 1;
                }
            }
        } else if let Some(hashes) = raw_string_start(&c, i) {
            // r"..", r#".."#, br".."
            let start_line = line;
            let mut j = i;
            while c[j] != '"' {
                j += 1;
            }
            j += 1;
            let body_start = j;
            loop {
                if j >= c.len() {
                    break;
                }
                if c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#')) {
                    break;
                }
                if c[j] == '\n' {
                    line += 1;
                }
                j += 1;
            }
            let text: String = c[body_start..j.min(c.len())].iter().collect();
            push(&mut out, Kind::Str, text, start_line);
            i = j + 1 + hashes;
        } else if ch == '"' || (ch == 'b' && next == '"') {
            let start_line = line;
            let mut j = if ch == 'b' { i + 2 } else { i + 1 };
            let mut text = String::new();
            while j < c.len() && c[j] != '"' {
                if c[j] == '\\' {
                    j += 1;
                }
                if c.get(j) == Some(&'\n') {
                    line += 1;
                }
                if let Some(&x) = c.get(j) {
                    text.push(x);
                }
                j += 1;
            }
            push(&mut out, Kind::Str, text, start_line);
            i = j + 1;
        } else if ch == '\'' || (ch == 'b' && next == '\'') {
            let j = if ch == 'b' { i + 1 } else { i };
            // a character literal ('a', '\n', '\u{..}') or a lifetime ('a)
            if c.get(j + 1) == Some(&'\\') {
                let mut k = j + 3;
                while k < c.len() && c[k] != '\'' {
                    k += 1;
                }
                i = k + 1;
            } else if c.get(j + 2) == Some(&'\'') {
                i = j + 3;
            } else {
                let mut k = j + 1;
                while k < c.len() && is_id(c[k]) {
                    k += 1;
                }
                i = k;
            }
            push(&mut out, Kind::Other, "'".into(), line);
        } else if ch == 'r' && next == '#' && c.get(i + 2).is_some_and(|&x| is_id_start(x)) {
            let mut j = i + 2;
            while j < c.len() && is_id(c[j]) {
                j += 1;
            }
            push(&mut out, Kind::Ident, c[i + 2..j].iter().collect(), line);
            i = j;
        } else if is_id_start(ch) {
            let mut j = i;
            while j < c.len() && is_id(c[j]) {
                j += 1;
            }
            push(&mut out, Kind::Ident, c[i..j].iter().collect(), line);
            i = j;
        } else if ch.is_ascii_digit() {
            let mut j = i;
            while j < c.len() && (is_id(c[j]) || (c[j] == '.' && c.get(j + 1).is_some_and(|x| x.is_ascii_digit()))) {
                j += 1;
            }
            push(&mut out, Kind::Other, c[i..j].iter().collect(), line);
            i = j;
        } else if ch == ':' && next == ':' {
            push(&mut out, Kind::Punct, "::".into(), line);
            i += 2;
        } else {
            push(&mut out, Kind::Punct, ch.to_string(), line);
            i += 1;
        }
    }
    out
}

/// The number of `#` of a raw string literal (`r".."`, `r#".."#`, `br".."`) starting at token
/// start `i`, if one does.
fn raw_string_start(c: &[char], i: usize) -> Option<usize> {
    let mut j = i;
    if c.get(j) == Some(&'b') {
        j += 1;
    }
    if c.get(j) != Some(&'r') {
        return None;
    }
    j += 1;
    let mut hashes = 0;
    while c.get(j) == Some(&'#') {
        hashes += 1;
        j += 1;
    }
    (c.get(j) == Some(&'"')).then_some(hashes)
}

/// The index of the bracket closing the one at `open`.
fn matching(t: &[Tok], open: usize) -> usize {
    let mut depth = 0i32;
    for (k, tok) in t.iter().enumerate().skip(open) {
        if tok.kind != Kind::Punct {
            continue;
        }
        match tok.text.as_str() {
            "(" | "[" | "{" => depth += 1,
            ")" | "]" | "}" => {
                depth -= 1;
                if depth == 0 {
                    return k;
                }
            }
            _ => {}
        }
    }
    t.len() - 1
}

// ---------------------------------------------------------------------------------------------
// Modules

/// One `use` leaf: the path as written and the name it binds (`None` for a glob or `_`).
struct UseLeaf {
    path: Vec<String>,
    name: Option<String>,
    glob: bool,
}

/// A path in the code, as written, with the line it is on.
struct Ref {
    segs: Vec<String>,
    line: usize,
}

#[derive(Default)]
struct Module {
    file: String,
    parent: Option<usize>,
    /// The directory in which its `mod x;` declarations are found.
    dir: PathBuf,
    children: BTreeMap<String, usize>,
    items: BTreeSet<String>,
    bindings: BTreeMap<String, Vec<String>>,
    globs: Vec<Vec<String>>,
    refs: Vec<Ref>,
}

struct Crate {
    root: Rel,
    modules: Vec<Module>,
    /// Every file the module tree reaches.
    files: BTreeSet<String>,
}

/// A path relative to the repository root, with `/` separators.
type Rel = String;

fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

fn rel(p: &Path) -> Rel {
    p.to_string_lossy().replace('\\', "/")
}

impl Crate {
    fn load(repo: &Path, root: &str) -> Crate {
        let mut c = Crate {
            root: root.into(),
            modules: Vec::new(),
            files: BTreeSet::new(),
        };
        let file = PathBuf::from(root);
        c.modules.push(Module {
            file: root.into(),
            dir: file.parent().unwrap().to_path_buf(),
            ..Default::default()
        });
        c.parse_file(repo, &file, 0);
        c
    }

    fn parse_file(&mut self, repo: &Path, file: &Path, module: usize) {
        let text = fs::read_to_string(repo.join(file)).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        self.files.insert(rel(file));
        let toks = tokenize(&text);
        self.parse_items(repo, &toks, 0, toks.len(), module);
    }

    fn child(&mut self, parent: usize, name: &str, file: Rel, dir: PathBuf) -> usize {
        let id = self.modules.len();
        self.modules.push(Module {
            file,
            parent: Some(parent),
            dir,
            ..Default::default()
        });
        self.modules[parent].children.insert(name.into(), id);
        id
    }

    /// The items of a module body `t[start..end]`.
    fn parse_items(&mut self, repo: &Path, t: &[Tok], start: usize, end: usize, m: usize) {
        let mut i = start;
        while i < end {
            let mut cfg_test = false;
            let mut path_attr = None;
            while i < end && t[i].is("#") {
                let mut j = i + 1;
                if t[j].is("!") {
                    j += 1;
                }
                let close = matching(t, j);
                let attr = &t[j + 1..close];
                let words: Vec<&str> = attr.iter().map(|x| x.text.as_str()).collect();
                if words == ["cfg", "(", "test", ")"] {
                    cfg_test = true;
                }
                if words.first() == Some(&"path") && attr.len() == 3 && attr[2].kind == Kind::Str {
                    path_attr = Some(attr[2].text.clone());
                }
                i = close + 1;
            }
            if i >= end {
                break;
            }
            if t[i].is("pub") {
                i += 1;
                if t[i].is("(") {
                    i = matching(t, i) + 1;
                }
            }
            while t[i].is("unsafe") || t[i].is("async") || t[i].is("default") {
                i += 1;
            }
            if t[i].is("extern") && t.get(i + 1).is_some_and(|x| x.kind == Kind::Str) {
                i += 2;
            }
            let word = t[i].text.clone();
            if t[i].kind == Kind::Ident && word == "mod" {
                let name = t[i + 1].text.clone();
                if t[i + 2].is(";") {
                    if !cfg_test {
                        let dir = self.modules[m].dir.clone();
                        let file = match &path_attr {
                            Some(p) => normalise(&PathBuf::from(&self.modules[m].file).parent().unwrap().join(p)),
                            None => {
                                let flat = dir.join(format!("{name}.rs"));
                                if repo.join(&flat).is_file() {
                                    flat
                                } else {
                                    dir.join(&name).join("mod.rs")
                                }
                            }
                        };
                        let stem = file.file_stem().unwrap().to_string_lossy().to_string();
                        let child_dir = if stem == "mod" {
                            file.parent().unwrap().to_path_buf()
                        } else {
                            file.parent().unwrap().join(&stem)
                        };
                        let id = self.child(m, &name, rel(&file), child_dir);
                        self.parse_file(repo, &file, id);
                    }
                    i += 3;
                } else {
                    let close = matching(t, i + 2);
                    if !cfg_test {
                        let dir = self.modules[m].dir.join(&name);
                        let file = self.modules[m].file.clone();
                        let id = self.child(m, &name, file, dir);
                        self.parse_items(repo, t, i + 3, close, id);
                    }
                    i = close + 1;
                }
                continue;
            }
            let item_end = item_end(t, i, end);
            if !cfg_test {
                if let Some(name) = item_name(t, i) {
                    self.modules[m].items.insert(name);
                }
                self.scan_code(t, i, item_end, m);
            }
            i = item_end;
        }
    }

    /// Collects the `use` declarations and the paths of `t[start..end]` into module `m`.
    fn scan_code(&mut self, t: &[Tok], start: usize, end: usize, m: usize) {
        let mut i = start;
        while i < end {
            if t[i].ident() == Some("use") {
                let mut k = i + 1;
                while k < end && !t[k].is(";") {
                    k += 1;
                }
                let line = t[i].line;
                let mut leaves = Vec::new();
                use_tree(&t[i + 1..k], Vec::new(), &mut leaves);
                for leaf in leaves {
                    let module = &mut self.modules[m];
                    if leaf.glob {
                        module.globs.push(leaf.path.clone());
                    } else if let Some(name) = &leaf.name {
                        module.bindings.insert(name.clone(), leaf.path.clone());
                    }
                    module.refs.push(Ref { segs: leaf.path, line });
                }
                i = k + 1;
                continue;
            }
            let starts_path = t[i].kind == Kind::Ident
                && t.get(i + 1).is_some_and(|x| x.is("::"))
                && t.get(i + 2).is_some_and(|x| x.kind == Kind::Ident)
                && !(i > 0 && (t[i - 1].is("::") || t[i - 1].is(".")));
            if starts_path {
                let mut segs = vec![t[i].text.clone()];
                let mut j = i + 1;
                while j + 1 < end && t[j].is("::") && t[j + 1].kind == Kind::Ident {
                    segs.push(t[j + 1].text.clone());
                    j += 2;
                }
                self.modules[m].refs.push(Ref { segs, line: t[i].line });
                i = j;
                continue;
            }
            i += 1;
        }
    }
}

/// The name an item at `t[i]` defines in its module, if it is one that a path can name.
fn item_name(t: &[Tok], i: usize) -> Option<String> {
    let kw = t[i].ident()?;
    let after = |k: usize| t.get(i + k).and_then(|x| x.ident()).map(str::to_string);
    match kw {
        "fn" | "struct" | "enum" | "trait" | "type" | "union" => after(1),
        "const" | "static" => match after(1).as_deref() {
            Some("fn") | Some("unsafe") => after(2),
            Some("mut") => after(2),
            _ => after(1),
        },
        "macro_rules" => after(2),
        _ => None,
    }
}

/// The index just past the item starting at `t[i]` (inside a body ending at `end`).
fn item_end(t: &[Tok], i: usize, end: usize) -> usize {
    // items that end with `;` alone, whatever braces their expression holds
    let semicolon_only = ["use", "const", "static", "type"].iter().any(|k| t[i].is(k))
        && !(t[i].is("const") && t.get(i + 1).is_some_and(|x| x.is("fn") || x.is("unsafe")));
    let mut k = i;
    while k < end {
        let tok = &t[k];
        if tok.is(";") {
            return k + 1;
        }
        if tok.is("(") || tok.is("[") {
            k = matching(t, k) + 1;
            continue;
        }
        if tok.is("{") {
            let close = matching(t, k);
            if semicolon_only {
                k = close + 1;
                continue;
            }
            // a block item, unless a `;` follows the block (`name! { .. };`)
            return if t.get(close + 1).is_some_and(|x| x.is(";")) {
                close + 2
            } else {
                close + 1
            };
        }
        k += 1;
    }
    end
}

/// The leaves of a use tree `t` (without `use` and `;`), each prefixed by `prefix`.
fn use_tree(t: &[Tok], prefix: Vec<String>, out: &mut Vec<UseLeaf>) {
    let mut path = prefix;
    let mut i = 0;
    if t.first().is_some_and(|x| x.is("::")) {
        // `use ::name`: an extern crate
        path.push("::".into());
        i = 1;
    }
    while i < t.len() {
        let tok = &t[i];
        if tok.is("{") {
            let close = matching(t, i);
            let inner = &t[i + 1..close];
            let mut depth = 0;
            let mut from = 0;
            for (k, x) in inner.iter().enumerate() {
                if x.is("{") {
                    depth += 1;
                } else if x.is("}") {
                    depth -= 1;
                } else if x.is(",") && depth == 0 {
                    use_tree(&inner[from..k], path.clone(), out);
                    from = k + 1;
                }
            }
            if from < inner.len() {
                use_tree(&inner[from..], path.clone(), out);
            }
            return;
        }
        if tok.is("*") {
            out.push(UseLeaf {
                path,
                name: None,
                glob: true,
            });
            return;
        }
        if tok.is("::") {
            i += 1;
            continue;
        }
        if let Some(id) = tok.ident() {
            let id = id.to_string();
            let alias = (t.get(i + 1).is_some_and(|x| x.is("as"))).then(|| t[i + 2].text.clone());
            if id == "self" && !path.is_empty() {
                let name = alias.unwrap_or_else(|| path.last().unwrap().clone());
                out.push(UseLeaf {
                    path,
                    name: (name != "_").then_some(name),
                    glob: false,
                });
                return;
            }
            path.push(id.clone());
            let last = alias.is_some() || !t.get(i + 1).is_some_and(|x| x.is("::"));
            if last {
                let name = alias.unwrap_or(id);
                out.push(UseLeaf {
                    path,
                    name: (name != "_").then_some(name),
                    glob: false,
                });
                return;
            }
            i += 1;
            continue;
        }
        i += 1;
    }
}

// ---------------------------------------------------------------------------------------------
// Resolution

/// Where a path leads: the file that defines what it names, and the files whose re-exports it
/// passed through.
#[derive(Default, Debug)]
struct Target {
    definer: Option<Rel>,
    via: Vec<Rel>,
}

impl Crate {
    /// Resolves `segs` as written in module `m`. `None` for a path into another crate (or a
    /// name the resolver does not know: a local variable, a type parameter, an enum's variant
    /// through `Self`).
    fn resolve(&self, m: usize, segs: &[String], seen: &mut BTreeSet<(usize, Vec<String>)>) -> Option<Target> {
        // a loop of bindings (or globs that import each other) names nothing
        if segs.is_empty() || !seen.insert((m, segs.to_vec())) {
            return None;
        }
        let mut cur = m;
        let mut via = Vec::new();
        for (k, seg) in segs.iter().enumerate() {
            let s = seg.as_str();
            if k == 0 && s == "::" {
                return None;
            }
            if k == 0 && s == "crate" {
                cur = 0;
                continue;
            }
            if s == "super" {
                cur = self.modules[cur].parent?;
                continue;
            }
            if s == "self" {
                continue;
            }
            let module = &self.modules[cur];
            // Name lookup within `cur`: the module's own items first (a name defined in the same
            // namespace as a child module cannot exist), then its child modules, its `use`
            // bindings, its glob imports.
            if module.items.contains(s) {
                return Some(Target {
                    definer: Some(module.file.clone()),
                    via,
                });
            }
            if let Some(&child) = module.children.get(s) {
                cur = child;
                continue;
            }
            if let Some(path) = module.bindings.get(s) {
                if path.as_slice() == &segs[k..k + 1] {
                    return None; // `use x;` of an extern crate
                }
                let mut full = path.clone();
                full.extend(segs[k + 1..].iter().cloned());
                let mut t = self.resolve(cur, &full, seen)?;
                if k > 0 || cur != m {
                    via.push(module.file.clone());
                }
                via.append(&mut t.via);
                t.via = via;
                return Some(t);
            }
            for g in &module.globs {
                // a glob of another crate (`rayon::prelude::*`) brings in no name of this one
                let local = |x: &str| {
                    ["crate", "super", "self"].contains(&x)
                        || module.children.contains_key(x)
                        || module.items.contains(x)
                        || module.bindings.contains_key(x)
                };
                if !local(&g[0]) {
                    continue;
                }
                let mut full = g.clone();
                full.extend(segs[k..].iter().cloned());
                if let Some(mut t) = self.resolve(cur, &full, seen) {
                    via.push(module.file.clone());
                    via.append(&mut t.via);
                    t.via = via;
                    return Some(t);
                }
            }
            if k == 0 {
                return None; // another crate, a local variable, a type parameter
            }
            // a name the module tree does not list (a macro, an item of a `macro_rules!` body):
            // the module is what the path names
            return Some(Target {
                definer: Some(module.file.clone()),
                via,
            });
        }
        Some(Target {
            definer: Some(self.modules[cur].file.clone()),
            via,
        })
    }
}

// ---------------------------------------------------------------------------------------------
// The graph

/// One import of a file by another: the paths as written (at most a few) and the first line.
#[derive(Debug, Clone, Default)]
struct Import {
    names: BTreeSet<String>,
    line: usize,
}

type Graph = BTreeMap<Rel, BTreeMap<Rel, Import>>;

/// The file graph: file -> the files that define what it imports, and with `faces`, also the
/// files whose re-exports its paths pass through.
fn graph(crates: &[Crate], faces: bool) -> Graph {
    let mut g: Graph = BTreeMap::new();
    for c in crates {
        for f in &c.files {
            g.entry(f.clone()).or_default();
        }
        for (id, m) in c.modules.iter().enumerate() {
            for r in &m.refs {
                let Some(t) = c.resolve(id, &r.segs, &mut BTreeSet::new()) else {
                    continue;
                };
                let written = r.segs.join("::");
                let through = if faces { t.via.as_slice() } else { &[] };
                for to in t.definer.iter().chain(through) {
                    if *to == m.file {
                        continue;
                    }
                    let e = g.entry(m.file.clone()).or_default().entry(to.clone()).or_default();
                    e.line = if e.names.is_empty() { r.line } else { e.line.min(r.line) };
                    if e.names.len() < 4 {
                        e.names.insert(written.clone());
                    }
                }
            }
        }
    }
    g
}

/// The strongly connected components with more than one file (Tarjan).
fn cycles(g: &Graph) -> Vec<Vec<Rel>> {
    struct State<'a> {
        g: &'a Graph,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on: BTreeSet<&'a str>,
        next: usize,
        out: Vec<Vec<Rel>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a str) {
        s.index.insert(v, s.next);
        s.low.insert(v, s.next);
        s.next += 1;
        s.stack.push(v);
        s.on.insert(v);
        let g = s.g;
        for w in g.get(v).map(|e| e.keys()).into_iter().flatten() {
            let w = w.as_str();
            if !s.index.contains_key(w) {
                visit(s, w);
                let lw = s.low[w];
                let lv = s.low[v];
                s.low.insert(v, lv.min(lw));
            } else if s.on.contains(w) {
                let iw = s.index[w];
                let lv = s.low[v];
                s.low.insert(v, lv.min(iw));
            }
        }
        if s.low[v] == s.index[v] {
            let mut comp = Vec::new();
            loop {
                let w = s.stack.pop().unwrap();
                s.on.remove(w);
                comp.push(w.to_string());
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                s.out.push(comp);
            }
        }
    }
    let mut s = State {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in g.keys() {
        if !s.index.contains_key(v.as_str()) {
            visit(&mut s, v);
        }
    }
    s.out.sort();
    s.out
}

/// A shortest loop through the first file of a strongly connected component, inside it.
fn one_loop(g: &Graph, comp: &[Rel]) -> Vec<Rel> {
    let inside: BTreeSet<&str> = comp.iter().map(String::as_str).collect();
    let start = comp[0].as_str();
    let mut prev: BTreeMap<&str, &str> = BTreeMap::new();
    let mut queue = std::collections::VecDeque::from([start]);
    while let Some(v) = queue.pop_front() {
        for w in g[v].keys().map(String::as_str).filter(|w| inside.contains(w)) {
            if w == start {
                let mut path = vec![v.to_string()];
                let mut x = v;
                while x != start {
                    x = prev[x];
                    path.push(x.to_string());
                }
                path.reverse();
                path.push(start.to_string());
                return path;
            }
            if let std::collections::btree_map::Entry::Vacant(e) = prev.entry(w) {
                e.insert(v);
                queue.push_back(w);
            }
        }
    }
    comp.to_vec()
}

// ---------------------------------------------------------------------------------------------
// The layer table

/// A layer: its number (bottom = 1), its name, and the files and folders (ending in `/`) in it.
struct Layer {
    number: u32,
    name: String,
    places: Vec<String>,
}

/// The rows of the table between `<!-- layers -->` and `<!-- /layers -->` in docs/architecture.md:
/// `| number | name | places |`, places as backticked paths.
fn layers(doc: &str) -> Vec<Layer> {
    let start = doc
        .find("<!-- layers -->")
        .expect("docs/architecture.md: no <!-- layers --> marker");
    let end = doc
        .find("<!-- /layers -->")
        .expect("docs/architecture.md: no <!-- /layers --> marker");
    let mut out = Vec::new();
    for row in doc[start..end].lines().filter(|l| l.trim_start().starts_with('|')) {
        let cells: Vec<&str> = row.trim().trim_matches('|').split('|').map(str::trim).collect();
        let Ok(number) = cells[0].parse::<u32>() else { continue };
        let places = cells[2].split('`').skip(1).step_by(2).map(str::to_string).collect();
        out.push(Layer {
            number,
            name: cells[1].to_string(),
            places,
        });
    }
    out
}

/// The layer of `file`: the most specific place (a file, else the longest folder) that holds it.
fn layer_of<'a>(layers: &'a [Layer], file: &str) -> Option<&'a Layer> {
    let mut best: Option<(&Layer, usize)> = None;
    for l in layers {
        for p in &l.places {
            let fits = if p.ends_with('/') {
                file.starts_with(p.as_str())
            } else {
                file == p
            };
            let weight = if p.ends_with('/') { p.len() } else { usize::MAX };
            if fits && best.map_or(true, |(_, w)| weight > w) {
                best = Some((l, weight));
            }
        }
    }
    best.map(|(l, _)| l)
}

// ---------------------------------------------------------------------------------------------
// The checks

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn load_all() -> Vec<Crate> {
    let repo = repo();
    ["src/lib.rs", "src/main.rs", "python/src/lib.rs"]
        .iter()
        .map(|root| Crate::load(&repo, root))
        .collect()
}

fn describe(g: &Graph, from: &str, to: &str) -> String {
    let e = &g[from][to];
    let names: Vec<&str> = e.names.iter().map(String::as_str).collect();
    format!("{from}:{} -> {to}: {}", e.line, names.join(", "))
}

/// `g` without the known exceptions; an exception that no longer exists in `all` (the graph with
/// the faces passed through, which holds every edge of the other) is an error.
fn checked_graph(g: &Graph, all: &Graph) -> Result<Graph, String> {
    let mut g = g.clone();
    let mut stale = Vec::new();
    for (from, to) in KNOWN_EXCEPTIONS {
        if !all.get(*from).is_some_and(|e| e.contains_key(*to)) {
            stale.push(format!("  ({from:?}, {to:?})"));
        }
        if let Some(e) = g.get_mut(*from) {
            e.remove(*to);
        }
    }
    if stale.is_empty() {
        Ok(g)
    } else {
        Err(format!(
            "these KNOWN_EXCEPTIONS of tests/architecture.rs no longer exist: delete them\n{}",
            stale.join("\n")
        ))
    }
}

#[test]
fn every_source_file_is_in_a_module_tree() {
    let crates = load_all();
    let reached: BTreeSet<&String> = crates.iter().flat_map(|c| c.files.iter()).collect();
    let mut missing = Vec::new();
    for dir in ["src", "baselines", "python/src"] {
        let mut stack = vec![repo().join(dir)];
        while let Some(d) = stack.pop() {
            for entry in fs::read_dir(&d).unwrap() {
                let p = entry.unwrap().path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|e| e == "rs") {
                    let r = rel(p.strip_prefix(repo()).unwrap());
                    if !reached.contains(&r) {
                        missing.push(r);
                    }
                }
            }
        }
    }
    missing.sort();
    assert!(
        missing.is_empty(),
        "source files that no `mod` declaration of {:?} reaches (the check would not read them):\n{}",
        crates.iter().map(|c| c.root.as_str()).collect::<Vec<_>>(),
        missing.join("\n")
    );
}

#[test]
fn no_import_cycle_among_files() {
    let crates = load_all();
    let full = graph(&crates, false);
    if std::env::var_os("IKPATH_PRINT_IMPORTS").is_some() {
        for (from, to) in &full {
            for t in to.keys() {
                println!("{}", describe(&full, from, t));
            }
        }
    }
    let g = checked_graph(&full, &graph(&crates, true)).unwrap_or_else(|e| panic!("{e}"));
    let found = cycles(&g);
    let mut text = String::new();
    for (k, comp) in found.iter().enumerate() {
        let lp = one_loop(&g, comp);
        text += &format!(
            "cycle {}: {} files: {}\n  loop: {}\n",
            k + 1,
            comp.len(),
            comp.join(", "),
            lp.join(" -> ")
        );
        for pair in lp.windows(2) {
            text += &format!("    {}\n", describe(&g, &pair[0], &pair[1]));
        }
    }
    assert!(found.is_empty(), "{} import cycles among files:\n{text}", found.len());
}

#[test]
fn no_import_from_a_lower_layer_into_a_higher_one() {
    let doc = fs::read_to_string(repo().join("docs/architecture.md")).unwrap();
    let table = layers(&doc);
    assert!(!table.is_empty(), "docs/architecture.md: the layer table is empty");
    let full = graph(&load_all(), true);
    let g = checked_graph(&full, &full).unwrap_or_else(|e| panic!("{e}"));
    let unplaced: Vec<&str> = g
        .keys()
        .filter(|f| layer_of(&table, f).is_none())
        .map(String::as_str)
        .collect();
    assert!(
        unplaced.is_empty(),
        "files in no layer of docs/architecture.md (add them to its table):\n{}",
        unplaced.join("\n")
    );
    let mut up = Vec::new();
    for (from, to) in &g {
        let lf = layer_of(&table, from).unwrap();
        for t in to.keys() {
            let lt = layer_of(&table, t).unwrap();
            if lt.number > lf.number {
                up.push(format!(
                    "  {} ({} {} -> {} {})",
                    describe(&g, from, t),
                    lf.number,
                    lf.name,
                    lt.number,
                    lt.name
                ));
            }
        }
    }
    assert!(
        up.is_empty(),
        "{} imports run from a lower layer up to a higher one:\n{}",
        up.len(),
        up.join("\n")
    );
}

/// The check itself, on a small crate written here: a cycle through a re-export and a `super::`
/// path is found, an import up the layers is found, and paths in comments, doc comments, strings,
/// raw strings and `#[cfg(test)]` code are not imports.
#[test]
fn the_check_finds_a_planted_cycle_and_an_upward_import_and_nothing_else() {
    let dir = std::env::temp_dir().join(format!("ikpath-architecture-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(dir.join("src/low")).unwrap();
    let files = [
        ("src/lib.rs", "mod high;\nmod low;\npub use high::High;\n"),
        (
            "src/high.rs",
            "//! uses crate::low::Low in a doc comment\n\
             /// [`crate::low::Low`]\n\
             pub struct High;\n\
             fn f() -> &'static str { let _c = '\"'; \"crate::low::Low\" }\n\
             fn g() -> &'static str { r#\"use crate::low::Low;\"# }\n\
             #[cfg(test)]\nmod tests { use crate::low::Low; }\n",
        ),
        ("src/low/mod.rs", "mod deep;\npub use deep::Low;\n"),
        (
            "src/low/deep.rs",
            "pub struct Low;\nfn up() -> usize { std::mem::size_of::<crate::High>() + back::f() }\nmod back { pub fn f() -> usize { super::super::helper() } }\n",
        ),
    ];
    for (path, text) in files {
        fs::write(dir.join(path), text).unwrap();
    }
    fs::write(
        dir.join("src/low/mod.rs"),
        "mod deep;\npub use deep::Low;\npub(crate) fn helper() -> usize { 1 }\n",
    )
    .unwrap();
    let c = Crate::load(&dir, "src/lib.rs");
    let uses = graph(std::slice::from_ref(&c), false);
    // deep.rs -> high.rs (through the root's re-export), and deep.rs -> low/mod.rs (its helper)
    // <-> low/mod.rs -> deep.rs (the re-export): one cycle
    assert_eq!(
        cycles(&uses),
        vec![vec!["src/low/deep.rs".to_string(), "src/low/mod.rs".to_string()]]
    );
    assert!(uses["src/high.rs"].is_empty(), "{:?}", uses["src/high.rs"]);
    assert!(uses["src/low/deep.rs"].contains_key("src/high.rs"));
    let names = graph(std::slice::from_ref(&c), true);
    assert!(
        names["src/low/deep.rs"].contains_key("src/lib.rs"),
        "the re-export passed through"
    );
    let table = layers(
        "<!-- layers -->\n| layer | name | places |\n|---|---|---|\n| 1 | low | `src/low/` |\n\
         | 2 | high | `src/high.rs` |\n| 3 | root | `src/lib.rs` |\n<!-- /layers -->\n",
    );
    assert_eq!(layer_of(&table, "src/low/deep.rs").map(|l| l.number), Some(1));
    assert_eq!(layer_of(&table, "src/high.rs").map(|l| l.name.as_str()), Some("high"));
    let up: Vec<(&str, &str)> = names
        .iter()
        .flat_map(|(f, to)| to.keys().map(move |t| (f.as_str(), t.as_str())))
        .filter(|(f, t)| layer_of(&table, t).unwrap().number > layer_of(&table, f).unwrap().number)
        .collect();
    assert_eq!(
        up,
        vec![("src/low/deep.rs", "src/high.rs"), ("src/low/deep.rs", "src/lib.rs")]
    );
    fs::remove_dir_all(&dir).unwrap();
}
