//! The inference pipeline feeds the network what training fed it: `skeleton::preprocess`
//! with the bundled model's statistics equals the training script's own transform
//! (`tools/transmomo_ref/learning.py` `to_learning_batch`, which `tools/train/train.py` uses; fixture by `tools/train/gen_learning_fixture.py`)
//! on the same arrays and frame heights.

mod common;

use common::{assert_close, Cases};
use transmomo::skeleton::{preprocess, unit_for_height};

#[test]
fn training_and_inference_share_one_learning_space() {
    let m = common::demo_model();
    let c = Cases::new("learning_space");
    let (raw, heights, want) = (c.get("raw"), c.get("heights"), c.get("learn"));
    let n = heights.len();
    let t = raw.len() / (n * 30);
    for i in 0..n {
        let mut got = vec![0f32; 30 * t];
        let unit = unit_for_height(f64::from(heights[i])).unwrap();
        preprocess(&raw[i * 30 * t..][..30 * t], t, unit, m.stats(), &mut got).unwrap();
        assert_close(
            &got,
            &want[i * 30 * t..][..30 * t],
            1e-4,
            &format!("item {i} (height {})", heights[i]),
        );
    }
}
