//! The fuzz input read as a stream of small numbers (zeros once it runs out): shared by the
//! core's and the C ABI's targets, which add their own floats and lengths.

pub struct Bytes<'a> {
    pub d: &'a [u8],
}

impl Bytes<'_> {
    pub fn u8(&mut self) -> u8 {
        match self.d.split_first() {
            Some((&b, rest)) => {
                self.d = rest;
                b
            }
            None => 0,
        }
    }
    pub fn below(&mut self, n: usize) -> usize {
        (usize::from(self.u8()) << 8 | usize::from(self.u8())) % n.max(1)
    }
}
