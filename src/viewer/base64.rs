//! Base64 for the mesh bytes embedded in a page (serde `with` helpers).

/// Serde adapter: bytes as a standard base64 string (RFC 4648, with padding), as the page's
/// `atob` reads them.
pub(super) mod base64_bytes {
    use serde::{Deserialize, Deserializer, Serializer};

    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

    pub fn encode(bytes: &[u8]) -> String {
        let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
        for chunk in bytes.chunks(3) {
            let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
            let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
            for k in 0..4 {
                if k <= chunk.len() {
                    out.push(char::from(ALPHABET[(n >> (18 - 6 * k)) as usize & 63]));
                } else {
                    out.push('=');
                }
            }
        }
        out
    }

    pub fn decode(text: &str) -> Result<Vec<u8>, String> {
        let t = text.as_bytes();
        if t.len() % 4 != 0 {
            return Err(format!("base64 of {} characters (not a multiple of 4)", t.len()));
        }
        let value = |c: u8, at: usize| -> Result<u32, String> {
            ALPHABET
                .iter()
                .position(|&a| a == c)
                .map(|v| v as u32)
                .ok_or_else(|| format!("base64: character {} at {at} is not in the alphabet", char::from(c)))
        };
        let mut out = Vec::with_capacity(t.len() / 4 * 3);
        for (q, chunk) in t.chunks(4).enumerate() {
            let last = q == t.len() / 4 - 1;
            let pad = chunk.iter().rev().take_while(|&&c| c == b'=').count();
            if pad > 2 || (pad > 0 && !last) {
                return Err(format!("base64: misplaced padding in group {q}"));
            }
            let mut n = 0u32;
            for (k, &c) in chunk.iter().enumerate() {
                let v = if k >= 4 - pad { 0 } else { value(c, q * 4 + k)? };
                n = (n << 6) | v;
            }
            let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
            out.extend_from_slice(&bytes[..3 - pad]);
        }
        Ok(out)
    }

    pub fn serialize<S: Serializer>(bytes: &[u8], s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&encode(bytes))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<u8>, D::Error> {
        let text = String::deserialize(d)?;
        decode(&text).map_err(serde::de::Error::custom)
    }
}
