// Transmomo.cs: C# bindings of libtransmomo (P/Invoke over include/transmomo.h), one file a
// Unity project can drop in beside the native plug-in. Define TRANSMOMO_STATIC for builds
// that link the library statically (iOS: [DllImport("__Internal")]).
//
//   var model = new Transmomo.Model(File.ReadAllBytes("demo_f16.safetensors"));
//   float[] outJoints = model.RetargetPixels(src, tgt, new Transmomo.Options { SourceHeight = 720, TargetHeight = 1080 });
//
// Arrays are (15, 2, T) float[] in C order: element [j][c][t] at (j*2 + c)*T + t, pixels,
// y down. A failing call throws TransmomoException with the library's status and text. A
// Model and a Target are immutable and may be shared by threads; each call brings its own
// workspace (kept per thread). The library keeps no global state, so the Unity Editor,
// which never unloads native plug-ins, can load it once for all play sessions.
using System;
using System.Runtime.InteropServices;
using System.Text;

namespace Transmomo
{
    /// <summary>tm_status values (stable within an ABI version).</summary>
    public enum Status : uint
    {
        Ok = 0, NullParameter = 1, InvalidFile = 2, MissingTensor = 3, BadTensor = 4, BadMetadata = 5,
        InvalidShape = 6, WorkspaceTooSmall = 7, BufferTooSmall = 8, NonFinite = 9, SequenceTooShort = 10,
        InvalidLength = 11, InvalidArgument = 12, Misaligned = 13, Panic = 14, AllocationFailed = 15,
        MissingJoint = 16,
    }

    /// <summary>Output units (TM_UNITS_*).</summary>
    public enum Units : uint { Official = 0, Source = 1, Target = 2 }

    /// <summary>A libtransmomo call failed.</summary>
    public class TransmomoException : Exception
    {
        public readonly Status Status;
        public TransmomoException(Status status, string detail)
            : base(Text(status, detail))
        {
            Status = status;
        }

        // The loader's messages already start with the status text: say it once.
        static string Text(Status status, string detail)
        {
            string text = Native.StatusText(status);
            if (string.IsNullOrEmpty(detail)) return text;
            return detail.StartsWith(text, StringComparison.OrdinalIgnoreCase) ? detail : text + ": " + detail;
        }
    }

    /// <summary>How the network reads the source (TM_READING_*): Plain (one run, the
    /// official computation, the default), Recommended (the transmomo tool's default), or
    /// flags ORed. Reading.Parse takes the names the tool's --reading takes.</summary>
    [Flags]
    public enum Reading : uint
    {
        Plain = 0, Flips = 1, HeldEdges = 2, TwoSpeeds = 4, ChosenSpeeds = 8, Recommended = 11,
    }

    /// <summary>Reading names: "plain", "recommended", or parts joined by "+".</summary>
    public static class Readings
    {
        /// <summary>The reading a name stands for (tm_reading_parse).</summary>
        public static Reading Parse(string name)
        {
            uint flags;
            Native.Check(Native.tm_reading_parse(name, out flags), "reading \"" + name + "\"");
            return (Reading)flags;
        }
    }

    /// <summary>tm_options, laid out as the C struct (size-prefixed: Default() sets Size).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Options
    {
        public UIntPtr Size;
        public double SourceHeight;
        public double TargetHeight;
        public Units Units;
        public Reading Reading;
        public uint UseAngles;
        public uint OfficialLength;
        public double AngleX, AngleY, AngleZ;

        /// <summary>tm_options_default(), then the frame heights.</summary>
        public static Options Default(double sourceHeight = 512, double targetHeight = 512)
        {
            var o = new Options();
            Native.Check(Native.tm_options_default(ref o));
            o.SourceHeight = sourceHeight;
            o.TargetHeight = targetHeight;
            return o;
        }

        /// <summary>A novel view: radians relative to the body basis (Z about the vertical).</summary>
        public Options WithAngles(double x, double y, double z)
        {
            var o = this;
            o.UseAngles = 1;
            o.AngleX = x;
            o.AngleY = y;
            o.AngleZ = z;
            return o;
        }
    }

    internal sealed class ModelHandle : SafeHandle
    {
        public ModelHandle() : base(IntPtr.Zero, true) { }
        public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
        protected override bool ReleaseHandle() { Native.tm_model_free(handle); return true; }
    }

    internal sealed class TargetHandle : SafeHandle
    {
        public TargetHandle() : base(IntPtr.Zero, true) { }
        public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
        protected override bool ReleaseHandle() { Native.tm_target_free(handle); return true; }
    }

    internal static class Native
    {
#if TRANSMOMO_STATIC
        const string Lib = "__Internal";
#else
        const string Lib = "transmomo";
#endif
        [DllImport(Lib)] public static extern IntPtr tm_status_str(uint status);
        [DllImport(Lib)] public static extern IntPtr tm_version_string();
        [DllImport(Lib)] public static extern uint tm_abi_version();
        [DllImport(Lib)] public static extern Status tm_options_default(ref Options o);
        [DllImport(Lib)] public static extern Status tm_reading_parse([MarshalAs(UnmanagedType.LPStr)] string name, out uint flags);
        [DllImport(Lib)] public static extern Status tm_model_new(byte[] bytes, UIntPtr len, byte[] message, UIntPtr messageLen, out ModelHandle model);
        [DllImport(Lib)] public static extern void tm_model_free(IntPtr model);
        [DllImport(Lib)] public static extern Status tm_model_isa(ModelHandle model, out IntPtr name);
        [DllImport(Lib)] public static extern Status tm_pipeline_output_frames(ModelHandle model, UIntPtr ts, UIntPtr tt, ref Options o, out UIntPtr frames);
        [DllImport(Lib)] public static extern Status tm_pipeline_workspace_size(ModelHandle model, UIntPtr ts, UIntPtr tt, ref Options o, out UIntPtr bytes);
        [DllImport(Lib)] public static extern Status tm_retarget_pixels(ModelHandle model, float[] src, UIntPtr ts, float[] tgt, UIntPtr tt, ref Options o, float[] output, UIntPtr outLen, byte[] ws, UIntPtr wsLen, out UIntPtr framesOut);
        [DllImport(Lib)] public static extern Status tm_joints3d_workspace_size(ModelHandle model, UIntPtr ts, UIntPtr tt, ref Options o, out UIntPtr bytes);
        [DllImport(Lib)] public static extern Status tm_retarget_joints3d(ModelHandle model, float[] src, UIntPtr ts, float[] tgt, UIntPtr tt, ref Options o, float[] output, UIntPtr outLen, byte[] ws, UIntPtr wsLen, out UIntPtr framesOut);
        [DllImport(Lib)] public static extern Status tm_source_joints3d_workspace_size(ModelHandle model, UIntPtr frames, ref Options o, out UIntPtr bytes);
        [DllImport(Lib)] public static extern Status tm_target_retarget_joints3d(ModelHandle model, TargetHandle target, float[] src, UIntPtr ts, ref Options o, float[] output, UIntPtr outLen, byte[] ws, UIntPtr wsLen, out UIntPtr framesOut);
        [DllImport(Lib)] public static extern Status tm_despike(float[] x, UIntPtr frames, float threshold, float[] mask, UIntPtr maskLen, UIntPtr[] filled, UIntPtr[] swapped);
        [DllImport(Lib)] public static extern Status tm_joints3d_to_metres(float[] x, UIntPtr frames, double statureM, float[] output, UIntPtr outLen, out double scale);
        [DllImport(Lib)] public static extern Status tm_target_workspace_size(ModelHandle model, UIntPtr frames, out UIntPtr bytes);
        [DllImport(Lib)] public static extern Status tm_target_new(ModelHandle model, float[] target, UIntPtr frames, double height, byte[] ws, UIntPtr wsLen, out TargetHandle target_out);
        [DllImport(Lib)] public static extern void tm_target_free(IntPtr target);
        [DllImport(Lib)] public static extern Status tm_source_workspace_size(ModelHandle model, UIntPtr frames, ref Options o, out UIntPtr bytes);
        [DllImport(Lib)] public static extern Status tm_target_retarget(ModelHandle model, TargetHandle target, float[] src, UIntPtr ts, ref Options o, float[] output, UIntPtr outLen, byte[] ws, UIntPtr wsLen, out UIntPtr framesOut);

        public static string StatusText(Status s) { return Marshal.PtrToStringAnsi(tm_status_str((uint)s)); }

        public static void Check(Status s, string detail = null)
        {
            if (s != Status.Ok) throw new TransmomoException(s, detail);
        }

        [ThreadStatic] static byte[] workspace;

        /// <summary>This thread's workspace, grown to `bytes`.</summary>
        public static byte[] Workspace(UIntPtr bytes)
        {
            ulong n = bytes.ToUInt64();
            if (workspace == null || (ulong)workspace.Length < n) workspace = new byte[Math.Max(n, 16UL)];
            return workspace;
        }

        public static UIntPtr Frames(float[] x, string what)
        {
            if (x == null) throw new ArgumentNullException(what);
            if (x.Length == 0 || x.Length % 30 != 0) throw new ArgumentException(what + " must be (15, 2, T) floats, T >= 1");
            Finite(x, what);
            return (UIntPtr)(ulong)(x.Length / 30);
        }

        /// <summary>Throws NonFinite naming the array and the first bad value.</summary>
        public static void Finite(float[] x, string what)
        {
            for (int i = 0; i < x.Length; i++)
                if (float.IsNaN(x[i]) || float.IsInfinity(x[i]))
                    throw new TransmomoException(Status.NonFinite, what + ": value " + i + " is NaN or infinite");
        }
    }

    /// <summary>A loaded model (tm_model_new): immutable, shareable across threads.</summary>
    public sealed class Model : IDisposable
    {
        internal readonly ModelHandle Handle;

        public Model(byte[] safetensors)
        {
            if (safetensors == null) throw new ArgumentNullException("safetensors");
            var msg = new byte[512];
            ModelHandle h;
            var s = Native.tm_model_new(safetensors, (UIntPtr)(ulong)safetensors.Length, msg, (UIntPtr)512UL, out h);
            if (s != Status.Ok)
            {
                int n = Array.IndexOf(msg, (byte)0);
                throw new TransmomoException(s, Encoding.UTF8.GetString(msg, 0, n < 0 ? msg.Length : n));
            }
            Handle = h;
        }

        /// <summary>The kernels the model runs: "avx512", "avx2" or "generic".</summary>
        public string Isa
        {
            get
            {
                IntPtr p;
                Native.Check(Native.tm_model_isa(Handle, out p));
                return Marshal.PtrToStringAnsi(p);
            }
        }

        /// <summary>The source's motion on the target's body (tm_retarget_pixels).</summary>
        public float[] RetargetPixels(float[] source, float[] target, Options options)
        {
            UIntPtr ts = Native.Frames(source, "source"), tt = Native.Frames(target, "target"), n, ws;
            Native.Check(Native.tm_pipeline_output_frames(Handle, ts, tt, ref options, out n));
            Native.Check(Native.tm_pipeline_workspace_size(Handle, ts, tt, ref options, out ws));
            var output = new float[30 * n.ToUInt64()];
            var w = Native.Workspace(ws);
            UIntPtr got;
            Native.Check(Native.tm_retarget_pixels(Handle, source, ts, target, tt, ref options, output,
                (UIntPtr)(ulong)output.Length, w, (UIntPtr)(ulong)w.Length, out got));
            return output;
        }

        /// <summary>The decoder's 3D joints (tm_retarget_joints3d): (15, 3, T), right-handed,
        /// y up (x the image's x, y the image's y negated, z towards the camera). Unity is
        /// left-handed: negate z for its axes.</summary>
        public float[] RetargetJoints3d(float[] source, float[] target, Options options)
        {
            UIntPtr ts = Native.Frames(source, "source"), tt = Native.Frames(target, "target"), n, ws;
            Native.Check(Native.tm_pipeline_output_frames(Handle, ts, tt, ref options, out n));
            Native.Check(Native.tm_joints3d_workspace_size(Handle, ts, tt, ref options, out ws));
            var output = new float[45 * n.ToUInt64()];
            var w = Native.Workspace(ws);
            UIntPtr got;
            Native.Check(Native.tm_retarget_joints3d(Handle, source, ts, target, tt, ref options, output,
                (UIntPtr)(ulong)output.Length, w, (UIntPtr)(ulong)w.Length, out got));
            return output;
        }

        /// <summary>3D joints (15, 3, T) in metres for a person statureM tall, floor at
        /// y = 0 (tm_joints3d_to_metres).</summary>
        public static float[] Joints3dToMetres(float[] joints, double statureM)
        {
            if (joints.Length == 0 || joints.Length % 45 != 0)
                throw new TransmomoException(Status.InvalidShape, "joints must be (15, 3, T)");
            Native.Finite(joints, "joints");
            var output = new float[joints.Length];
            double k;
            Native.Check(Native.tm_joints3d_to_metres(joints, (UIntPtr)(ulong)(joints.Length / 45), statureM, output,
                (UIntPtr)(ulong)output.Length, out k));
            return output;
        }

        /// <summary>Encodes a target performer once, for many Target.Retarget calls.</summary>
        public Target EncodeTarget(float[] target, double frameHeight)
        {
            return new Target(this, target, frameHeight);
        }

        public void Dispose() { Handle.Dispose(); }
    }

    /// <summary>A target performer encoded once (tm_target_new).</summary>
    public sealed class Target : IDisposable
    {
        readonly Model model;
        readonly TargetHandle handle;

        internal Target(Model model, float[] target, double frameHeight)
        {
            this.model = model;
            UIntPtr tt = Native.Frames(target, "target"), ws;
            Native.Check(Native.tm_target_workspace_size(model.Handle, tt, out ws));
            var w = Native.Workspace(ws);
            Native.Check(Native.tm_target_new(model.Handle, target, tt, frameHeight, w, (UIntPtr)(ulong)w.Length, out handle));
        }

        /// <summary>tm_target_retarget: the source onto this target, (15, 2, T_source).</summary>
        public float[] Retarget(float[] source, Options options)
        {
            UIntPtr ts = Native.Frames(source, "source"), ws;
            Native.Check(Native.tm_source_workspace_size(model.Handle, ts, ref options, out ws));
            var output = new float[source.Length];
            var w = Native.Workspace(ws);
            UIntPtr got;
            Native.Check(Native.tm_target_retarget(model.Handle, handle, source, ts, ref options, output,
                (UIntPtr)(ulong)output.Length, w, (UIntPtr)(ulong)w.Length, out got));
            return output;
        }

        /// <summary>tm_target_retarget_joints3d: 3D joints (15, 3, T_source) onto this target.</summary>
        public float[] RetargetJoints3d(float[] source, Options options)
        {
            UIntPtr ts = Native.Frames(source, "source"), ws;
            Native.Check(Native.tm_source_joints3d_workspace_size(model.Handle, ts, ref options, out ws));
            var output = new float[source.Length / 30 * 45];
            var w = Native.Workspace(ws);
            UIntPtr got;
            Native.Check(Native.tm_target_retarget_joints3d(model.Handle, handle, source, ts, ref options, output,
                (UIntPtr)(ulong)output.Length, w, (UIntPtr)(ulong)w.Length, out got));
            return output;
        }

        public void Dispose() { handle.Dispose(); }
    }

    /// <summary>Pose-detector input helpers that need no model.</summary>
    public static class Input
    {
        /// <summary>Detector errors (tm_despike): left/right swaps of the upper or lower body
        /// undone, and joints more than `threshold` person sizes (0: the default, 0.12) from
        /// their 9-frame running median filled in time, in a copy of the (15, 2, T) `joints`.
        /// `mask` (15, T) is 0 where an outlier was filled, 1 elsewhere; `swapped` holds the
        /// frames whose upper and lower body were swapped back. What the transmomo tool does
        /// to every input by default.</summary>
        public static float[] Despike(float[] joints, out float[] mask, out int[] swapped, float threshold = 0f)
        {
            var frames = Native.Frames(joints, "joints");
            var x = (float[])joints.Clone();
            mask = new float[15 * (int)frames.ToUInt64()];
            var sw = new UIntPtr[2];
            Native.Check(Native.tm_despike(x, frames, threshold, mask, (UIntPtr)(ulong)mask.Length, null, sw));
            swapped = new int[] { (int)sw[0].ToUInt64(), (int)sw[1].ToUInt64() };
            return x;
        }
    }

    public static class Library
    {
        public static string Version { get { return Marshal.PtrToStringAnsi(Native.tm_version_string()); } }
        public static uint AbiVersion { get { return Native.tm_abi_version(); } }
    }
}
