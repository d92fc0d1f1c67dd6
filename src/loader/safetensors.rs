//! An allocation-free reader of the safetensors format: an 8-byte little-endian header
//! length, a JSON header naming each tensor's dtype, shape and byte range, then the data.
//! The whole header is validated once in [`SafeTensors::parse`]; look-ups re-scan it, which
//! costs microseconds for the two dozen tensors of a model and needs no index in memory.
#![forbid(unsafe_code)]

use super::json::Cursor;
use crate::error::{Error, Name, Result};

/// Largest tensor rank accepted.
pub const MAX_RANK: usize = 8;
/// Headers larger than this are refused (the format's own reference limit is 100 MB).
const MAX_HEADER: u64 = 100_000_000;

/// Element types of the format. The model reads the floating ones; the others are only sized.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dtype {
    F64,
    F32,
    F16,
    BF16,
    /// Any non-float dtype, with its element size in bytes.
    Other(usize),
}

impl Dtype {
    fn parse(s: &str) -> Option<Dtype> {
        Some(match s {
            "F64" => Dtype::F64,
            "F32" => Dtype::F32,
            "F16" => Dtype::F16,
            "BF16" => Dtype::BF16,
            "I64" | "U64" => Dtype::Other(8),
            "I32" | "U32" => Dtype::Other(4),
            "I16" | "U16" => Dtype::Other(2),
            "I8" | "U8" | "BOOL" | "F8_E4M3" | "F8_E5M2" => Dtype::Other(1),
            _ => return None,
        })
    }

    /// Bytes per element.
    pub fn size(self) -> usize {
        match self {
            Dtype::F64 => 8,
            Dtype::F32 => 4,
            Dtype::F16 | Dtype::BF16 => 2,
            Dtype::Other(n) => n,
        }
    }
}

/// One tensor's description and its bytes, borrowed from the file.
#[derive(Clone, Copy, Debug)]
pub struct TensorView<'a> {
    pub dtype: Dtype,
    shape: [usize; MAX_RANK],
    rank: usize,
    /// The raw little-endian bytes, `numel * dtype.size()` long.
    pub data: &'a [u8],
}

impl<'a> TensorView<'a> {
    /// The dimensions.
    pub fn shape(&self) -> &[usize] {
        &self.shape[..self.rank]
    }

    /// Number of elements.
    pub fn numel(&self) -> usize {
        self.shape().iter().product()
    }

    /// Element `i` widened to `f32` (`None` for non-float dtypes or `i` out of range).
    pub fn get_f32(&self, i: usize) -> Option<f32> {
        let n = self.dtype.size();
        let b = self.data.get(i * n..i * n + n)?;
        Some(match self.dtype {
            Dtype::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
            Dtype::F64 => {
                f64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]) as f32
            }
            Dtype::F16 => half::f16::from_le_bytes([b[0], b[1]]).to_f32(),
            Dtype::BF16 => half::bf16::from_le_bytes([b[0], b[1]]).to_f32(),
            Dtype::Other(_) => return None,
        })
    }

    /// Widens every element into `out` (which must hold exactly `numel` values): one loop
    /// per dtype (what a model load spends most of its time on).
    pub fn read_f32(&self, out: &mut [f32]) -> Result<()> {
        if out.len() != self.numel() {
            return Err(Error::InvalidShape(
                "tensor read into a buffer of another size",
            ));
        }
        let n = self.dtype.size();
        let data = self
            .data
            .get(..out.len() * n)
            .ok_or(Error::InvalidFile("tensor data out of range"))?;
        let pairs = out.iter_mut().zip(data.chunks_exact(n.max(1)));
        match self.dtype {
            Dtype::F32 => {
                pairs.for_each(|(o, b)| *o = f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            }
            Dtype::F64 => pairs.for_each(|(o, b)| {
                *o = f64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]) as f32;
            }),
            Dtype::F16 => {
                pairs.for_each(|(o, b)| *o = half::f16::from_le_bytes([b[0], b[1]]).to_f32())
            }
            Dtype::BF16 => {
                pairs.for_each(|(o, b)| *o = half::bf16::from_le_bytes([b[0], b[1]]).to_f32())
            }
            Dtype::Other(_) => return Err(Error::InvalidArgument("tensor is not floating point")),
        }
        Ok(())
    }

    /// Whether every element is a finite float once widened to `f32` (false for non-float
    /// dtypes and data out of range): read from the exponent bits, without widening.
    pub fn all_finite(&self) -> bool {
        let n = self.dtype.size();
        let Some(data) = self.data.get(..self.numel() * n) else {
            return false;
        };
        let mut c = data.chunks_exact(n.max(1));
        match self.dtype {
            Dtype::F32 => {
                c.all(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) & 0x7f80_0000 != 0x7f80_0000)
            }
            // An f64 may be finite and still overflow f32.
            Dtype::F64 => (0..self.numel()).all(|i| self.get_f32(i).is_some_and(f32::is_finite)),
            Dtype::F16 => c.all(|b| u16::from_le_bytes([b[0], b[1]]) & 0x7c00 != 0x7c00),
            Dtype::BF16 => c.all(|b| u16::from_le_bytes([b[0], b[1]]) & 0x7f80 != 0x7f80),
            Dtype::Other(_) => false,
        }
    }
}

/// A parsed, validated safetensors file borrowed from the caller's bytes.
#[derive(Clone, Copy, Debug)]
pub struct SafeTensors<'a> {
    header: &'a str,
    data: &'a [u8],
}

/// Parses the entry of tensor `name`; a malformed one is an [`Error::InvalidEntry`] naming it.
fn parse_entry<'a>(c: &mut Cursor<'_>, data: &'a [u8], name: &str) -> Result<TensorView<'a>> {
    parse_entry_of(c, data).map_err(|e| match e {
        Error::InvalidFile(reason) => Error::InvalidEntry {
            name: Name::new(name),
            reason,
        },
        e => e,
    })
}

/// Parses one tensor entry `{"dtype":..,"shape":[..],"data_offsets":[b,e]}` after its key.
fn parse_entry_of<'a>(c: &mut Cursor<'_>, data: &'a [u8]) -> Result<TensorView<'a>> {
    let mut dtype = None;
    let mut shape = [0usize; MAX_RANK];
    let mut rank = None;
    let mut offsets = None;
    c.expect(b'{', "tensor entry is not an object")?;
    if !c.eat(b'}') {
        loop {
            let key = c.string()?;
            c.expect(b':', "expected ':' in tensor entry")?;
            match key {
                "dtype" => {
                    let s = c.string()?;
                    dtype = Some(Dtype::parse(s).ok_or(Error::InvalidFile("unknown dtype"))?);
                }
                "shape" => {
                    c.expect(b'[', "shape is not an array")?;
                    let mut n = 0;
                    if !c.eat(b']') {
                        loop {
                            if n == MAX_RANK {
                                return Err(Error::InvalidFile("tensor rank too large"));
                            }
                            shape[n] = usize::try_from(c.uint()?)
                                .map_err(|_| Error::InvalidFile("dimension too large"))?;
                            n += 1;
                            if c.eat(b']') {
                                break;
                            }
                            c.expect(b',', "expected ',' in shape")?;
                        }
                    }
                    rank = Some(n);
                }
                "data_offsets" => {
                    c.expect(b'[', "data_offsets is not an array")?;
                    let b = c.uint()?;
                    c.expect(b',', "data_offsets needs two integers")?;
                    let e = c.uint()?;
                    c.expect(b']', "data_offsets needs two integers")?;
                    offsets = Some((b, e));
                }
                _ => c.skip_value()?,
            }
            if c.eat(b'}') {
                break;
            }
            c.expect(b',', "expected ',' or '}' in tensor entry")?;
        }
    }
    let dtype = dtype.ok_or(Error::InvalidFile("tensor entry without dtype"))?;
    let rank = rank.ok_or(Error::InvalidFile("tensor entry without shape"))?;
    let (b, e) = offsets.ok_or(Error::InvalidFile("tensor entry without data_offsets"))?;
    let numel = shape[..rank]
        .iter()
        .try_fold(1usize, |acc, &d| acc.checked_mul(d))
        .ok_or(Error::InvalidFile("tensor size overflows"))?;
    let bytes = numel
        .checked_mul(dtype.size())
        .ok_or(Error::InvalidFile("tensor size overflows"))?;
    if b > e || e > data.len() as u64 {
        return Err(Error::InvalidFile("tensor data_offsets out of range"));
    }
    if (e - b) as usize != bytes {
        return Err(Error::InvalidFile(
            "tensor data_offsets disagree with its shape and dtype",
        ));
    }
    Ok(TensorView {
        dtype,
        shape,
        rank,
        data: &data[b as usize..e as usize],
    })
}

impl<'a> SafeTensors<'a> {
    /// Validates the header and every entry. Never panics, whatever the bytes.
    pub fn parse(bytes: &'a [u8]) -> Result<Self> {
        if bytes.len() < 8 {
            return Err(Error::InvalidFile("shorter than the 8-byte header length"));
        }
        let mut n = [0u8; 8];
        n.copy_from_slice(&bytes[..8]);
        let n = u64::from_le_bytes(n);
        if n > MAX_HEADER || n > (bytes.len() - 8) as u64 {
            return Err(Error::InvalidFile(
                "header length exceeds the file (truncated?)",
            ));
        }
        let header = core::str::from_utf8(&bytes[8..8 + n as usize])
            .map_err(|_| Error::InvalidFile("header is not UTF-8"))?;
        let file = SafeTensors {
            header,
            data: &bytes[8 + n as usize..],
        };
        // Every entry is parsed and checked once here (later walks only skip them).
        file.check_layout()?;
        Ok(file)
    }

    /// [`SafeTensors::check_layout`] in O(n log n) for files of up to 256 tensors (all of
    /// this library's): the spans and names sorted on the stack. `Ok(false)` when it finds
    /// something wrong (or the file has more tensors): the quadratic check then names it.
    fn layout_looks_right(&self) -> Result<bool> {
        const MAX: usize = 256;
        let base = self.data.as_ptr() as usize;
        let mut spans = [(0usize, 0usize); MAX];
        let mut names = [""; MAX];
        let (mut n, mut total, mut escaped) = (0usize, 0usize, false);
        self.for_each(|name, t| {
            escaped |= name.contains('\\');
            if n < MAX {
                let b = t.data.as_ptr() as usize - base;
                spans[n] = (b, b + t.data.len());
                names[n] = name;
            }
            total += t.data.len();
            n += 1;
            Ok(())
        })?;
        if n > MAX || escaped || total != self.data.len() {
            return Ok(false);
        }
        let (spans, names) = (&mut spans[..n], &mut names[..n]);
        spans.sort_unstable();
        names.sort_unstable();
        let mut end = 0usize;
        for &(b, e) in spans.iter().filter(|s| s.1 > s.0) {
            if b < end {
                return Ok(false);
            }
            end = e;
        }
        Ok(names.windows(2).all(|w| w[0] != w[1]))
    }

    /// What the reference reader requires of the data section: the tensors tile it exactly
    /// (no holes, no overlaps, no trailing bytes) and names are unique. Names with JSON
    /// escapes are refused (this reader does not decode them). Quadratic in the tensor
    /// count (tens for a model), allocation-free.
    fn check_layout(&self) -> Result<()> {
        if self.layout_looks_right()? {
            return Ok(());
        }
        let base = self.data.as_ptr() as usize;
        let span = |t: &TensorView<'_>| {
            let b = t.data.as_ptr() as usize - base;
            (b, b + t.data.len())
        };
        let mut total = 0usize;
        let mut i = 0usize;
        self.for_each(|name, ti| {
            if name.contains('\\') {
                return Err(Error::InvalidEntry {
                    name: Name::new(name),
                    reason: "escaped characters in tensor names are not supported",
                });
            }
            total += ti.data.len();
            let (bi, ei) = span(&ti);
            let mut j = 0usize;
            self.for_each(|other, tj| {
                if j > i {
                    if other == name {
                        return Err(Error::InvalidEntry {
                            name: Name::new(name),
                            reason: "tensor name appears twice",
                        });
                    }
                    let (bj, ej) = span(&tj);
                    if bi < ej && bj < ei {
                        return Err(Error::InvalidEntry {
                            name: Name::new(other),
                            reason: "tensor data overlaps another tensor's",
                        });
                    }
                }
                j += 1;
                Ok(())
            })?;
            i += 1;
            Ok(())
        })?;
        if total != self.data.len() {
            return Err(Error::InvalidFile(
                "data section has holes or trailing bytes (tensors must tile it)",
            ));
        }
        Ok(())
    }

    /// Visits every entry in order; `f(key, cursor at its value)` must consume the value and
    /// returns `true` to stop early. Returns whether it stopped early.
    fn walk(&self, mut f: impl FnMut(&'a str, &mut Cursor<'a>) -> Result<bool>) -> Result<bool> {
        let mut c = Cursor::new(self.header);
        c.expect(b'{', "header is not a JSON object")?;
        if !c.eat(b'}') {
            loop {
                let key = c.string()?;
                c.expect(b':', "expected ':' in header")?;
                if key == "__metadata__" {
                    // Values must be strings: check while skipping.
                    c.expect(b'{', "__metadata__ is not an object")?;
                    if !c.eat(b'}') {
                        loop {
                            c.string()?;
                            c.expect(b':', "expected ':' in __metadata__")?;
                            c.string()?;
                            if c.eat(b'}') {
                                break;
                            }
                            c.expect(b',', "expected ',' in __metadata__")?;
                        }
                    }
                } else {
                    let mut probe = c.clone();
                    if f(key, &mut probe)? {
                        return Ok(true);
                    }
                    // `parse` validated every entry: skip this one to its closing brace
                    // (an entry holds strings and arrays, never an object).
                    c.skip_flat_object()?;
                }
                if c.eat(b'}') {
                    break;
                }
                c.expect(b',', "expected ',' or '}' in header")?;
            }
        }
        if !c.at_end() {
            return Err(Error::InvalidFile("trailing bytes after the header object"));
        }
        Ok(false)
    }

    /// Calls `f(name, tensor)` for every tensor, in file order.
    pub fn for_each(&self, mut f: impl FnMut(&'a str, TensorView<'a>) -> Result<()>) -> Result<()> {
        let data = self.data;
        self.walk(|key, c| {
            f(key, parse_entry(c, data, key)?)?;
            Ok(false)
        })?;
        Ok(())
    }

    /// The tensor called `name`, if present.
    pub fn tensor(&self, name: &str) -> Result<Option<TensorView<'a>>> {
        let mut found = None;
        let data = self.data;
        self.walk(|key, c| {
            if key == name {
                found = Some(parse_entry(c, data, key)?);
                Ok(true)
            } else {
                Ok(false)
            }
        })?;
        Ok(found)
    }

    /// The tensor called `name`, or [`Error::MissingTensor`].
    pub fn require(&self, name: &str) -> Result<TensorView<'a>> {
        self.tensor(name)?
            .ok_or(Error::MissingTensor(Name::new(name)))
    }

    /// Number of tensors in the file.
    pub fn len(&self) -> usize {
        let mut n = 0;
        // The header was validated in `parse`, so walking it again cannot fail.
        let _ = self.walk(|_, _| {
            n += 1;
            Ok(false)
        });
        n
    }

    /// Whether the file holds no tensor.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The raw (still JSON-escaped) string value of `__metadata__[key]`, if present.
    pub fn metadata(&self, key: &str) -> Option<&'a str> {
        let mut c = Cursor::new(self.header);
        c.expect(b'{', "").ok()?;
        loop {
            let k = c.string().ok()?;
            c.expect(b':', "").ok()?;
            if k == "__metadata__" {
                c.expect(b'{', "").ok()?;
                if c.eat(b'}') {
                    return None;
                }
                loop {
                    let mk = c.string().ok()?;
                    c.expect(b':', "").ok()?;
                    let v = c.string().ok()?;
                    if mk == key {
                        return Some(v);
                    }
                    if !c.eat(b',') {
                        return None;
                    }
                }
            }
            c.skip_value().ok()?;
            if !c.eat(b',') {
                return None;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(header: &str, data: &[u8]) -> [u8; 256] {
        let mut out = [0u8; 256];
        out[..8].copy_from_slice(&(header.len() as u64).to_le_bytes());
        out[8..8 + header.len()].copy_from_slice(header.as_bytes());
        out[8 + header.len()..8 + header.len() + data.len()].copy_from_slice(data);
        out
    }

    #[test]
    fn reads_tensors_and_metadata() {
        let h = r#"{"__metadata__":{"k":"v"},"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"b":{"dtype":"F16","shape":[1,1],"data_offsets":[8,10]}}"#;
        let mut data = [0u8; 10];
        data[..4].copy_from_slice(&1.5f32.to_le_bytes());
        data[4..8].copy_from_slice(&(-2.0f32).to_le_bytes());
        data[8..10].copy_from_slice(&half::f16::from_f32(0.25).to_le_bytes());
        let bytes = file(h, &data);
        let st = SafeTensors::parse(&bytes[..8 + h.len() + 10]).unwrap();
        assert_eq!(st.len(), 2);
        assert_eq!(st.metadata("k"), Some("v"));
        assert_eq!(st.metadata("missing"), None);
        let a = st.require("a").unwrap();
        assert_eq!(a.shape(), &[2]);
        assert_eq!(a.get_f32(1), Some(-2.0));
        let b = st.require("b").unwrap();
        assert_eq!(b.shape(), &[1, 1]);
        assert_eq!(b.get_f32(0), Some(0.25));
        assert!(matches!(st.require("c"), Err(Error::MissingTensor(_))));
    }

    #[test]
    fn refuses_bad_offsets_and_truncation() {
        let h = r#"{"a":{"dtype":"F32","shape":[2],"data_offsets":[0,4]}}"#;
        let bytes = file(h, &[0; 8]);
        assert!(SafeTensors::parse(&bytes[..8 + h.len() + 8]).is_err());
        let h = r#"{"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}}"#;
        let bytes = file(h, &[0; 8]);
        assert!(SafeTensors::parse(&bytes[..8 + h.len() + 7]).is_err());
        assert!(SafeTensors::parse(&bytes[..8 + h.len() - 1]).is_err());
        assert!(SafeTensors::parse(&bytes[..3]).is_err());
        let h = r#"{"a":{"dtype":"Q9","shape":[2],"data_offsets":[0,8]}}"#;
        assert!(SafeTensors::parse(&file(h, &[0; 8])[..8 + h.len() + 8]).is_err());
    }
}
