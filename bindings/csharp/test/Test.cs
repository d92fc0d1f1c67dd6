// Test of Transmomo.cs with Mono: every pixel-pipeline case of the PyTorch fixtures
// (official_f16), held edges, despiking, the cached target, errors as exceptions, threads.
// Prints "N passed, M failed".
//   mcs -out:test.exe bindings/csharp/Transmomo.cs bindings/csharp/test/Test.cs
//   LD_LIBRARY_PATH=target/release mono test.exe fixtures
using System;
using System.Collections.Generic;
using System.IO;
using System.Runtime.InteropServices;
using System.Text;
using System.Threading;
using Transmomo;

static class Test
{
    static int passed, failed;

    static void Check(bool ok, string what)
    {
        if (ok) passed++;
        else { failed++; Console.WriteLine("FAILED: " + what); }
    }

    // The float32 tensors of a safetensors file (a minimal reader of its JSON header).
    static Dictionary<string, float[]> ReadTensors(string path)
    {
        var b = File.ReadAllBytes(path);
        long hlen = BitConverter.ToInt64(b, 0);
        var header = Encoding.UTF8.GetString(b, 8, (int)hlen);
        var result = new Dictionary<string, float[]>();
        int i = 0;
        while ((i = header.IndexOf("\"data_offsets\":[", i)) >= 0)
        {
            int keyEnd = header.LastIndexOf("\":{", i);
            int keyStart = header.LastIndexOf('"', keyEnd - 1) + 1;
            string key = header.Substring(keyStart, keyEnd - keyStart);
            int a = i + "\"data_offsets\":[".Length, c = header.IndexOf(',', a), e = header.IndexOf(']', c);
            long start = long.Parse(header.Substring(a, c - a)), end = long.Parse(header.Substring(c + 1, e - c - 1));
            bool f32 = header.Substring(keyEnd, i - keyEnd).Contains("\"F32\"");
            if (f32)
            {
                var v = new float[(end - start) / 4];
                Buffer.BlockCopy(b, (int)(8 + hlen + start), v, 0, v.Length * 4);
                result[key] = v;
            }
            i = e;
        }
        return result;
    }

    static double MaxDiff(float[] a, float[] b)
    {
        if (a.Length != b.Length) return double.PositiveInfinity;
        double m = 0;
        for (int i = 0; i < a.Length; i++) m = Math.Max(m, Math.Abs(a[i] - b[i]));
        return m;
    }

    static int Main(string[] args)
    {
        string dir = args.Length > 0 ? args[0] : "fixtures";
        var cases = ReadTensors(Path.Combine(dir, "official_f16_cases.safetensors"));
        Check(Library.AbiVersion == 6 && Library.Version.Split('.').Length == 3, "version queries");
        using (var model = new Model(File.ReadAllBytes(Path.Combine(dir, "official_f16.safetensors"))))
        {
            Check(model.Isa == "avx512" || model.Isa == "avx2" || model.Isa == "generic", "isa " + model.Isa);
            int ran = 0;
            foreach (var key in cases.Keys)
            {
                if (!key.StartsWith("p_") || !key.EndsWith("_opts")) continue;
                string name = key.Substring(0, key.Length - "_opts".Length);
                float[] o = cases[key], src = cases[name + "_src"], tgt = cases[name + "_tgt"], want = cases[name + "_out"];
                var opt = Options.Default(o[0], o[1]);
                opt.Units = (Units)(uint)o[2];
                opt.OfficialLength = (uint)o[3];
                if (o[4] != 0) opt = opt.WithAngles(o[5], o[6], o[7]);
                var got = model.RetargetPixels(src, tgt, opt);
                double d = MaxDiff(got, want);
                Check(d < 1e-2, name + ": max |diff| " + d + " vs PyTorch");
                if (opt.OfficialLength == 0)
                {
                    using (var t = model.EncodeTarget(tgt, o[1]))
                    {
                        var again = t.Retarget(src, opt);
                        Check(MaxDiff(again, got) == 0, name + ": cached target bit-identical");
                        if (cases.ContainsKey(name + "_out3d"))
                            Check(MaxDiff(t.RetargetJoints3d(src, opt), model.RetargetJoints3d(src, tgt, opt)) == 0,
                                  name + ": 3D joints, cached target bit-identical");
                    }
                }
                if (cases.ContainsKey(name + "_out3d"))
                {
                    double d3 = MaxDiff(model.RetargetJoints3d(src, tgt, opt), cases[name + "_out3d"]);
                    Check(d3 < 1e-2, name + ": 3D joints max |diff| " + d3 + " vs PyTorch");
                    if (opt.OfficialLength == 0)
                    {
                        var m3 = Model.Joints3dToMetres(model.RetargetJoints3d(src, tgt, opt), 1.8);
                        Check(Math.Abs(m3[8 * 3 * (src.Length / 30)]) < 1e-5, name + ": metres origin");
                    }
                }
                ran++;
            }
            Check(ran >= 4, "pipeline cases run: " + ran);
            // Held edges (tm_options.hold_edges) against PyTorch.
            var hold = ReadTensors(Path.Combine(dir, "hold_edges_cases.safetensors"));
            int held = 0;
            foreach (var key in hold.Keys)
            {
                if (!key.StartsWith("official_f16/") || !key.EndsWith("_opts")) continue;
                string name = key.Substring(0, key.Length - "_opts".Length);
                float[] o = hold[key];
                var opt = Options.Default(o[0], o[1]);
                opt.Units = (Units)(uint)o[2];
                if (o[4] != 0) opt = opt.WithAngles(o[5], o[6], o[7]);
                opt.Reading = Reading.HeldEdges;
                double d = MaxDiff(model.RetargetPixels(hold[name + "_src"], hold[name + "_tgt"], opt), hold[name + "_out"]);
                Check(d < 1e-2, name + ": held edges max |diff| " + d + " vs PyTorch");
                held++;
            }
            Check(held == 3, "held-edge cases run: " + held);
            // Four runs at two speeds with held edges, and the CLI's default (the recommended
            // reading; both are checked against their definitions in the Rust tests):
            // different, finite results, through the reading flags and their names.
            {
                var opt = Options.Default(720, 1080);
                Check(opt.Reading == Reading.Plain && opt.Size.ToUInt64() == (ulong)Marshal.SizeOf(typeof(Options)),
                      "options: size set, plain reading by default");
                opt.Units = Units.Source;
                opt.Reading = Reading.Flips | Reading.HeldEdges;
                var src = hold["official_f16/neq_src"];
                var tgt = hold["official_f16/neq_tgt"];
                var oneSpeed = model.RetargetPixels(src, tgt, opt);
                opt.Reading = Readings.Parse("flips+held-edges+two-speeds");
                var twoSpeeds = model.RetargetPixels(src, tgt, opt);
                double d = MaxDiff(oneSpeed, twoSpeeds);
                Check(d > 0.05 && Array.TrueForAll(twoSpeeds, v => !float.IsNaN(v) && !float.IsInfinity(v)),
                      "half speed changes the result: " + d);
                opt.Reading = Readings.Parse("recommended");
                Check(opt.Reading == Reading.Recommended, "reading names: recommended");
                try { Readings.Parse("fast"); Check(false, "unknown reading accepted"); }
                catch (TransmomoException e) { Check(e.Status == Status.InvalidArgument && e.Message.Contains("fast"), "unknown reading: " + e.Message); }
                var chosen = model.RetargetPixels(src, tgt, opt);
                double dc = Math.Min(MaxDiff(oneSpeed, chosen), MaxDiff(twoSpeeds, chosen));
                Check(dc > 0.05 && Array.TrueForAll(chosen, v => !float.IsNaN(v) && !float.IsInfinity(v)),
                      "adaptive speed changes the result: " + dc);
            }
            // Detector outliers (tm_despike) against the numpy reference.
            var input = ReadTensors(Path.Combine(dir, "input_cases.safetensors"));
            for (int k = 0; k < 9; k++)
            {
                string p = "despike_" + k + "_";
                float[] mask;
                int[] swapped;
                var fixedUp = Input.Despike(input[p + "x"], out mask, out swapped, input[p + "threshold"][0]);
                Check(MaxDiff(mask, input[p + "mask"]) == 0, p + "outliers found");
                Check(MaxDiff(fixedUp, input[p + "out"]) < 1e-3, p + "filled");
                Check(swapped[0] == (int)input[p + "swapped"][0] && swapped[1] == (int)input[p + "swapped"][1],
                      p + "swapped back");
            }
            try { float[] m; int[] w; Input.Despike(cases["p_eq64_src"], out m, out w, -1f); Check(false, "negative threshold accepted"); }
            catch (TransmomoException e) { Check(e.Status == Status.InvalidArgument, "despike threshold: " + e.Message); }
            // Errors are exceptions with the library's status.
            var s64 = cases["p_eq64_src"];
            var bad = (float[])s64.Clone();
            bad[7] = float.NaN;
            try { model.RetargetPixels(bad, s64, Options.Default()); Check(false, "NaN accepted"); }
            catch (TransmomoException e) { Check(e.Status == Status.NonFinite && e.Message.Contains("source: value 7"), "NaN: " + e.Message); }
            try { model.RetargetPixels(s64, bad, Options.Default()); Check(false, "NaN target accepted"); }
            catch (TransmomoException e) { Check(e.Status == Status.NonFinite && e.Message.Contains("target"), "NaN target: " + e.Message); }
            try { new Model(new byte[] { 1, 2, 3 }); Check(false, "garbage model accepted"); }
            catch (TransmomoException e)
            {
                Check(e.Status == Status.InvalidFile && e.Message.Length > 10, "bad file: " + e.Message);
                Check(e.Message.IndexOf("invalid safetensors file", StringComparison.OrdinalIgnoreCase) ==
                          e.Message.LastIndexOf("invalid safetensors file", StringComparison.OrdinalIgnoreCase),
                      "bad file: the prefix once: " + e.Message);
            }
            try { model.RetargetPixels(new float[31], s64, Options.Default()); Check(false, "bad shape accepted"); }
            catch (ArgumentException) { passed++; }
            // Threads sharing the model, each with its own (thread-static) workspace.
            var expect = model.RetargetPixels(s64, cases["p_eq64_tgt"], Options.Default(720, 1080));
            bool same = true;
            var threads = new Thread[4];
            for (int k = 0; k < 4; k++)
            {
                threads[k] = new Thread(() =>
                {
                    for (int r = 0; r < 10; r++)
                        if (MaxDiff(model.RetargetPixels(s64, cases["p_eq64_tgt"], Options.Default(720, 1080)), expect) != 0) same = false;
                });
                threads[k].Start();
            }
            foreach (var t in threads) t.Join();
            Check(same, "threads give identical results");
        }
        Console.WriteLine(passed + " passed, " + failed + " failed");
        return failed == 0 ? 0 : 1;
    }
}
