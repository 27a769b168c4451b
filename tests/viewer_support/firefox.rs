//! Headless Firefox for the viewer tests, driven over WebDriver BiDi (the W3C protocol Firefox
//! serves on `--remote-debugging-port`): load a page at a query, wait until it has written its
//! state document (`<pre id="ikpath-state">`, SPEC 8.4), read it, the DOM and a screenshot.
//!
//! WebGL: headless Firefox finds no GL driver on a machine without a display unless Mesa is asked
//! for a surfaceless EGL context (`EGL_PLATFORM=surfaceless`, `MOZ_WEBGL_FORCE_EGL=1`, the llvmpipe
//! software rasteriser): set here, so the page renders as on a desktop.
//!
//! One browser per [`Firefox`], closed when it is dropped; its calls are serialised (one page at a
//! time).

use std::io::{BufRead, BufReader};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use serde_json::{json, Value};
use tungstenite::stream::MaybeTlsStream;
use tungstenite::{Message, WebSocket};

use super::{file_url, Image};

/// The longest a page may take to write its state (a hung page fails the test).
const READY_TIMEOUT: Duration = Duration::from_secs(120);

/// The longest Firefox may take to start and listen.
const START_TIMEOUT: Duration = Duration::from_secs(60);

/// Preferences of the throw-away profile: no first-run pages, no network chatter.
const USER_JS: &str = r#"user_pref("browser.shell.checkDefaultBrowser", false);
user_pref("browser.startup.homepage_override.mstone", "ignore");
user_pref("datareporting.policy.dataSubmissionEnabled", false);
user_pref("toolkit.telemetry.enabled", false);
user_pref("app.update.disabledForTesting", true);
user_pref("app.normandy.enabled", false);
user_pref("messaging-system.rsexperimentloader.enabled", false);
user_pref("webgl.force-enabled", true);
"#;

struct Session {
    child: Child,
    ws: WebSocket<MaybeTlsStream<TcpStream>>,
    context: String,
    next_id: u64,
    _profile: tempfile::TempDir,
}

/// A headless Firefox with one browsing context.
pub struct Firefox {
    session: Mutex<Session>,
}

impl Firefox {
    /// `IKPATH_FIREFOX`, else the first of `firefox-esr`, `firefox` that answers `--version`,
    /// started headless. Panics with how to install one: these tests never pass without it.
    pub fn start() -> Firefox {
        let candidates: Vec<PathBuf> = match std::env::var_os("IKPATH_FIREFOX") {
            Some(b) => vec![PathBuf::from(b)],
            None => ["firefox-esr", "firefox"].iter().map(PathBuf::from).collect(),
        };
        let binary = candidates
            .into_iter()
            .find(|b| {
                Command::new(b)
                    .arg("--version")
                    .stdout(Stdio::null())
                    .stderr(Stdio::null())
                    .status()
                    .is_ok_and(|s| s.success())
            })
            .unwrap_or_else(|| {
                panic!(
                    "the Firefox viewer tests need headless Firefox and found none: install it with \
                     `apt-get install -y firefox-esr` (Debian; .ci/run does this when `command -v \
                     firefox-esr` fails), or set IKPATH_FIREFOX to a Firefox binary"
                )
            });
        let profile = tempfile::tempdir().unwrap();
        std::fs::write(profile.path().join("user.js"), USER_JS).unwrap();
        let mut child = Command::new(&binary)
            .args(["--headless", "--no-remote", "--profile"])
            .arg(profile.path())
            .args(["--remote-debugging-port", "0", "about:blank"])
            .env("MOZ_HEADLESS", "1")
            .env("EGL_PLATFORM", "surfaceless")
            .env("MOZ_WEBGL_FORCE_EGL", "1")
            .env("GALLIUM_DRIVER", "llvmpipe")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("firefox starts");
        // the WebSocket address is on stderr; the rest of stderr is drained in the background
        let (tx, rx) = std::sync::mpsc::channel();
        let stderr = child.stderr.take().unwrap();
        std::thread::spawn(move || {
            let mut sent = false;
            for line in BufReader::new(stderr).lines() {
                let Ok(line) = line else { break };
                if !sent {
                    if let Some(at) = line.find("ws://") {
                        let _ = tx.send(line[at..].trim().to_string());
                        sent = true;
                    }
                }
            }
        });
        let address = rx.recv_timeout(START_TIMEOUT).unwrap_or_else(|_| {
            let _ = child.kill();
            panic!("firefox did not listen for WebDriver BiDi within {START_TIMEOUT:?}")
        });
        let (ws, _) = tungstenite::connect(format!("{address}/session")).expect("a BiDi WebSocket");
        if let MaybeTlsStream::Plain(s) = ws.get_ref() {
            s.set_read_timeout(Some(READY_TIMEOUT)).unwrap();
        }
        let mut session = Session {
            child,
            ws,
            context: String::new(),
            next_id: 0,
            _profile: profile,
        };
        session.call("session.new", json!({ "capabilities": {} }));
        let tree = session.call("browsingContext.getTree", json!({}));
        session.context = tree["contexts"][0]["context"]
            .as_str()
            .expect("a browsing context")
            .to_string();
        Firefox {
            session: Mutex::new(session),
        }
    }

    /// The page's state document at `query`, once written (`ready` true, or false with an
    /// `error`). A page that is ready has shown no warning.
    pub fn state(&self, page: &Path, query: &str) -> Value {
        let mut s = self.lock();
        s.load(page, query, None);
        let state = s.wait_state(page, query);
        if state["ready"] == Value::Bool(true) {
            let warning = s.eval("document.querySelector('.warning')?.textContent ?? ''");
            assert_eq!(warning, "", "{} ?{query} warns", page.display());
        }
        state
    }

    /// The serialised DOM (`document.documentElement.outerHTML`) of `page` at `query`, once its
    /// state is written.
    pub fn dom(&self, page: &Path, query: &str) -> String {
        let mut s = self.lock();
        s.load(page, query, None);
        s.wait_state(page, query);
        s.eval("document.documentElement.outerHTML")
    }

    /// The state and a screenshot of `page` at `query` in a viewport of `width` x `height` CSS
    /// pixels (the state's camera is the screenshot's).
    pub fn state_and_screenshot(&self, page: &Path, query: &str, width: u32, height: u32) -> (Value, Image) {
        let mut s = self.lock();
        s.load(page, query, Some((width, height)));
        let state = s.wait_state(page, query);
        // two frames after the state, so that the canvas holds the pose the state reports
        s.eval_async("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => r(''))))");
        let context = s.context.clone();
        let shot = s.call(
            "browsingContext.captureScreenshot",
            json!({ "context": context, "origin": "viewport" }),
        );
        let png = decode_base64(shot["data"].as_str().expect("screenshot data"));
        (state, Image::from_png(&png))
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Session> {
        self.session.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Session {
    /// Sends one command and returns its `result`; panics on an error answer.
    fn call(&mut self, method: &str, params: Value) -> Value {
        self.next_id += 1;
        let id = self.next_id;
        let text = json!({ "id": id, "method": method, "params": params }).to_string();
        self.ws.send(Message::Text(text.into())).expect("BiDi send");
        loop {
            let m = self.ws.read().unwrap_or_else(|e| panic!("BiDi {method}: {e}"));
            let Message::Text(t) = m else { continue };
            let v: Value = serde_json::from_str(t.as_str()).expect("BiDi JSON");
            if v["id"] != json!(id) {
                continue; // an event
            }
            assert_eq!(v["type"], "success", "BiDi {method} failed: {v}");
            return v["result"].clone();
        }
    }

    fn load(&mut self, page: &Path, query: &str, viewport: Option<(u32, u32)>) {
        let context = self.context.clone();
        let (width, height) = viewport.unwrap_or((1280, 800));
        self.call(
            "browsingContext.setViewport",
            json!({ "context": context, "viewport": { "width": width, "height": height } }),
        );
        self.call(
            "browsingContext.navigate",
            json!({ "context": context, "url": file_url(page, query), "wait": "complete" }),
        );
    }

    /// A string expression's value in the page.
    fn eval(&mut self, expression: &str) -> String {
        self.evaluate(expression, false)
    }

    fn eval_async(&mut self, expression: &str) -> String {
        self.evaluate(expression, true)
    }

    fn evaluate(&mut self, expression: &str, await_promise: bool) -> String {
        let context = self.context.clone();
        let r = self.call(
            "script.evaluate",
            json!({ "expression": expression, "target": { "context": context }, "awaitPromise": await_promise }),
        );
        assert_eq!(r["type"], "success", "{expression}: {r}");
        r["result"]["value"].as_str().unwrap_or_default().to_string()
    }

    /// Polls the state element until it holds a document with a boolean `ready`.
    fn wait_state(&mut self, page: &Path, query: &str) -> Value {
        let start = Instant::now();
        loop {
            let text = self.eval("document.getElementById('ikpath-state')?.textContent ?? ''");
            if let Ok(v) = serde_json::from_str::<Value>(&text) {
                if v["ready"].is_boolean() {
                    return v;
                }
            }
            assert!(
                start.elapsed() < READY_TIMEOUT,
                "{} ?{query}: no state within {READY_TIMEOUT:?} in Firefox (last: {})",
                page.display(),
                &text[..text.len().min(300)]
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        self.next_id += 1;
        let close = json!({ "id": self.next_id, "method": "browser.close", "params": {} }).to_string();
        let _ = self.ws.send(Message::Text(close.into()));
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(10) {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Standard base64 (RFC 4648, with padding), as BiDi sends screenshots.
fn decode_base64(s: &str) -> Vec<u8> {
    let value = |c: u8| -> u32 {
        match c {
            b'A'..=b'Z' => u32::from(c - b'A'),
            b'a'..=b'z' => u32::from(c - b'a') + 26,
            b'0'..=b'9' => u32::from(c - b'0') + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        }
    };
    let bytes: Vec<u8> = s.bytes().filter(|c| !c.is_ascii_whitespace()).collect();
    let mut out = Vec::with_capacity(bytes.len() / 4 * 3);
    for chunk in bytes.chunks(4) {
        let pad = chunk.iter().filter(|&&c| c == b'=').count();
        let n = chunk
            .iter()
            .map(|&c| if c == b'=' { 0 } else { value(c) })
            .fold(0u32, |acc, v| (acc << 6) | v);
        let n = n << (6 * (4 - chunk.len()));
        let three = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&three[..3 - pad]);
    }
    out
}
