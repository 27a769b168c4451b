//! Triangle meshes from files: binary and ASCII STL (through `stl_io`), Wavefront OBJ (through
//! `tobj`), each scaled per axis as a URDF `<mesh scale>` or a scene's `scale` says.
//!
//! A mesh file is checked before it is read: its size against [`MAX_MESH_BYTES`]; a binary STL's
//! triangle count (its 84-byte header, read first) against [`MAX_MESH_TRIANGLES`] when the file's
//! size agrees with it; an ASCII STL's facets and an OBJ's faces are counted in the text before
//! they are parsed. Every vertex
//! must be finite after scaling. Coordinates are in the file's own frame and units (metres for
//! ROS packages); a mesh carries no pose, the element that uses it does.
//!
//! STL stores 32-bit floats: the vertices are those floats exactly, widened to `f64`.

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::limits::{MAX_MESH_BYTES, MAX_MESH_TRIANGLES};

/// A triangle mesh, metres, in its file's frame with its scale applied.
///
/// # Example
/// ```
/// use ikpath::geometry::Mesh;
/// let m = Mesh::from_triangles("tetra", vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
///     vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]).unwrap();
/// assert_eq!(m.triangles().len(), 4);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    name: String,
    vertices: Vec<[f64; 3]>,
    triangles: Vec<[u32; 3]>,
}

/// Mesh file formats ikpath reads, by extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    /// `.stl`: binary or ASCII STL (told apart by the file's size against its header count).
    Stl,
    /// `.obj`: Wavefront OBJ (faces triangulated as fans).
    Obj,
}

impl MeshFormat {
    /// The format of a file name, by its extension (case-insensitive); `None` for anything else
    /// (a COLLADA `.dae` is a visual mesh ikpath does not read).
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::MeshFormat;
    /// assert_eq!(MeshFormat::of("a/B.STL".as_ref()), Some(MeshFormat::Stl));
    /// assert_eq!(MeshFormat::of("a/b.dae".as_ref()), None);
    /// ```
    pub fn of(path: &Path) -> Option<MeshFormat> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "stl" => Some(MeshFormat::Stl),
            "obj" => Some(MeshFormat::Obj),
            _ => None,
        }
    }
}

impl Mesh {
    /// Reads a mesh file (STL or OBJ, by extension) and scales it per axis.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming the file for: an extension other than `.stl` / `.obj`, a file
    /// over [`MAX_MESH_BYTES`] or [`MAX_MESH_TRIANGLES`] (refused before its triangles are read), a
    /// malformed file (a binary STL whose size disagrees with its header, an ASCII STL or OBJ that
    /// does not parse), no triangles, a vertex that is not finite after scaling, a vertex index
    /// out of range, a scale factor that is zero or not finite. [`Error::Io`] when it cannot be
    /// opened or read.
    ///
    /// # Complexity
    /// `O(file size)` time and memory.
    ///
    /// # Example
    /// ```
    /// let f = std::env::temp_dir().join(format!("ikpath-doc-mesh-{}.stl", std::process::id()));
    /// std::fs::write(&f, "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n").unwrap();
    /// let m = ikpath::geometry::Mesh::load(&f, [2.0, 2.0, 2.0]).unwrap();
    /// assert_eq!(m.vertices()[1], [2.0, 0.0, 0.0]);
    /// # std::fs::remove_file(&f).unwrap();
    /// ```
    pub fn load(path: &Path, scale: [f64; 3]) -> Result<Mesh> {
        Mesh::check_name_and_scale(path, scale)?;
        let bytes = read_capped(path)?;
        Mesh::parse(path, &bytes, scale)
    }

    /// [`Mesh::load`] on bytes already in memory (a compiled-in file); `path` names it and its
    /// extension chooses the format.
    ///
    /// # Errors
    /// As [`Mesh::load`], without the I/O errors.
    ///
    /// # Example
    /// ```
    /// let stl = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    /// let m = ikpath::geometry::Mesh::from_bytes("t.stl".as_ref(), stl, [1.0; 3]).unwrap();
    /// assert_eq!(m.triangles().len(), 1);
    /// ```
    pub fn from_bytes(path: &Path, bytes: &[u8], scale: [f64; 3]) -> Result<Mesh> {
        Mesh::check_name_and_scale(path, scale)?;
        if bytes.len() as u64 > MAX_MESH_BYTES {
            return Err(Error::InputFile {
                path: path.display().to_string(),
                message: format!("larger than the {MAX_MESH_BYTES} bytes a mesh file may have (tol::MAX_MESH_BYTES)"),
            });
        }
        Mesh::parse(path, bytes, scale)
    }

    fn check_name_and_scale(path: &Path, scale: [f64; 3]) -> Result<MeshFormat> {
        let fail = |message: String| Error::InputFile {
            path: path.display().to_string(),
            message,
        };
        if let Some(i) = scale.iter().position(|s| !s.is_finite() || *s == 0.0) {
            return Err(fail(format!(
                "scale[{i}] = {}: a scale factor is finite and not zero",
                scale[i]
            )));
        }
        MeshFormat::of(path)
            .ok_or_else(|| fail("not a mesh ikpath reads: collision meshes are STL (.stl) or OBJ (.obj)".into()))
    }

    fn parse(path: &Path, bytes: &[u8], scale: [f64; 3]) -> Result<Mesh> {
        let fail = |message: String| Error::InputFile {
            path: path.display().to_string(),
            message,
        };
        let format = Mesh::check_name_and_scale(path, scale)?;
        let (vertices, triangles) = match format {
            MeshFormat::Stl => parse_stl(bytes).map_err(fail)?,
            MeshFormat::Obj => parse_obj(bytes).map_err(fail)?,
        };
        let vertices = vertices
            .into_iter()
            .map(|v| [v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]])
            .collect();
        Mesh::from_triangles(&path.display().to_string(), vertices, triangles).map_err(|e| match e {
            Error::InputFile { message, .. } => fail(message),
            other => other,
        })
    }

    /// A mesh from vertices (metres) and triangles (indices into `vertices`); `name` names it in
    /// errors and reports.
    ///
    /// # Errors
    /// [`Error::InputFile`] naming `name` for no triangles, more than [`MAX_MESH_TRIANGLES`], a
    /// vertex that is not finite, an index out of range.
    ///
    /// # Example
    /// ```
    /// use ikpath::geometry::Mesh;
    /// assert!(Mesh::from_triangles("bad", vec![[0.0; 3]], vec![[0, 0, 1]]).is_err());
    /// ```
    pub fn from_triangles(name: &str, vertices: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> Result<Mesh> {
        let fail = |message: String| Error::InputFile {
            path: name.to_string(),
            message,
        };
        if triangles.is_empty() {
            return Err(fail("holds no triangles".into()));
        }
        if triangles.len() > MAX_MESH_TRIANGLES {
            return Err(fail(format!(
                "{} triangles: more than the {MAX_MESH_TRIANGLES} a mesh may have (tol::MAX_MESH_TRIANGLES)",
                triangles.len()
            )));
        }
        if let Some((i, v)) = vertices
            .iter()
            .enumerate()
            .find(|(_, v)| v.iter().any(|c| !c.is_finite()))
        {
            return Err(fail(format!("vertex {} is not finite ({v:?})", i + 1)));
        }
        if let Some((i, t)) = triangles
            .iter()
            .enumerate()
            .find(|(_, t)| t.iter().any(|&k| k as usize >= vertices.len()))
        {
            return Err(fail(format!(
                "triangle {} refers to vertex {} of {}",
                i + 1,
                t.iter().map(|&k| k as usize + 1).max().unwrap_or(0),
                vertices.len()
            )));
        }
        Ok(Mesh {
            name: name.to_string(),
            vertices,
            triangles,
        })
    }

    /// The file (or name) the mesh came from.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The vertices, metres.
    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }

    /// The triangles, as indices into [`Mesh::vertices`].
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }
}

/// The file's bytes, refused over [`MAX_MESH_BYTES`] before reading.
fn read_capped(path: &Path) -> Result<Vec<u8>> {
    let io = |e: std::io::Error| Error::Io {
        path: path.display().to_string(),
        cause: e,
    };
    let f = std::fs::File::open(path).map_err(io)?;
    let meta = f.metadata().map_err(io)?;
    if meta.is_dir() {
        return Err(Error::InputFile {
            path: path.display().to_string(),
            message: "is a folder, not a mesh file".into(),
        });
    }
    if meta.len() > MAX_MESH_BYTES {
        return Err(Error::InputFile {
            path: path.display().to_string(),
            message: format!(
                "{} bytes: larger than the {MAX_MESH_BYTES} bytes a mesh file may have (tol::MAX_MESH_BYTES)",
                meta.len()
            ),
        });
    }
    let mut bytes = Vec::with_capacity(meta.len().min(84) as usize);
    let mut f = f.take(MAX_MESH_BYTES + 1);
    (&mut f).take(84).read_to_end(&mut bytes).map_err(io)?;
    // a binary STL (its size agrees with its header's count) over the triangle cap is refused
    // before its triangles are read
    if bytes.len() == 84 && MeshFormat::of(path) == Some(MeshFormat::Stl) {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        if 84 + 50 * n == meta.len() && n > MAX_MESH_TRIANGLES as u64 {
            return Err(Error::InputFile {
                path: path.display().to_string(),
                message: format!(
                    "binary STL of {n} triangles (its header): more than the {MAX_MESH_TRIANGLES} a mesh may have (tol::MAX_MESH_TRIANGLES)"
                ),
            });
        }
    }
    f.read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > MAX_MESH_BYTES {
        return Err(Error::InputFile {
            path: path.display().to_string(),
            message: format!("larger than the {MAX_MESH_BYTES} bytes a mesh file may have (tol::MAX_MESH_BYTES)"),
        });
    }
    Ok(bytes)
}

type Parsed = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// Binary when the size is exactly `84 + 50 n` for the header's `n` (some exporters begin a binary
/// header with `solid`, so the first word cannot tell); ASCII when the text begins with `solid`.
fn parse_stl(bytes: &[u8]) -> std::result::Result<Parsed, String> {
    let binary_count = (bytes.len() >= 84).then(|| u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]));
    let is_binary = binary_count.is_some_and(|n| 84 + 50 * n as u64 == bytes.len() as u64);
    let skip = bytes.iter().take_while(|b| b.is_ascii_whitespace()).count();
    let text_start = bytes[skip..].starts_with(b"solid");
    let mesh = if is_binary || !text_start {
        let Some(n) = binary_count else {
            return Err(format!(
                "not a readable STL: not ASCII ('solid'), nor binary ({} bytes, less than its 84-byte header)",
                bytes.len()
            ));
        };
        if !is_binary {
            return Err(format!(
                "not a readable STL: not ASCII ('solid'), nor binary ({n} triangles in its header need {} bytes, not {})",
                84 + 50 * n as u64,
                bytes.len()
            ));
        }
        // stl_io tells ASCII from binary by a leading "solid": hide it from a binary header
        let mut owned = bytes.to_vec();
        owned[..5].fill(b' ');
        stl_io::read_stl(&mut std::io::Cursor::new(owned)).map_err(|e| format!("not a readable binary STL: {e}"))?
    } else {
        let text = std::str::from_utf8(bytes).map_err(|_| "not a readable ASCII STL: not UTF-8 text".to_string())?;
        let facets = text.lines().filter(|l| l.trim_start().starts_with("facet")).count();
        if facets > MAX_MESH_TRIANGLES {
            return Err(format!(
                "ASCII STL of {facets} facets: more than the {MAX_MESH_TRIANGLES} triangles a mesh may have (tol::MAX_MESH_TRIANGLES)"
            ));
        }
        // stl_io wants "solid " with a space at the very start; the name after it is optional
        let mut owned = b"solid ".to_vec();
        owned.extend_from_slice(&bytes[skip + 5..]);
        stl_io::read_stl(&mut std::io::Cursor::new(owned)).map_err(|e| format!("not a readable ASCII STL: {e}"))?
    };
    let vertices = mesh.vertices.iter().map(|v| v.0.map(f64::from)).collect();
    let mut triangles = Vec::with_capacity(mesh.faces.len());
    for f in &mesh.faces {
        // stl_io's indices come from its own vertex table, which holds at most 3 per triangle
        triangles.push(f.vertices.map(|k| k as u32));
    }
    Ok((vertices, triangles))
}

fn parse_obj(bytes: &[u8]) -> std::result::Result<Parsed, String> {
    let text = std::str::from_utf8(bytes).map_err(|_| "not a readable OBJ: not UTF-8 text".to_string())?;
    let mut count: usize = 0;
    for line in text.lines() {
        let mut words = line.split_whitespace();
        if words.next() == Some("f") {
            count = count.saturating_add(words.count().saturating_sub(2));
        }
    }
    if count > MAX_MESH_TRIANGLES {
        return Err(format!(
            "OBJ of {count} triangles (its faces as fans): more than the {MAX_MESH_TRIANGLES} a mesh may have (tol::MAX_MESH_TRIANGLES)"
        ));
    }
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _materials) = tobj::load_obj_buf(&mut std::io::BufReader::new(bytes), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| format!("not a readable OBJ: {e}"))?;
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for m in &models {
        let base = vertices.len();
        if base + m.mesh.positions.len() / 3 > u32::MAX as usize {
            return Err("not a readable OBJ: too many vertices".into());
        }
        vertices.extend(m.mesh.positions.chunks_exact(3).map(|c| [c[0], c[1], c[2]]));
        for t in m.mesh.indices.chunks_exact(3) {
            triangles.push([t[0] + base as u32, t[1] + base as u32, t[2] + base as u32]);
        }
    }
    Ok((vertices, triangles))
}

/// Where a mesh file came from: the reference as written (a URI or a relative name) and the file it
/// resolved to.
///
/// # Example
/// ```
/// let s = ikpath::geometry::MeshSource { uri: "package://p/m.stl".into(), file: "/x/p/m.stl".into() };
/// assert!(s.file.ends_with("m.stl"));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MeshSource {
    /// The reference as the file wrote it.
    pub uri: String,
    /// The file it names.
    pub file: PathBuf,
}
