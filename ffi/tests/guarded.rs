//! The header's "a Rust panic is caught at the boundary and returned as TM_PANIC", read from
//! the source: every function `include/transmomo.h` declares is exported by `ffi/src`, and
//! each exported body either runs inside `boundary::guard` (or `catch_unwind`, the `_free`
//! functions that return nothing), or forwards to crate functions that do, or is one of the
//! constant queries listed below. A new export that skips the boundary fails this test.

use std::collections::BTreeMap;

/// Exports that return no status and cannot panic: a constant, or a lookup in a fixed table.
const CONSTANT: &[&str] = &[
    "tm_version_number",
    "tm_version_string",
    "tm_abi_version",
    "tm_status_str",
];

/// Crate functions that forwarders may call before the boundary, read as total (a `match`
/// on an integer, nothing that indexes, unwraps or allocates).
const TOTAL: &[&str] = &["part"];

/// `src` with comments, string and character literals blanked (so braces inside them do
/// not count), same length.
fn code_only(src: &str) -> String {
    let b = src.as_bytes();
    let mut out = b.to_vec();
    let mut i = 0;
    let blank = |out: &mut Vec<u8>, from: usize, to: usize| {
        for c in &mut out[from..to] {
            if *c != b'\n' {
                *c = b' ';
            }
        }
    };
    while i < b.len() {
        if b[i..].starts_with(b"//") {
            let end = b[i..]
                .iter()
                .position(|&c| c == b'\n')
                .map_or(b.len(), |p| i + p);
            blank(&mut out, i, end);
            i = end;
        } else if b[i..].starts_with(b"/*") {
            let end = src[i..].find("*/").map_or(b.len(), |p| i + p + 2);
            blank(&mut out, i, end);
            i = end;
        } else if b[i] == b'"' {
            let mut j = i + 1;
            while j < b.len() && b[j] != b'"' {
                j += if b[j] == b'\\' { 2 } else { 1 };
            }
            blank(&mut out, i + 1, j.min(b.len()));
            i = j + 1;
        } else if b[i] == b'\'' && i + 2 < b.len() && (b[i + 1] == b'\\' || b[i + 2] == b'\'') {
            // A character literal ('x' or an escape); a lifetime ('a) has no closing quote.
            let end = b[i + 1..]
                .iter()
                .skip(1)
                .position(|&c| c == b'\'')
                .map_or(b.len(), |p| i + 3 + p);
            blank(&mut out, i + 1, end - 1);
            i = end;
        } else {
            i += 1;
        }
    }
    String::from_utf8(out).unwrap()
}

fn ident_at(s: &str, end: usize) -> &str {
    let start = s[..end]
        .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .map_or(0, |p| p + 1);
    &s[start..end]
}

/// Every `fn` with a body in `code`: (name, body).
fn functions(code: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    let mut at = 0;
    while let Some(p) = code[at..].find("fn ") {
        let p = at + p;
        at = p + 3;
        if p > 0
            && (code.as_bytes()[p - 1].is_ascii_alphanumeric() || code.as_bytes()[p - 1] == b'_')
        {
            continue;
        }
        let rest = &code[p + 3..];
        let name: String = rest
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if name.is_empty() {
            continue;
        }
        // The body: the first `{` after the signature at bracket depth 0 (a `;` first means
        // a declaration without body).
        let (mut depth, mut open) = (0i32, None);
        for (k, c) in rest.char_indices() {
            match c {
                '(' | '[' | '<' => depth += 1,
                ')' | ']' => depth -= 1,
                '>' if !rest[..k].ends_with('-') => depth -= 1,
                '{' if depth == 0 => {
                    open = Some(k);
                    break;
                }
                ';' if depth == 0 => break,
                _ => {}
            }
        }
        let Some(open) = open else { continue };
        let mut d = 0;
        let mut close = open;
        for (k, c) in rest[open..].char_indices() {
            match c {
                '{' => d += 1,
                '}' => {
                    d -= 1;
                    if d == 0 {
                        close = open + k;
                        break;
                    }
                }
                _ => {}
            }
        }
        found.push((name, rest[open..=close].to_string()));
        at = p + 3 + close;
    }
    found
}

/// `body` without the blocks of its closures (`|..| { .. }`): a closure passed to a guarded
/// helper runs inside that helper's boundary.
fn outside_closures(body: &str) -> String {
    let mut b = body.as_bytes().to_vec();
    let mut k = 1;
    while k < b.len() {
        if b[k] == b'{' && body[..k].trim_end().ends_with('|') {
            let mut d = 0;
            for c in &mut b[k..] {
                match *c {
                    b'{' => d += 1,
                    b'}' => d -= 1,
                    _ => {}
                }
                *c = b' ';
                if d == 0 {
                    break;
                }
            }
        }
        k += 1;
    }
    String::from_utf8(b).unwrap()
}

/// Names of crate functions `body` calls outside its closures (`name(` or `path::name(`,
/// not `.method(`).
fn calls<'a>(body: &str, known: &'a BTreeMap<String, (String, bool)>) -> Vec<&'a str> {
    let body = &outside_closures(body);
    let mut out = Vec::new();
    for (k, _) in body.match_indices('(') {
        let id = ident_at(body, k);
        let before = &body[..k - id.len()];
        if id.is_empty() || before.ends_with('.') {
            continue;
        }
        if let Some((name, _)) = known.get_key_value(id) {
            out.push(name.as_str());
        }
    }
    out
}

fn guarded(
    name: &str,
    known: &BTreeMap<String, (String, bool)>,
    depth: usize,
) -> Result<(), String> {
    let (body, _) = &known[name];
    if body.contains("guard(") || body.contains("catch_unwind(") {
        return Ok(());
    }
    if depth > 4 {
        return Err(format!("{name}: forwarding too deep"));
    }
    let called = calls(body, known);
    let forwards: Vec<_> = called.iter().filter(|c| !TOTAL.contains(c)).collect();
    if forwards.is_empty() {
        return Err(format!(
            "{name}: runs outside the boundary (calls no guarded function)"
        ));
    }
    for c in forwards {
        guarded(c, known, depth + 1).map_err(|e| format!("{name} -> {e}"))?;
    }
    Ok(())
}

#[test]
fn every_export_runs_inside_the_boundary() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/");
    let mut known = BTreeMap::new();
    let mut exports = Vec::new();
    for entry in std::fs::read_dir(format!("{root}src")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let raw = std::fs::read_to_string(&path).unwrap();
        // `extern "C"` survives blanking as `extern "     "`: restore the marker first.
        let code = code_only(&raw.replace("extern \"C\" fn", "extern_c fn"));
        // Test modules are not exported.
        let code = code.split("#[cfg(test)]").next().unwrap().to_string();
        for (name, body) in functions(&code) {
            let exported = code.contains(&format!("extern_c fn {name}("));
            if exported {
                exports.push(name.clone());
            }
            known.insert(name, (body, exported));
        }
    }
    assert!(
        exports.len() > 60,
        "only {} exports found: the reader is broken",
        exports.len()
    );

    let header = std::fs::read_to_string(format!("{root}../include/transmomo.h")).unwrap();
    let mut declared = Vec::new();
    for line in header.lines() {
        let l = line.trim_start();
        if l.starts_with("//") || l.starts_with('*') || l.starts_with("/*") || l.starts_with('#') {
            continue;
        }
        if let Some(k) = l.find('(') {
            let id = ident_at(l, k);
            if id.starts_with("tm_") && !l.starts_with("typedef") {
                declared.push(id.to_string());
            }
        }
    }
    assert!(
        declared.len() > 60,
        "only {} declarations read from the header",
        declared.len()
    );
    for d in &declared {
        assert!(
            exports.contains(d),
            "{d} is declared in the header but not exported by ffi/src"
        );
    }

    let mut bad = Vec::new();
    for name in &exports {
        if CONSTANT.contains(&name.as_str()) {
            let body = &known[name].0;
            for risky in ["unwrap", "expect", "panic", "unreachable", "[", "unsafe"] {
                assert!(
                    !body.contains(risky),
                    "{name}, listed as constant, contains `{risky}`"
                );
            }
            continue;
        }
        if let Err(e) = guarded(name, &known, 0) {
            bad.push(e);
        }
    }
    assert!(
        bad.is_empty(),
        "exports outside the boundary:\n{}",
        bad.join("\n")
    );
}
