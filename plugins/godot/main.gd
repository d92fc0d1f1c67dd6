extends Spatial
# The demo and its headless test: the bundled real detector track (data/track.json) streams
# through libtransmomo onto the target body (data/target.json), one frame per _process tick,
# and each frame that becomes final poses a 15-bone Skeleton from its 3D joints (metres).
# Checked on the way: the bones' global positions read back from the Skeleton equal the
# library's output within 1e-4 m, every frame arrives within the stated latency, and a bad
# model path or a malformed frame is an error message, not a crash. It ends with one line
# "N passed, 0 failed" and exits 0 (1 on a failure).

const NAMES = ["Nose", "Neck", "RShoulder", "RElbow", "RWrist", "LShoulder", "LElbow", "LWrist",
	"MidHip", "RHip", "RKnee", "RAnkle", "LHip", "LKnee", "LAnkle"]
# Each joint's parent in the rig (the mid-hip is the root), and the order the bones are
# added in (every parent before its children).
const PARENT = [1, 8, 1, 2, 3, 1, 5, 6, -1, 8, 9, 10, 8, 12, 13]
const ORDER = [8, 1, 0, 2, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14]
const LIMBS = [0, 2, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14]
const MIN_CONF = 0.3
const TOLERANCE = 1e-4

var tm
var skeleton
var bone = []          # joint -> bone index
var frames = []        # the detector frames to push (45 values each)
var next = 0           # the next frame to push
var returned = 0       # frames the stream has returned
var latency = 0
var passed = 0
var failed = 0
var worst = 0.0        # largest readback difference, metres
var waits = []         # pushes each returned frame waited
var tick_usec = []     # push + pose per _process tick
var push_usec = []     # the push call alone
var done = false


func check(ok, what):
	if ok:
		passed += 1
	else:
		failed += 1
		printerr("FAILED: ", what)


func read_json(path):
	var f = File.new()
	if f.open(path, File.READ) != OK:
		return null
	var j = JSON.parse(f.get_as_text())
	f.close()
	return j.result


func _ready():
	skeleton = $Skeleton
	for j in ORDER:
		skeleton.add_bone(NAMES[j])
	for j in range(15):
		bone.append(skeleton.find_bone(NAMES[j]))
	for j in range(15):
		if PARENT[j] >= 0:
			skeleton.set_bone_parent(bone[j], bone[PARENT[j]])
	tm = load("res://bin/transmomo.gdns").new()
	# Errors are messages.
	check(not tm.load_model("/no/such/model.safetensors"), "a missing model file is refused")
	check(tm.last_error().find("cannot read") >= 0, "a missing model file is named: " + tm.last_error())
	check(tm.push(PoolRealArray([1.0, 2.0, 3.0]), MIN_CONF) == null, "push before start is an error")
	var model = ProjectSettings.globalize_path("res://bin/demo_f16.safetensors")
	check(tm.load_model(model), "the bundled model loads: " + tm.last_error())
	var target = read_json("res://data/target.json")
	var tgt = PoolRealArray()
	for row in target["frames"]:
		for v in row:
			tgt.append(v)
	check(tm.set_target(tgt, float(target["size"][1])), "set_target: " + tm.last_error())
	var track = read_json("res://data/track.json")
	var height = float(track["size"][1])
	# The stream starts at the first frame in which every limb joint has been seen; the
	# calibration clip for its view code is the track's fully confident frames.
	var seen = []
	for j in range(15):
		seen.append(false)
	var started = false
	var calib = PoolRealArray()
	for row in track["frames"]:
		var all_seen = true
		var confident = true
		for j in range(15):
			if row[3 * j + 2] >= MIN_CONF:
				seen[j] = true
			else:
				confident = false
		for j in LIMBS:
			all_seen = all_seen and seen[j]
		started = started or all_seen
		if started:
			frames.append(PoolRealArray(row))
		if confident:
			for j in range(15):
				calib.append(row[3 * j])
				calib.append(row[3 * j + 1])
	check(tm.start(calib, height, 1.75), "start: " + tm.last_error())
	latency = tm.latency()
	check(latency >= 8, "the stream's latency: %d frames" % latency)
	# Malformed frames: messages, and the stream goes on as before.
	check(tm.push(PoolRealArray([1.0, 2.0]), MIN_CONF) == null, "a short frame is refused")
	check(tm.last_error().find("45 values") >= 0, "a short frame is named: " + tm.last_error())
	var bad = PoolRealArray(frames[0])
	bad[6] = NAN
	check(tm.push(bad, MIN_CONF) == null, "a confident NaN joint is refused")
	check(tm.last_error().find("NaN") >= 0 or tm.last_error().find("finite") >= 0,
		"a confident NaN joint is named: " + tm.last_error())
	print("streaming %d detector frames (latency %d) ..." % [frames.size(), latency])


# Poses the skeleton from frame k of `out` (45 values a frame, metres) and checks the
# bones' global positions against it.
func pose(out, k):
	var p = []
	for j in range(15):
		p.append(Vector3(out[45 * k + 3 * j], out[45 * k + 3 * j + 1], out[45 * k + 3 * j + 2]))
	for j in range(15):
		var offset = p[j] if PARENT[j] < 0 else p[j] - p[PARENT[j]]
		skeleton.set_bone_pose(bone[j], Transform(Basis(), offset))
	var d = 0.0
	for j in range(15):
		d = max(d, skeleton.get_bone_global_pose(bone[j]).origin.distance_to(p[j]))
	worst = max(worst, d)
	return d <= TOLERANCE


func take(out, pushes):
	if out == null:
		check(false, "the stream returned an error: " + tm.last_error())
		return
	var n = out.size() / 45
	var ok = true
	for k in range(n):
		ok = pose(out, k) and ok
		waits.append(pushes - 1 - returned)
		returned += 1
	if n > 0:
		check(ok, "bone positions equal the stream's output (%d frames)" % n)


func _process(_delta):
	if done:
		return
	if next < frames.size():
		var t0 = OS.get_ticks_usec()
		var out = tm.push(frames[next], MIN_CONF)
		var t1 = OS.get_ticks_usec()
		next += 1
		take(out, next)
		tick_usec.append(OS.get_ticks_usec() - t0)
		push_usec.append(t1 - t0)
		return
	var pushed_by_push = returned
	take(tm.flush(), next + latency)
	done = true
	check(returned == frames.size(), "every pushed frame came out once (%d of %d)" % [returned, frames.size()])
	var max_wait = 0
	for k in range(pushed_by_push):
		max_wait = max(max_wait, waits[k])
	check(pushed_by_push > 0 and max_wait <= latency, "frames arrive within the latency (%d <= %d)" % [max_wait, latency])
	check(worst <= TOLERANCE, "largest bone readback difference %s m" % str(worst))
	tick_usec.sort()
	push_usec.sort()
	print("per frame inside Godot: median %d us (push %d us), largest bone readback difference %s m" %
		[tick_usec[tick_usec.size() / 2], push_usec[push_usec.size() / 2], str(worst)])
	tm = null  # freed here: nothing outlives the scene
	print("%d passed, %d failed" % [passed, failed])
	OS.exit_code = 0 if failed == 0 else 1
	get_tree().quit()
