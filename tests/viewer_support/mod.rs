//! Headless Chromium for the viewer tests: load a page at a query and read its state document
//! (`<pre id="ikpath-state">`, SPEC 8.4) from the DOM Chromium dumps, or take a screenshot; the
//! same of headless Firefox in [`firefox`].
//! Included with `#[path]` by `tests/viewer_browser.rs`.

#![allow(dead_code)] // each including target uses part of it

pub mod firefox;
pub mod urdf;

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Condvar, Mutex};
use std::time::{Duration, Instant};

/// The longest a single page load may take in wall time before the test fails (a hung browser).
const LOAD_TIMEOUT: Duration = Duration::from_secs(150);

/// At most this many browsers run at once (`IKPATH_BROWSERS`, default the number of cores, at
/// least 2): the test threads start page loads in parallel, and a browser is CPU-bound.
fn max_browsers() -> usize {
    std::env::var("IKPATH_BROWSERS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()).max(2))
}

/// A running browser's slot, returned when dropped.
struct Slot;

static SLOTS: (Mutex<usize>, Condvar) = (Mutex::new(0), Condvar::new());

impl Slot {
    fn take() -> Slot {
        let (lock, cv) = &SLOTS;
        let mut busy = lock.lock().unwrap_or_else(|e| e.into_inner());
        while *busy >= max_browsers() {
            busy = cv.wait(busy).unwrap_or_else(|e| e.into_inner());
        }
        *busy += 1;
        Slot
    }
}

impl Drop for Slot {
    fn drop(&mut self) {
        let (lock, cv) = &SLOTS;
        *lock.lock().unwrap_or_else(|e| e.into_inner()) -= 1;
        cv.notify_one();
    }
}

/// A Chromium binary that runs headless here.
#[derive(Debug, Clone)]
pub struct Browser {
    binary: PathBuf,
}

impl Browser {
    /// `IKPATH_CHROMIUM`, else the first of `chromium`, `chromium-browser`, `google-chrome` that
    /// answers `--version`. Panics with how to install one: these tests never pass without it.
    pub fn find() -> Browser {
        let candidates: Vec<PathBuf> = match std::env::var_os("IKPATH_CHROMIUM") {
            Some(b) => vec![PathBuf::from(b)],
            None => ["chromium", "chromium-browser", "google-chrome"]
                .iter()
                .map(PathBuf::from)
                .collect(),
        };
        for binary in candidates {
            let ok = Command::new(&binary)
                .arg("--version")
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .status()
                .is_ok_and(|s| s.success());
            if ok {
                return Browser { binary };
            }
        }
        panic!(
            "the viewer tests need headless Chromium and found none: install it with \
             `apt-get install -y chromium` (Debian; .ci/run does this when `command -v chromium` fails), \
             or set IKPATH_CHROMIUM to a Chromium or Chrome binary"
        );
    }

    fn run(&self, extra: &[String], url: &str) -> (String, Duration) {
        let _slot = Slot::take();
        let profile = tempfile::tempdir().unwrap();
        let mut cmd = Command::new(&self.binary);
        cmd.args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--enable-unsafe-swiftshader",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-extensions",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
            "--mute-audio",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(extra)
        .arg(url)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
        let start = Instant::now();
        let mut child = cmd.spawn().expect("chromium starts");
        let mut stdout = child.stdout.take().unwrap();
        let mut stderr = child.stderr.take().unwrap();
        let out_reader = std::thread::spawn(move || {
            let mut s = String::new();
            stdout.read_to_string(&mut s).map(|_| s)
        });
        let err_reader = std::thread::spawn(move || {
            let mut s = String::new();
            let _ = stderr.read_to_string(&mut s);
            s
        });
        let status = loop {
            if let Some(status) = child.try_wait().unwrap() {
                break status;
            }
            if start.elapsed() > LOAD_TIMEOUT {
                let _ = child.kill();
                let _ = child.wait();
                panic!("chromium did not finish {url} within {LOAD_TIMEOUT:?}");
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        let out = out_reader.join().unwrap().expect("chromium's stdout is UTF-8");
        let err = err_reader.join().unwrap();
        assert!(status.success(), "chromium failed on {url} ({status}): {}", tail(&err));
        (out, start.elapsed())
    }

    /// The DOM of `page` loaded with `query` (`t=1.5&strategy=exact`) after `budget_ms` of virtual
    /// time, and the wall time it took.
    pub fn dump_dom(&self, page: &Path, query: &str, budget_ms: u32) -> (String, Duration) {
        let url = file_url(page, query);
        self.run(
            &[format!("--virtual-time-budget={budget_ms}"), "--dump-dom".into()],
            &url,
        )
    }

    /// [`Browser::dump_dom`] in a window of `width` x `height` CSS pixels (the size of
    /// [`Browser::screenshot`], so that the state's camera is the screenshot's).
    pub fn dump_dom_sized(&self, page: &Path, query: &str, width: u32, height: u32) -> (String, Duration) {
        let url = file_url(page, query);
        self.run(
            &[
                "--virtual-time-budget=3000".into(),
                format!("--window-size={width},{height}"),
                "--dump-dom".into(),
            ],
            &url,
        )
    }

    /// The page's state document at `query` ([`state_of`]).
    /// A page that is ready has shown no warning (every embedded mesh decoded, every shape drawn).
    pub fn state(&self, page: &Path, query: &str) -> serde_json::Value {
        let (dom, _) = self.dump_dom(page, query, 3000);
        let state = state_of(&dom).unwrap_or_else(|e| panic!("{} ?{query}: {e}", page.display()));
        if state["ready"] == serde_json::Value::Bool(true) {
            if let Some(at) = dom.find("class=\"warning\"") {
                panic!(
                    "{} ?{query} warns: {}",
                    page.display(),
                    &dom[at..(at + 300).min(dom.len())]
                );
            }
        }
        state
    }

    /// A screenshot of `page` at `query`, `width` x `height` CSS pixels: RGBA rows.
    pub fn screenshot(&self, page: &Path, query: &str, width: u32, height: u32) -> Image {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("shot.png");
        let url = file_url(page, query);
        self.run(
            &[
                "--virtual-time-budget=3000".into(),
                format!("--window-size={width},{height}"),
                format!("--screenshot={}", file.display()),
            ],
            &url,
        );
        Image::read(&file)
    }
}

/// `file://` URL of a page with a query.
pub fn file_url(page: &Path, query: &str) -> String {
    let abs = std::fs::canonicalize(page).unwrap();
    let mut url = String::from("file://");
    for c in abs.to_str().unwrap().chars() {
        match c {
            'a'..='z' | 'A'..='Z' | '0'..='9' | '/' | '-' | '_' | '.' | '~' => url.push(c),
            c => {
                let mut b = [0u8; 4];
                for byte in c.encode_utf8(&mut b).bytes() {
                    url.push_str(&format!("%{byte:02X}"));
                }
            }
        }
    }
    if !query.is_empty() {
        url.push('?');
        url.push_str(query);
    }
    url
}

/// The JSON of `<pre id="ikpath-state">` in a dumped DOM, its text unescaped.
pub fn state_of(dom: &str) -> Result<serde_json::Value, String> {
    const OPEN: &str = "<pre id=\"ikpath-state\">";
    let start = dom.find(OPEN).ok_or("no <pre id=\"ikpath-state\"> in the DOM")? + OPEN.len();
    let len = dom[start..].find("</pre>").ok_or("the state element is not closed")?;
    let text = unescape(&dom[start..start + len]);
    if text.is_empty() {
        return Err("the state element is empty: the page did not finish".into());
    }
    serde_json::from_str(&text).map_err(|e| format!("state is not JSON ({e}): {}", &text[..text.len().min(300)]))
}

/// HTML text unescaped (the entities Chromium's serializer writes in text: `&amp; &lt; &gt;
/// &nbsp;`, and numeric ones).
pub fn unescape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(i) = rest.find('&') {
        out.push_str(&rest[..i]);
        rest = &rest[i..];
        let end = rest.find(';').unwrap_or(0);
        let entity = &rest[1..end.max(1)];
        let c = match entity {
            "amp" => Some('&'),
            "lt" => Some('<'),
            "gt" => Some('>'),
            "quot" => Some('"'),
            "apos" | "#39" => Some('\''),
            "nbsp" => Some('\u{a0}'),
            e if e.starts_with("#x") => u32::from_str_radix(&e[2..], 16).ok().and_then(char::from_u32),
            e if e.starts_with('#') => e[1..].parse().ok().and_then(char::from_u32),
            _ => None,
        };
        match c {
            Some(c) if end > 0 => {
                out.push(c);
                rest = &rest[end + 1..];
            }
            _ => {
                out.push('&');
                rest = &rest[1..];
            }
        }
    }
    out.push_str(rest);
    out
}

fn tail(s: &str) -> &str {
    let n = s.len();
    let mut start = n.saturating_sub(1500);
    while !s.is_char_boundary(start) {
        start += 1;
    }
    &s[start..]
}

/// An RGBA image.
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Image {
    fn read(file: &Path) -> Image {
        Image::from_png(&std::fs::read(file).expect("a screenshot file"))
    }

    /// A PNG file's bytes decoded (8-bit RGB or RGBA).
    pub fn from_png(bytes: &[u8]) -> Image {
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = decoder.read_info().expect("a PNG");
        let mut buf = vec![0; reader.output_buffer_size().expect("a size")];
        let info = reader.next_frame(&mut buf).expect("a PNG frame");
        buf.truncate(info.buffer_size());
        let channels = match info.color_type {
            png::ColorType::Rgba => 4,
            png::ColorType::Rgb => 3,
            other => panic!("screenshot colour type {other:?}"),
        };
        assert_eq!(info.bit_depth, png::BitDepth::Eight);
        let rgba = if channels == 4 {
            buf
        } else {
            buf.chunks(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect()
        };
        Image {
            width: info.width,
            height: info.height,
            rgba,
        }
    }

    /// The pixel at (x, y), RGB.
    pub fn at(&self, x: u32, y: u32) -> [u8; 3] {
        let i = ((y * self.width + x) * 4) as usize;
        [self.rgba[i], self.rgba[i + 1], self.rgba[i + 2]]
    }

    /// How many distinct RGB colours the image has.
    pub fn distinct_colours(&self) -> usize {
        let mut set = std::collections::HashSet::new();
        for p in self.rgba.chunks(4) {
            set.insert([p[0], p[1], p[2]]);
        }
        set.len()
    }

    /// Writes it as PNG.
    pub fn write(&self, file: &Path) {
        let w = std::io::BufWriter::new(std::fs::File::create(file).unwrap());
        let mut e = png::Encoder::new(w, self.width, self.height);
        e.set_color(png::ColorType::Rgba);
        e.set_depth(png::BitDepth::Eight);
        e.set_compression(png::Compression::High);
        e.write_header().unwrap().write_image_data(&self.rgba).unwrap();
    }
}
