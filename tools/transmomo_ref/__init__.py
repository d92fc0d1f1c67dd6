"""Python references of what libtransmomo computes, shared by the tools: the fixture
generators, the training, the benchmark against peers and the checkpoint converter.

Modules, one job each (import the one you need; this file imports nothing):

- `net`: the TransMoMo autoencoder in PyTorch (state-dict names of the official
  checkpoint), its seeded initialisation and the encoder/decoder length rules;
- `learning`: the learning space of src/skeleton/learning.rs, written once (batched torch) for the training,
  the fixtures and the learning-space fixture, plus its inverse;
- `view`: the official body basis, view rotation and projection of decoded 3D joints;
- `limbs`: limb vectors, limb scaling (the training's augmentation) and limb lengths;
- `baselines`: the rule-based retargeting baselines (limb and global normalisation, the
  robust variant with a temporal median);
- `pipeline`: the whole pixel-to-pixel retargeting path of the library;
- `convert`: official checkpoint -> the safetensors file the library reads (the command
  line is tools/convert_checkpoint.py).

How scripts find it: `tools/` is the import root, and nothing is installed. Python puts a
script's own folder first on `sys.path`, so scripts in tools/ (`python tools/gen_fixtures.py`)
import `transmomo_ref` as they are. Scripts one folder down (tools/train/, tools/motion/)
put tools/ there with one line before their imports:

    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

The motion helpers are the package `motion` (tools/motion/), found the same way.
"""
