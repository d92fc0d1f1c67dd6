//! Reading and writing the `.npy` files of the official tools: float32 or float64 arrays,
//! either byte order, C or Fortran order. Output is always little-endian float32, C order.
#![forbid(unsafe_code)]

use std::fmt;

/// A float array widened to `f32`, in C order.
pub struct Array {
    pub shape: Vec<usize>,
    pub data: Vec<f32>,
}

#[derive(Debug)]
pub struct NpyError(pub String);

impl fmt::Display for NpyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

fn err<T>(msg: impl Into<String>) -> Result<T, NpyError> {
    Err(NpyError(msg.into()))
}

/// The value of `'key':` in the header dict, up to the next top-level comma or brace.
fn field<'a>(header: &'a str, key: &str) -> Option<&'a str> {
    let at = header.find(&format!("'{key}'"))? + key.len() + 2;
    let rest = header[at..].trim_start().strip_prefix(':')?.trim_start();
    if rest.starts_with('(') {
        return rest.find(')').map(|e| &rest[..=e]);
    }
    let end = rest.find([',', '}']).unwrap_or(rest.len());
    Some(rest[..end].trim())
}

pub fn parse(bytes: &[u8]) -> Result<Array, NpyError> {
    if bytes.len() < 10 || &bytes[..6] != b"\x93NUMPY" {
        return err("not a .npy file (bad magic)");
    }
    let (hlen, hstart): (usize, usize) = match bytes[6] {
        1 => (u16::from_le_bytes([bytes[8], bytes[9]]) as usize, 10),
        2 | 3 if bytes.len() >= 12 => (
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        ),
        v => return err(format!("unsupported .npy version {v}")),
    };
    let Some(header) = bytes.get(hstart..hstart.saturating_add(hlen)) else {
        return err("truncated .npy header");
    };
    let header = std::str::from_utf8(header).map_err(|_| NpyError("bad .npy header".into()))?;
    let descr = field(header, "descr").ok_or(NpyError("no descr in .npy header".into()))?;
    let descr = descr.trim_matches(|c| c == '\'' || c == '"');
    let (size, big, wide) = match descr {
        "<f4" | "|f4" | "=f4" => (4, false, false),
        ">f4" => (4, true, false),
        "<f8" | "|f8" | "=f8" => (8, false, true),
        ">f8" => (8, true, true),
        d => return err(format!("dtype {d} is not float32 or float64")),
    };
    let fortran = match field(header, "fortran_order") {
        Some("False") => false,
        Some("True") => true,
        _ => return err("bad fortran_order in .npy header"),
    };
    let shape_s = field(header, "shape").ok_or(NpyError("no shape in .npy header".into()))?;
    let mut shape = Vec::new();
    for d in shape_s.trim_matches(|c| c == '(' || c == ')').split(',') {
        let d = d.trim();
        if !d.is_empty() {
            shape.push(
                d.parse::<usize>()
                    .map_err(|_| NpyError(format!("bad shape {shape_s}")))?,
            );
        }
    }
    let n = shape
        .iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .ok_or(NpyError("shape overflows".into()))?;
    let body = &bytes[hstart + hlen..];
    if body.len() < n.saturating_mul(size) {
        return err(format!(
            "truncated data: {} bytes for {n} values",
            body.len()
        ));
    }
    let mut flat: Vec<f32> = body[..n * size]
        .chunks_exact(size)
        .map(|b| match (wide, big) {
            (false, false) => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
            (false, true) => f32::from_be_bytes([b[0], b[1], b[2], b[3]]),
            (true, e) => {
                let a = [b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]];
                (if e {
                    f64::from_be_bytes(a)
                } else {
                    f64::from_le_bytes(a)
                }) as f32
            }
        })
        .collect();
    if fortran && shape.len() > 1 {
        // Fortran order: the first index varies fastest. Re-lay in C order.
        let mut c = vec![0f32; n];
        let rank = shape.len();
        let mut idx = vec![0usize; rank];
        for &v in &flat {
            let mut off = 0;
            for (d, &i) in idx.iter().enumerate() {
                off = off * shape[d] + i;
            }
            c[off] = v;
            for d in 0..rank {
                idx[d] += 1;
                if idx[d] < shape[d] {
                    break;
                }
                idx[d] = 0;
            }
        }
        flat = c;
    }
    Ok(Array { shape, data: flat })
}

/// A float32 C-order `.npy` (format 1.0).
pub fn write(shape: &[usize], data: &[f32]) -> Vec<u8> {
    let dims: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
    let shape_s = if dims.len() == 1 {
        format!("({},)", dims[0])
    } else {
        format!("({})", dims.join(", "))
    };
    let mut header = format!("{{'descr': '<f4', 'fortran_order': False, 'shape': {shape_s}, }}");
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut out = Vec::with_capacity(10 + header.len() + 4 * data.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    for v in data {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_fortran_order() {
        let data: Vec<f32> = (0..12).map(|i| i as f32 * 0.5).collect();
        let a = parse(&write(&[2, 3, 2], &data)).unwrap();
        assert_eq!(a.shape, vec![2, 3, 2]);
        assert_eq!(a.data, data);
        // The same array written in Fortran order, float64 big-endian.
        let mut f = Vec::new();
        for k in 0..2 {
            for j in 0..3 {
                for i in 0..2 {
                    f.extend_from_slice(&f64::from(data[(i * 3 + j) * 2 + k]).to_be_bytes());
                }
            }
        }
        let mut bytes = write(&[2, 3, 2], &[]);
        let h = String::from_utf8(bytes[10..].to_vec()).unwrap().replace(
            "'<f4', 'fortran_order': False",
            "'>f8', 'fortran_order': True",
        );
        bytes.truncate(10);
        bytes[8..10].copy_from_slice(&(h.len() as u16).to_le_bytes());
        bytes.extend_from_slice(h.as_bytes());
        bytes.extend_from_slice(&f);
        let b = parse(&bytes).unwrap();
        assert_eq!(b.data, data);
        assert!(parse(b"\x93NUMPY\x01\x00\xff\xff").is_err());
        assert!(parse(&write(&[4], &[1.0, 2.0, 3.0, 4.0])[..70]).is_err());
    }
}
