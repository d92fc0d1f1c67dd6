//! A tiny allocation-free JSON scanner: just enough to walk a safetensors header.
//! Strings are returned as raw slices between the quotes (escapes kept as written).
#![forbid(unsafe_code)]

use crate::error::{Error, Result};

/// Nesting deeper than this is refused, so hostile headers cannot exhaust the stack.
const MAX_DEPTH: usize = 32;

/// A cursor over JSON text.
#[derive(Clone)]
pub(crate) struct Cursor<'a> {
    s: &'a [u8],
    pos: usize,
}

fn bad(why: &'static str) -> Error {
    Error::InvalidFile(why)
}

impl<'a> Cursor<'a> {
    pub(crate) fn new(s: &'a str) -> Self {
        Cursor {
            s: s.as_bytes(),
            pos: 0,
        }
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.pos).copied()
    }

    pub(crate) fn skip_ws(&mut self) {
        while let Some(b' ' | b'\t' | b'\n' | b'\r') = self.peek() {
            self.pos += 1;
        }
    }

    /// Skips whitespace, then consumes `c` if it comes next.
    pub(crate) fn eat(&mut self, c: u8) -> bool {
        self.skip_ws();
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    pub(crate) fn expect(&mut self, c: u8, why: &'static str) -> Result<()> {
        if self.eat(c) {
            Ok(())
        } else {
            Err(bad(why))
        }
    }

    pub(crate) fn at_end(&mut self) -> bool {
        self.skip_ws();
        self.pos == self.s.len()
    }

    /// A string's raw contents (between the quotes, escapes not decoded).
    pub(crate) fn string(&mut self) -> Result<&'a str> {
        self.expect(b'"', "expected a string")?;
        let start = self.pos;
        loop {
            match self.peek() {
                None => return Err(bad("unterminated string in header")),
                Some(b'"') => break,
                Some(b'\\') => self.pos += 2,
                Some(c) if c < 0x20 => return Err(bad("control character in header string")),
                Some(_) => self.pos += 1,
            }
        }
        if self.pos > self.s.len() {
            return Err(bad("unterminated string in header"));
        }
        let raw = &self.s[start..self.pos];
        self.pos += 1;
        // The input came from a &str and we cut at ASCII quotes, so this cannot fail.
        core::str::from_utf8(raw).map_err(|_| bad("header is not UTF-8"))
    }

    /// A non-negative integer that fits in `u64`.
    pub(crate) fn uint(&mut self) -> Result<u64> {
        self.skip_ws();
        let start = self.pos;
        let mut v: u64 = 0;
        while let Some(c @ b'0'..=b'9') = self.peek() {
            v = v
                .checked_mul(10)
                .and_then(|v| v.checked_add(u64::from(c - b'0')))
                .ok_or(bad("integer overflow in header"))?;
            self.pos += 1;
        }
        if self.pos == start {
            return Err(bad("expected a non-negative integer"));
        }
        if let Some(b'.' | b'e' | b'E') = self.peek() {
            return Err(bad("expected an integer, found a fraction"));
        }
        Ok(v)
    }

    /// Skips any one value.
    /// Skips an object whose values hold no object (`{...}` with strings, numbers and
    /// arrays), to just past its closing brace, without checking it (it was checked once).
    pub(crate) fn skip_flat_object(&mut self) -> Result<()> {
        self.skip_ws();
        let b = self.s;
        let mut i = self.pos;
        let mut in_string = false;
        while i < b.len() {
            match (in_string, b[i]) {
                (true, b'\\') => i += 1,
                (_, b'"') => in_string = !in_string,
                (false, b'}') => {
                    self.pos = i + 1;
                    return Ok(());
                }
                _ => {}
            }
            i += 1;
        }
        Err(bad("unterminated object"))
    }

    pub(crate) fn skip_value(&mut self) -> Result<()> {
        self.skip_value_at(0)
    }

    fn skip_value_at(&mut self, depth: usize) -> Result<()> {
        if depth > MAX_DEPTH {
            return Err(bad("header nested too deeply"));
        }
        self.skip_ws();
        match self.peek() {
            Some(b'"') => self.string().map(|_| ()),
            Some(b'{') => {
                self.pos += 1;
                if self.eat(b'}') {
                    return Ok(());
                }
                loop {
                    self.string()?;
                    self.expect(b':', "expected ':' in object")?;
                    self.skip_value_at(depth + 1)?;
                    if self.eat(b'}') {
                        return Ok(());
                    }
                    self.expect(b',', "expected ',' or '}' in object")?;
                }
            }
            Some(b'[') => {
                self.pos += 1;
                if self.eat(b']') {
                    return Ok(());
                }
                loop {
                    self.skip_value_at(depth + 1)?;
                    if self.eat(b']') {
                        return Ok(());
                    }
                    self.expect(b',', "expected ',' or ']' in array")?;
                }
            }
            Some(b'-' | b'0'..=b'9') => {
                let start = self.pos;
                while let Some(b'-' | b'+' | b'.' | b'e' | b'E' | b'0'..=b'9') = self.peek() {
                    self.pos += 1;
                }
                if self.pos == start {
                    return Err(bad("bad number"));
                }
                Ok(())
            }
            _ => {
                for word in [&b"true"[..], b"false", b"null"] {
                    if self.s[self.pos..].starts_with(word) {
                        self.pos += word.len();
                        return Ok(());
                    }
                }
                Err(bad("unexpected token in header"))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skips_nested_values_and_reads_integers() {
        let mut c = Cursor::new(r#" {"a": [1, 2.5e3, "x\"y"], "b": {"c": null, "d": true}} 42"#);
        c.skip_value().unwrap();
        assert_eq!(c.uint().unwrap(), 42);
        assert!(c.at_end());
    }

    #[test]
    fn refuses_deep_nesting_and_garbage() {
        let deep = "[".repeat(100);
        assert!(Cursor::new(&deep).skip_value().is_err());
        assert!(Cursor::new("nope").skip_value().is_err());
        assert!(Cursor::new("\"open").string().is_err());
        assert!(Cursor::new("99999999999999999999999").uint().is_err());
        assert!(Cursor::new("1.5").uint().is_err());
    }
}
