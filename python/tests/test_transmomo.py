"""The Python package against the CLI and the fixtures (run from the repository: the CLI
binary is target/release/transmomo, built by tools/test.sh before these tests)."""
import os
import subprocess
import tempfile
import threading

import numpy as np
import pytest

import transmomo

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.path.join(ROOT, "target", "release", "transmomo")
SRC = os.path.join(ROOT, "examples", "data", "source_1280x720.npy")
TGT = os.path.join(ROOT, "examples", "data", "target_1440x1080.npy")


def cli_retarget(*extra, source=SRC):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.npy")
        subprocess.run([CLI, "retarget", "--source", source, "--target", TGT, "--source-size", "1280x720",
                        "--target-size", "1440x1080", "--out", out, *extra], check=True, capture_output=True)
        return np.load(out)


@pytest.fixture(scope="module")
def model():
    return transmomo.Model()


def test_numpy_equals_cli_on_the_bundled_pair(model):
    s, t = np.load(SRC), np.load(TGT)
    for units in ["official", "source", "target"]:
        got = model.retarget(s, t, source_size=(1280, 720), target_size=(1440, 1080), units=units)
        want = cli_retarget("--units", units, "--single")
        assert got.shape == want.shape == (15, 2, 96)
        np.testing.assert_array_equal(got, want)
    got = model.retarget(s, t, source_size=(1280, 720), target_size=(1440, 1080), units="source",
                         angles=(0.0, 0.0, 1.0))
    np.testing.assert_array_equal(got, cli_retarget("--units", "source", "--angles", "0,0,1", "--single"))
    # The CLI's default reading is "recommended" on despiked inputs (nothing to find in this
    # pair: see test_despike_is_the_cli_default): the same name gives the same numbers
    # through the C ABI, and every part of a reading changes the result.
    ens = model.retarget(s, t, source_size=(1280, 720), target_size=(1440, 1080), units="source",
                         reading="recommended")
    np.testing.assert_array_equal(ens, cli_retarget("--units", "source"))
    np.testing.assert_array_equal(ens, cli_retarget("--units", "source", "--reading", "recommended"))
    single = cli_retarget("--units", "source", "--single")
    assert np.abs(ens - single).max() > 0.05
    outs = {"recommended": ens, "plain": single}
    for name in ["held-edges", "flips+held-edges", "flips+held-edges+two-speeds"]:
        outs[name] = model.retarget(s, t, source_size=(1280, 720), target_size=(1440, 1080), units="source",
                                    reading=name)
        np.testing.assert_array_equal(outs[name], cli_retarget("--units", "source", "--reading", name,
                                                               "--despike", "0"))
    names = list(outs)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            assert np.abs(outs[a] - outs[b]).max() > 0.05, (a, b)
    tg = model.target(t, target_size=(1440, 1080))
    np.testing.assert_array_equal(tg.retarget(s, source_size=(1280, 720), units="source", reading="recommended"),
                                  ens)
    assert transmomo.reading_flags("recommended") == transmomo.lib.TM_READING_RECOMMENDED
    with pytest.raises(transmomo.Error) as e:
        model.retarget(s, t, reading="fast")
    assert e.value.status == transmomo.lib.TM_INVALID_ARGUMENT and "fast" in str(e.value)


def test_despike_is_the_cli_default(model, tmp_path):
    s, t = np.load(SRC), np.load(TGT)
    same, mask, swapped = transmomo.despike(s)
    assert mask.shape == (15, s.shape[2]) and mask.min() == 1.0 and swapped == (0, 0)
    np.testing.assert_array_equal(same, s)
    # A detector's wrong match: the left knee 120 px off for two frames.
    jump = s.copy()
    jump[13, :, 50:52] += 120.0
    fixed, mask, _ = transmomo.despike(jump)
    assert list(zip(*np.nonzero(mask == 0))) == [(13, 50), (13, 51)]
    assert np.abs(fixed - s).max() < 40.0
    _, strict, _ = transmomo.despike(jump, threshold=0.5)
    assert strict.min() == 1.0
    # The upper body's labels traded for 6 frames (right shoulder, elbow, wrist for the
    # left ones) come back.
    flip = s.copy()
    flip[[2, 3, 4, 5, 6, 7], :, 30:36] = s[[5, 6, 7, 2, 3, 4], :, 30:36]
    back, _, swapped = transmomo.despike(flip)
    assert swapped == (6, 0)
    np.testing.assert_array_equal(back, s)
    p = tmp_path / "jump.npy"
    np.save(p, jump)
    want = model.retarget(fixed, t, source_size=(1280, 720), target_size=(1440, 1080), units="source",
                          reading="recommended")
    np.testing.assert_array_equal(cli_retarget("--units", "source", source=str(p)), want)
    with pytest.raises(transmomo.Error):
        transmomo.despike(jump, threshold=-1.0)
    with pytest.raises(ValueError):
        transmomo.despike(jump[:, :1])


def test_layouts_and_dtypes_are_converted(model):
    s, t = np.load(SRC), np.load(TGT)
    base = model.retarget(s, t, source_size=(1280, 720), target_size=(1440, 1080))
    f64 = model.retarget(s.astype(np.float64), t, source_size=(1280, 720), target_size=(1440, 1080))
    fortran = model.retarget(np.asfortranarray(s), t, source_size=(1280, 720), target_size=(1440, 1080))
    np.testing.assert_array_equal(base, f64)
    np.testing.assert_array_equal(base, fortran)
    # Only floats: integer and string arrays are refused, naming the array, as the CLI
    # refuses integer dtypes.
    for bad in [s.astype(np.int64), s.astype(str), s.astype(object)]:
        with pytest.raises(TypeError, match="source must hold floats"):
            model.retarget(bad, t)
    with pytest.raises(TypeError, match="target must hold floats"):
        model.retarget(s, t.astype(np.int32))
    with pytest.raises(TypeError, match="joints must hold floats"):
        transmomo.smooth(s.astype(np.int16))


def test_cached_target_equals_one_shot(model):
    s, t = np.load(SRC), np.load(TGT)
    tg = model.target(t, target_size=(1440, 1080))
    np.testing.assert_array_equal(tg.retarget(s, source_size=(1280, 720), units="source"),
                                  model.retarget(s, t, (1280, 720), (1440, 1080), units="source"))


def test_errors_carry_the_library_status(model):
    s, t = np.load(SRC), np.load(TGT)
    bad = s.copy()
    bad[3, 1, 7] = np.nan
    with pytest.raises(transmomo.Error) as e:
        model.retarget(bad, t)
    assert e.value.status == transmomo.lib.TM_NON_FINITE
    assert "source" in str(e.value) and "(3, 1, 7)" in str(e.value), str(e.value)
    with pytest.raises(transmomo.Error, match="target"):
        model.retarget(s, bad)
    with pytest.raises(ValueError):
        model.retarget(s[:14], t)
    with pytest.raises(transmomo.Error) as e:
        transmomo.Model(data=b"not a model at all")
    assert e.value.status == transmomo.lib.TM_INVALID_FILE
    assert "safetensors" in str(e.value)
    # The status text once, then the loader's message (not the prefix twice).
    assert str(e.value).lower().count("invalid safetensors file") == 1, str(e.value)
    with pytest.raises(transmomo.Error):
        model.retarget(s, t, source_size=(1280, 1e-300))


def test_two_threads_on_one_model_give_the_serial_results(model):
    s, t = np.load(SRC), np.load(TGT)
    want = model.retarget(s, t, (1280, 720), (1440, 1080), units="source")
    results = [None] * 4

    def work(i):
        results[i] = [model.retarget(s, t, (1280, 720), (1440, 1080), units="source") for _ in range(5)]

    ts = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for th in ts:
        th.start()
    for th in ts:
        th.join()
    for r in results:
        for got in r:
            np.testing.assert_array_equal(got, want)


def test_baselines_and_detector_helpers():
    s, t = np.load(SRC), np.load(TGT)
    assert transmomo.limb_norm(s, t).shape == s.shape
    assert transmomo.global_norm(s, t).shape == s.shape
    assert np.isfinite(transmomo.limb_norm_robust(s, t)).all()
    det = os.path.join(ROOT, "fixtures", "detector")
    kp = np.load(os.path.join(det, "body15.npy"))  # (T, 15, 3)
    x = np.ascontiguousarray(kp[..., :2].transpose(1, 2, 0))
    c = np.ascontiguousarray(kp[..., 2].T)
    filled, per_joint = transmomo.fill_missing(x, c, 0.3)
    np.testing.assert_allclose(filled, np.load(os.path.join(det, "expected.npy")), atol=1e-3)
    assert per_joint.sum() > 0
    sm = transmomo.smooth(filled, 2.0)
    assert sm.shape == filled.shape and np.isfinite(sm).all()


def test_model_reports_its_kernels(model):
    assert model.isa in ("avx512", "avx2", "generic")
    assert transmomo.version().count(".") == 2


def test_joints3d_project_to_the_2d_result_and_scale_to_metres(model):
    src, tgt = np.load(SRC), np.load(TGT)
    kw = dict(source_size=(1280, 720), target_size=(1440, 1080), units="target")
    j3 = model.retarget_joints3d(src, tgt, **kw)
    j2 = model.retarget(src, tgt, **kw)
    assert j3.shape == (15, 3, src.shape[2])
    np.testing.assert_allclose(j3[:, 0], j2[:, 0], atol=1e-3)
    np.testing.assert_allclose(-j3[:, 1], j2[:, 1], atol=1e-3)
    m = model.retarget_joints3d(src, tgt, stature=1.8, **kw)
    assert abs(m[8, 0, 0]) < 1e-5 and abs(m[8, 2, 0]) < 1e-5
    assert abs(min(m[11, 1].min(), m[14, 1].min())) < 1e-5
    with pytest.raises(ValueError):
        transmomo.joints3d_to_metres(j2, 1.8)
