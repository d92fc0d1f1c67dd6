//! Shared helpers: read the committed PyTorch fixtures and compare with stated tolerances.
#![allow(dead_code)]

use transmomo::loader::SafeTensors;
use transmomo::pipeline::{Options, TargetInfo, Units};
use transmomo::Model;

pub const MODELS: [&str; 3] = ["official_f16", "small_f32", "small_bf16"];

pub fn fixture(name: &str) -> Vec<u8> {
    let path = format!("{}/fixtures/{name}.safetensors", env!("CARGO_MANIFEST_DIR"));
    std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Loads through `Model::load` into a `Vec`, so the tests run with any feature set.
pub fn load(bytes: &[u8]) -> transmomo::Result<Model<Vec<f32>>> {
    let n = transmomo::model::storage_len(bytes)?;
    Model::load(bytes, vec![0f32; n])
}

/// The bundled demo model (`models/demo_f16.safetensors`).
pub fn demo_model() -> Model<Vec<f32>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/demo_f16.safetensors");
    load(&std::fs::read(path).unwrap()).unwrap()
}

/// The data of a little-endian float32 `.npy` under `examples/data/`.
pub fn example_npy(name: &str) -> Vec<f32> {
    npy_f32(&format!("examples/data/{name}"))
}

/// The data of a little-endian float32 `.npy` (version 1 header) at a path in the repository.
pub fn npy_f32(rel: &str) -> Vec<f32> {
    let path = format!("{}/{rel}", env!("CARGO_MANIFEST_DIR"));
    let b = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let h = u16::from_le_bytes([b[8], b[9]]) as usize;
    b[10 + h..]
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

/// The bundled example pair: the source (1280x720) cut to its first `ts` frames, and the
/// whole target (1440x1080).
pub fn example_pair(ts: usize) -> (Vec<f32>, Vec<f32>) {
    let src = example_npy("source_1280x720.npy");
    let cut = (0..30)
        .flat_map(|r| src[r * (src.len() / 30)..][..ts].to_vec())
        .collect();
    (cut, example_npy("target_1440x1080.npy"))
}

/// Pipeline options for the example pair's frames, in official units.
pub fn example_options() -> Options {
    Options {
        source_height: 720.0,
        target_height: 1080.0,
        units: Units::Official,
        ..Options::default()
    }
}

/// `retarget_pixels_codes` of `src` (`n` frames) onto an encoded target with a given view
/// code, in an exactly sized workspace.
pub fn run_codes(
    m: &Model<Vec<f32>>,
    src: &[f32],
    n: usize,
    (body, view, info): (&[f32], &[f32], &TargetInfo),
    o: &Options,
) -> Vec<f32> {
    let mut ws = vec![0f32; m.pipeline().source_workspace_len(n, o).unwrap()];
    let mut out = vec![0f32; 30 * n];
    m.pipeline()
        .retarget_pixels_codes(src, n, body, view, info, o, &mut out, &mut ws)
        .unwrap();
    out
}

/// `retarget_pixels` of `src` (`n` frames) onto `tgt`, in an exactly sized workspace.
pub fn run_pixels(
    m: &Model<Vec<f32>>,
    src: &[f32],
    n: usize,
    tgt: &[f32],
    o: &Options,
) -> Vec<f32> {
    let tt = tgt.len() / 30;
    let mut ws = vec![0f32; m.pipeline().pipeline_workspace_len(n, tt, o).unwrap()];
    let mut out = vec![0f32; 30 * n];
    m.pipeline()
        .retarget_pixels(src, n, tgt, tt, o, &mut out, &mut ws)
        .unwrap();
    out
}

/// A target encoded once (`encode_target`): its body code and info.
pub fn encoded(m: &Model<Vec<f32>>, tgt: &[f32], height: f64) -> (Vec<f32>, TargetInfo) {
    let tt = tgt.len() / 30;
    let mut body = vec![0f32; m.arch().code_channels(transmomo::Part::Body)];
    let mut ws = vec![0f32; m.pipeline().target_workspace_len(tt).unwrap()];
    let info = m
        .pipeline()
        .encode_target(tgt, tt, height, &mut body, &mut ws)
        .unwrap();
    (body, info)
}

pub fn model(name: &str) -> Model<Vec<f32>> {
    load(&fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The model on every instruction set this machine has (the scalar reference first), each
/// named for messages. Set `TRANSMOMO_REQUIRE_ISA=avx2,avx512` to fail when one is missing.
pub fn models_per_isa(name: &str) -> Vec<(String, Model<Vec<f32>>)> {
    if let Ok(req) = std::env::var("TRANSMOMO_REQUIRE_ISA") {
        for r in req.split(',').filter(|r| !r.is_empty()) {
            assert!(
                transmomo::kernels::isa::NAMES.contains(&r),
                "unknown ISA {r}"
            );
            assert!(
                transmomo::kernels::Isa::from_name(r).is_some(),
                "required ISA {r} is not available on this machine"
            );
        }
    }
    transmomo::kernels::Isa::available()
        .map(|isa| (format!("{name}/{isa:?}"), model(name).with_isa(isa)))
        .collect()
}

/// The cases file of a model, read through the library's own safetensors reader.
pub struct Cases {
    bytes: Vec<u8>,
}

impl Cases {
    pub fn new(model: &str) -> Cases {
        Cases::file(&format!("{model}_cases"))
    }

    /// Any fixture file `fixtures/<name>.safetensors`.
    pub fn file(name: &str) -> Cases {
        Cases {
            bytes: fixture(name),
        }
    }

    pub fn has(&self, key: &str) -> bool {
        SafeTensors::parse(&self.bytes)
            .unwrap()
            .tensor(key)
            .unwrap()
            .is_some()
    }

    pub fn get(&self, key: &str) -> Vec<f32> {
        let st = SafeTensors::parse(&self.bytes).unwrap();
        let t = st.require(key).unwrap_or_else(|e| panic!("{key}: {e}"));
        let mut v = vec![0f32; t.numel()];
        t.read_f32(&mut v).unwrap();
        v
    }

    pub fn shape(&self, key: &str) -> Vec<usize> {
        SafeTensors::parse(&self.bytes)
            .unwrap()
            .require(key)
            .unwrap()
            .shape()
            .to_vec()
    }
}

/// Largest absolute difference; panics naming `what` when above `tol` (or on a size mismatch).
pub fn assert_close(got: &[f32], want: &[f32], tol: f32, what: &str) -> f32 {
    assert_eq!(got.len(), want.len(), "{what}: length");
    let mut worst = 0f32;
    let mut at = 0;
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        let d = (g - w).abs();
        assert!(
            d.is_finite(),
            "{what}: non-finite value at {i}: got {g}, want {w}"
        );
        if d > worst {
            worst = d;
            at = i;
        }
    }
    assert!(
        worst <= tol,
        "{what}: max |diff| {worst} > {tol} at {at} (got {}, want {})",
        got[at],
        want[at]
    );
    worst
}

/// Pipeline options from a fixture's `opts` row: source height, target height, units
/// (0 official, 1 source, 2 target), official length, use angles, the three angles.
pub fn pipeline_options(o: &[f32]) -> Options {
    Options {
        source_height: f64::from(o[0]),
        target_height: f64::from(o[1]),
        units: [Units::Official, Units::Source, Units::Target][o[2] as usize],
        official_length: o[3] != 0.0,
        angles: (o[4] != 0.0).then(|| [f64::from(o[5]), f64::from(o[6]), f64::from(o[7])]),
        ..Options::default()
    }
}

/// A reading from the old switches: flips, held edges, and speeds (1 one, 2 two, 3 chosen
/// among three).
#[allow(dead_code)]
pub fn reading(flips: bool, hold_edges: bool, speeds: usize) -> transmomo::reading::Reading {
    use transmomo::reading::{Edges, Flips, Reading, Speeds};
    Reading {
        flips: if flips {
            Flips::MirrorReverse
        } else {
            Flips::None
        },
        edges: if hold_edges {
            Edges::Hold
        } else {
            Edges::Reflect
        },
        speeds: [Speeds::One, Speeds::Two, Speeds::Chosen][speeds - 1],
    }
}

/// The stream options of a pipeline run's options: its source frame and units.
#[allow(dead_code)]
pub fn stream_options(o: &Options) -> transmomo::stream::StreamOptions {
    transmomo::stream::StreamOptions {
        source_height: o.source_height,
        units: o.units,
    }
}
