//! The page writer: the template (`assets/page.html`), the bundled script (`assets/viewer.js`),
//! three.js's licence and the data as escaped JSON, put together into one HTML file.

use std::path::Path;

use super::data::ViewerData;
use crate::error::{Error, Result};

const TEMPLATE: &str = include_str!("assets/page.html");
const SCRIPT: &str = include_str!("assets/viewer.js");
const THREE_LICENCE: &str = include_str!("assets/THREE_LICENSE");

/// The three.js version bundled into the page (`src/viewer/web/package.json` pins it).
pub const THREE_VERSION: &str = include_str!("assets/THREE_VERSION").trim_ascii_end();

const DATA_MARK: &str = "<!--ikpath:data-->";
const SCRIPT_MARK: &str = "<!--ikpath:script-->";
const LICENCE_MARK: &str = "<!--ikpath:three-licence-->";
const VERSION_MARK: &str = "<!--ikpath:three-version-->";

/// The viewer page of `data`: one self-contained HTML document (no network, works from
/// `file://`), see the [module docs](super). The same data gives the same bytes.
///
/// # Errors
/// The errors of [`ViewerData::validate`].
///
/// # Complexity
/// Linear in the data; the page is about 0.7 MB plus the data (the meshes' bytes times 4/3).
///
/// # Example
/// ```
/// use ikpath::viewer::{to_html, ViewerData, ViewerRobot};
/// let mut data = ViewerData::new("x", ViewerRobot::from_robot(&ikpath::robot::Robot::akb_irv1()));
/// data.robot.name = "</script><b>".into();
/// let page = to_html(&data).unwrap();
/// assert!(page.contains(r"\u003c/script\u003e\u003cb\u003e") && !page.contains("<b>"));
/// ```
pub fn to_html(data: &ViewerData) -> Result<String> {
    data.validate()?;
    let json = serde_json::to_string(data).map_err(|e| Error::invalid_setting("viewer", "data", e.to_string()))?;
    let json = script_safe_json(&json);
    let licence = escape_text(THREE_LICENCE);
    let mut out = String::with_capacity(TEMPLATE.len() + SCRIPT.len() + json.len() + licence.len());
    let mut rest = TEMPLATE;
    for (mark, with) in [
        (VERSION_MARK, THREE_VERSION),
        (LICENCE_MARK, licence.as_str()),
        (DATA_MARK, json.as_str()),
        (SCRIPT_MARK, SCRIPT),
    ] {
        // the template holds each mark once, in this order (tested)
        let (head, tail) = rest.split_once(mark).unwrap_or((rest, ""));
        out.push_str(head);
        out.push_str(with);
        rest = tail;
    }
    out.push_str(rest);
    Ok(out)
}

/// Writes the viewer page of `data` to `path`, atomically ([`crate::fsio::write_file`]): the
/// previous file stays whole until the new one is complete.
///
/// # Errors
/// The errors of [`to_html`]; [`Error::Io`] naming the file when it cannot be written.
///
/// # Example
/// ```
/// use ikpath::viewer::{write_html, ViewerData, ViewerRobot};
/// let f = std::env::temp_dir().join(format!("ikpath-doc-viewer-{}.html", std::process::id()));
/// write_html(&f, &ViewerData::new("x", ViewerRobot::from_robot(&ikpath::robot::Robot::akb_irv1()))).unwrap();
/// assert!(std::fs::read_to_string(&f).unwrap().contains("ikpath-state"));
/// # std::fs::remove_file(&f).unwrap();
/// ```
pub fn write_html(path: impl AsRef<Path>, data: &ViewerData) -> Result<()> {
    let page = to_html(data)?;
    crate::fsio::write_file(path, page.as_bytes())
}

/// JSON that can sit inside `<script type="application/json">`: `<`, `>`, `&`, U+2028 and U+2029
/// as `\u00XX` escapes. They occur only inside JSON strings, where the escape means the same
/// character, so the document parses to the same value; without `<` no `</script` or `<!--` can
/// end or confuse the element.
fn script_safe_json(json: &str) -> String {
    let mut out = String::with_capacity(json.len() + json.len() / 64);
    for c in json.chars() {
        match c {
            '<' => out.push_str("\\u003c"),
            '>' => out.push_str("\\u003e"),
            '&' => out.push_str("\\u0026"),
            '\u{2028}' => out.push_str("\\u2028"),
            '\u{2029}' => out.push_str("\\u2029"),
            c => out.push(c),
        }
    }
    out
}

/// Text for an HTML element's content: `&`, `<`, `>` as entities.
fn escape_text(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viewer::base64::base64_bytes::{decode, encode};
    use crate::viewer::{SceneObject, Transform, ViewerRobot};

    #[test]
    fn base64_matches_rfc4648_vectors_and_round_trips() {
        // RFC 4648 section 10
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(encode(plain.as_bytes()), coded);
            assert_eq!(decode(coded).unwrap(), plain.as_bytes());
        }
        let all: Vec<u8> = (0..=255u8).cycle().take(1000).collect();
        assert_eq!(decode(&encode(&all)).unwrap(), all);
        assert!(decode("Zg=").is_err() && decode("Zg==Zg==").is_err() && decode("Z!==").is_err());
    }

    #[test]
    fn template_has_each_mark_once_in_order() {
        let at: Vec<usize> = [VERSION_MARK, LICENCE_MARK, DATA_MARK, SCRIPT_MARK]
            .iter()
            .map(|m| {
                assert_eq!(TEMPLATE.matches(m).count(), 1, "{m}");
                TEMPLATE.find(m).unwrap()
            })
            .collect();
        assert!(at.windows(2).all(|w| w[0] < w[1]));
    }

    /// The inlined script cannot end its element early or open a comment inside it (build.sh
    /// refuses such a bundle; this checks the committed one).
    #[test]
    fn bundle_is_safe_to_inline() {
        let lower = SCRIPT.to_ascii_lowercase();
        for bad in ["</script", "<script", "<!--"] {
            assert!(!lower.contains(bad), "the bundle contains {bad}");
        }
        assert!(SCRIPT.starts_with(&format!(
            "/* ikpath viewer: three.js {THREE_VERSION} bundled by esbuild"
        )));
        assert_eq!(THREE_VERSION, "0.187.0");
        assert!(THREE_LICENCE.starts_with("The MIT License"));
    }

    /// Names with markup, quotes and line separators reach the page only as JSON string content,
    /// and the JSON parses back to the same data.
    #[test]
    fn hostile_names_stay_inside_the_json() {
        let hostile = "</script><img src=x onerror=alert(1)>&amp;\u{2028}\u{2029}\"'<!--";
        let mut data = ViewerData::new(hostile, ViewerRobot::from_robot(&crate::robot::Robot::akb_irv1()));
        data.robot.name = hostile.into();
        data.robot.links[1].name = hostile.into();
        data.scene.objects.push(SceneObject {
            name: hostile.into(),
            geometry: crate::viewer::Geometry::Sphere { radius: 0.1 },
            pose: Transform::IDENTITY,
            colour: None,
        });
        let page = to_html(&data).unwrap();
        let start = page
            .find("<script type=\"application/json\" id=\"ikpath-data\">")
            .unwrap();
        let body = &page[start..];
        let json_start = body.find('>').unwrap() + 1;
        let json_end = body.find("</script>").unwrap();
        let json = &body[json_start..json_end];
        for c in ['<', '>', '&', '\u{2028}', '\u{2029}'] {
            assert!(!json.contains(c), "{c:?} escaped");
        }
        let back: ViewerData = serde_json::from_str(json).unwrap();
        assert_eq!(back, data);
        assert!(!page.contains("<img"));
        // the script element after the data is the bundle, unbroken
        assert!(body[json_end..].starts_with("</script>\n<script>/* ikpath viewer"));
    }

    #[test]
    fn the_same_data_gives_the_same_bytes() {
        let data = ViewerData::new("x", ViewerRobot::from_robot(&crate::robot::Robot::akb_irv1()));
        assert_eq!(to_html(&data).unwrap(), to_html(&data).unwrap());
    }
}
