//! How the network reads a source: the test-time strategies of the pixel pipeline as one
//! value, with the names and C flags every surface (Rust, C, Python, C#, the CLI) shares.
//!
//! A reading is three independent choices. [`Reading::plain`] is the official computation
//! (one run on the source as given); [`Reading::recommended`] is the CLI's default, chosen
//! on the selection sets and reported on a held-out family (README, "Readings"). A new knob
//! is a new field here, its name, its flag bit and their tests: nothing else changes.
//!
//! ```
//! use transmomo::reading::{Edges, Flips, Reading, Speeds};
//! let r: Reading = "flips+held-edges".parse()?;
//! assert_eq!(r, Reading { flips: Flips::MirrorReverse, edges: Edges::Hold, speeds: Speeds::One });
//! assert_eq!(Reading::from_bits(r.bits())?, r);
//! assert_eq!("plain".parse::<Reading>()?, Reading::plain());
//! # Ok::<(), transmomo::Error>(())
//! ```

#![forbid(unsafe_code)]

use core::fmt;
use core::str::FromStr;

use crate::error::{Error, Result};

/// Which flipped copies of the source are read and averaged.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Flips {
    /// The source as given.
    #[default]
    None,
    /// The source as given, mirrored left/right, played backwards, and both: 4 runs (2,
    /// reversed only, with a given view code, which a mirror would contradict). Mirroring
    /// negates the horizontal axis only, so the average keeps the depth of a model whose
    /// depth is right-handed.
    MirrorReverse,
}

/// What the network sees before the clip's first and after its last frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Edges {
    /// Its own reflection padding (the official computation).
    #[default]
    Reflect,
    /// The first and last poses held still for one motion-code step (the motion encoder's
    /// total stride: 8 frames for the official model), cropped back afterwards: `16 / T`
    /// more work.
    Hold,
}

/// At which speeds the source is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Speeds {
    /// As given.
    #[default]
    One,
    /// As given and at half speed (a frame interpolated between each pair), every other
    /// frame of the slow reading averaged with the plain one: 3x the frames.
    Two,
    /// At full, half and a third of the speed; frame by frame the first one, two or three
    /// readings are averaged, as many as reconstruct the source best around that frame
    /// (each reading decoded once more with the source's own body code): about 3.5x
    /// `Two`'s time.
    Chosen,
}

/// A reading of the source: see the module docs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Reading {
    pub flips: Flips,
    pub edges: Edges,
    pub speeds: Speeds,
}

/// C flag: [`Flips::MirrorReverse`].
pub const FLAG_FLIPS: u32 = 1;
/// C flag: [`Edges::Hold`].
pub const FLAG_HELD_EDGES: u32 = 2;
/// C flag: [`Speeds::Two`].
pub const FLAG_TWO_SPEEDS: u32 = 4;
/// C flag: [`Speeds::Chosen`] (not together with [`FLAG_TWO_SPEEDS`]).
pub const FLAG_CHOSEN_SPEEDS: u32 = 8;
/// Every bit a reading may set; the others are reserved and refused.
pub const FLAGS_KNOWN: u32 = FLAG_FLIPS | FLAG_HELD_EDGES | FLAG_TWO_SPEEDS | FLAG_CHOSEN_SPEEDS;

/// The named presets, in the order the CLI's help lists them.
pub const PRESETS: [(&str, Reading); 2] = [
    ("plain", Reading::plain()),
    ("recommended", Reading::recommended()),
];

/// The parts of a reading's name, each with the value it sets.
const PARTS: [(&str, Reading); 4] = [
    (
        "flips",
        Reading {
            flips: Flips::MirrorReverse,
            ..Reading::plain()
        },
    ),
    (
        "held-edges",
        Reading {
            edges: Edges::Hold,
            ..Reading::plain()
        },
    ),
    (
        "two-speeds",
        Reading {
            speeds: Speeds::Two,
            ..Reading::plain()
        },
    ),
    (
        "chosen-speeds",
        Reading {
            speeds: Speeds::Chosen,
            ..Reading::plain()
        },
    ),
];

impl Reading {
    /// One run on the source as given: the official computation, and every library's
    /// default.
    pub const fn plain() -> Self {
        Reading {
            flips: Flips::None,
            edges: Edges::Reflect,
            speeds: Speeds::One,
        }
    }

    /// The CLI's default: the four flipped runs, held edges, speeds chosen among three
    /// (about 30x one run's work; README, "Readings", for what it buys on each set).
    pub const fn recommended() -> Self {
        Reading {
            flips: Flips::MirrorReverse,
            edges: Edges::Hold,
            speeds: Speeds::Chosen,
        }
    }

    /// Whether this is [`Reading::plain`].
    pub fn is_plain(&self) -> bool {
        *self == Reading::plain()
    }

    /// The C flags word (`TM_READING_*`).
    pub const fn bits(&self) -> u32 {
        let mut b = 0;
        if matches!(self.flips, Flips::MirrorReverse) {
            b |= FLAG_FLIPS;
        }
        if matches!(self.edges, Edges::Hold) {
            b |= FLAG_HELD_EDGES;
        }
        match self.speeds {
            Speeds::One => {}
            Speeds::Two => b |= FLAG_TWO_SPEEDS,
            Speeds::Chosen => b |= FLAG_CHOSEN_SPEEDS,
        }
        b
    }

    /// A reading from its C flags word: reserved bits, or both speed flags, are refused.
    pub fn from_bits(bits: u32) -> Result<Self> {
        if bits & !FLAGS_KNOWN != 0 {
            return Err(Error::InvalidArgument(
                "reading: reserved flag bits are set",
            ));
        }
        let speeds = match (bits & FLAG_TWO_SPEEDS != 0, bits & FLAG_CHOSEN_SPEEDS != 0) {
            (false, false) => Speeds::One,
            (true, false) => Speeds::Two,
            (false, true) => Speeds::Chosen,
            (true, true) => {
                return Err(Error::InvalidArgument(
                    "reading: two-speeds and chosen-speeds exclude each other",
                ))
            }
        };
        Ok(Reading {
            flips: if bits & FLAG_FLIPS != 0 {
                Flips::MirrorReverse
            } else {
                Flips::None
            },
            edges: if bits & FLAG_HELD_EDGES != 0 {
                Edges::Hold
            } else {
                Edges::Reflect
            },
            speeds,
        })
    }

    /// Speeds the network reads the source at, as slow-down factors.
    pub(crate) fn slowdowns(&self) -> &'static [usize] {
        match self.speeds {
            Speeds::One => &[1],
            Speeds::Two => &[1, 2],
            Speeds::Chosen => &crate::skeleton::ADAPTIVE_SPEEDS,
        }
    }

    /// How many speeds are chosen among frame by frame (0: the readings are averaged).
    pub(crate) fn chosen(&self) -> usize {
        match self.speeds {
            Speeds::Chosen => crate::skeleton::ADAPTIVE_SPEEDS.len(),
            _ => 0,
        }
    }

    /// The flips (mirror, reverse) of each speed's reading.
    pub(crate) fn flip_set(&self, view_given: bool) -> &'static [(bool, bool)] {
        match (self.flips, view_given) {
            (Flips::None, _) => &[(false, false)],
            (Flips::MirrorReverse, false) => {
                &[(false, false), (true, false), (false, true), (true, true)]
            }
            (Flips::MirrorReverse, true) => &[(false, false), (false, true)],
        }
    }

    /// Network runs per source (flips × speeds; the reconstructions of chosen speeds
    /// aside), the factor its cost grows by.
    pub fn runs(&self) -> usize {
        self.flip_set(false).len() * self.slowdowns().len()
    }
}

/// The canonical name: a preset's name, else the parts joined by `+`.
impl fmt::Display for Reading {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some((name, _)) = PRESETS.iter().find(|(_, r)| r == self) {
            return f.write_str(name);
        }
        let mut first = true;
        for (name, part) in PARTS {
            if part.bits() & self.bits() == part.bits() {
                if !first {
                    f.write_str("+")?;
                }
                f.write_str(name)?;
                first = false;
            }
        }
        Ok(())
    }
}

/// A preset's name (`plain`, `recommended`) or parts joined by `+` (`flips`, `held-edges`,
/// `two-speeds`, `chosen-speeds`), as the CLI's `--reading` and the bindings take them.
impl FromStr for Reading {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        if let Some((_, r)) = PRESETS.iter().find(|(name, _)| *name == s) {
            return Ok(*r);
        }
        let mut bits = 0;
        for part in s.split('+') {
            let (_, r) = PARTS.iter().find(|(name, _)| *name == part).ok_or(Error::InvalidArgument(
                "unknown reading: plain, recommended, or flips, held-edges, two-speeds, chosen-speeds joined by +",
            ))?;
            bits |= r.bits();
        }
        Reading::from_bits(bits)
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::format;

    #[test]
    fn every_reading_round_trips_through_its_name_and_bits() {
        let mut seen = 0;
        for bits in 0..32u32 {
            match Reading::from_bits(bits) {
                Ok(r) => {
                    seen += 1;
                    assert_eq!(r.bits(), bits);
                    let name = format!("{r}");
                    assert_eq!(name.parse::<Reading>().unwrap(), r, "{name}");
                }
                Err(_) => assert!(bits & !FLAGS_KNOWN != 0 || bits & 12 == 12, "{bits}"),
            }
        }
        assert_eq!(seen, 2 * 2 * 3);
        assert_eq!(format!("{}", Reading::plain()), "plain");
        assert_eq!(format!("{}", Reading::recommended()), "recommended");
        assert_eq!(Reading::plain().bits(), 0);
        assert_eq!(Reading::default(), Reading::plain());
        assert_eq!(Reading::recommended().runs(), 12);
        for bad in ["", "flips+", "fast", "two-speeds+chosen-speeds", "Plain"] {
            assert!(bad.parse::<Reading>().is_err(), "{bad}");
        }
    }
}
