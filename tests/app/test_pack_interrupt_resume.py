"""A killed pack loses nothing: `sinterbed pack` stopped by SIGTERM (what `kill`, timeout(1) or a
batch scheduler sends) writes a checkpoint, exits with 128 + 15 and says how to resume; `--resume`
in the same folder finishes the pour, and the bed equals, to the last bit, the bed of the same
recipe packed without a stop, and its wall time counts the killed part too. A checkpoint written
from another recipe is not resumed: the pack starts afresh and says so. Ctrl-C (SIGINT)
checkpoints and exits 130 the same way; bed.vtp is VTK XML PolyData with one point per bead at its
position and radius. `sinterbed run` sent SIGTERM alone (not its process group) during its pack
passes the signal on: the pack checkpoints and is gone when run exits with 143, and the same
command then finishes the bed bit-identically and reports the whole pack's wall time, the killed
part included.

Environment: SINTERBED (the program), WORKDIR (a scratch folder), SINTERBED_SOURCE (the tree)."""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
SRC = os.environ["SINTERBED_SOURCE"]
RECIPE_MAKER = os.path.join(SRC, "benchmarks", "dem", "make_pour_recipe.py")
REF_DIR, CUT_DIR = os.path.join(WORK, "uninterrupted"), os.path.join(WORK, "killed")
CKPT = os.path.join(CUT_DIR, "checkpoint.h5")


def make_recipe(name, seed):
    # 1,800 glass beads of 6 mm in a 60 mm pot (the CI packing test's pour), with a
    # checkpoint every 0.02 s of simulated time
    text = subprocess.run([sys.executable, RECIPE_MAKER, "--d", "0.006", "--D", "0.060", "--H", "0.17",
                           "--hbed", "0.12", "--mu", "0.29", "--e", "0.73", "--tsettle", "0.3",
                           "--seed", str(seed)], check=True, capture_output=True, text=True).stdout
    assert "[output]" in text
    text = text.replace("[output]", "[output]\ncheckpoint_interval = 0.02\nsnapshot_interval = 0.05")
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def pack_command(recipe, out, *extra):
    return [BIN, "pack", recipe, "-o", out, "--threads", "1", "-q", *extra]


def pack(recipe, out, *extra):
    return subprocess.run(pack_command(recipe, out, *extra), capture_output=True, text=True, timeout=600)


def bed(out):
    with h5py.File(os.path.join(out, "bed.h5"), "r") as f:
        return {k: f["particles"][k][()] for k in ("id", "position", "velocity", "angular_velocity", "radius")}


def same_bed(b0, b1):
    """Every dataset equal, shape and bits."""
    return all(b0[k].shape == b1[k].shape and np.array_equal(b0[k], b1[k]) for k in b0)


def wait_for_checkpoints(proc, ckpt):
    """Until proc has written its second periodic checkpoint, or ended."""
    t0, seen = time.time(), []
    while proc.poll() is None and time.time() - t0 < 300:
        if os.path.exists(ckpt):
            m = os.path.getmtime(ckpt)
            if not seen or seen[-1] != m:
                seen.append(m)
            if len(seen) >= 2:
                return
        time.sleep(0.05)


def wait_for_simulated_time(proc, ckpt, t_min):
    """Until proc's checkpoint has reached t_min seconds of simulated time, or proc ended."""
    t0 = time.time()
    while proc.poll() is None and time.time() - t0 < 300:
        if os.path.exists(ckpt):
            try:
                with h5py.File(ckpt, "r") as f:
                    if float(f.attrs["time"]) >= t_min:
                        return
            except (OSError, KeyError):
                pass  # replaced while being opened: the next poll reads the new one
        time.sleep(0.05)


def packs_on(folder):
    """`sinterbed pack` processes writing into folder (a pack left running). The subcommand is
    matched as an argument of its own: the work folder's path itself contains "pack"."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            args = open(f"/proc/{pid}/cmdline", "rb").read().decode(errors="replace").split("\0")
        except OSError:
            continue
        if "pack" in args and any(folder in x for x in args):
            found.append(pid)
    return found


def pour_frames(out):
    """(time, file) of each frame in OUT/pour/pour.pvd."""
    root = ET.parse(os.path.join(out, "pour", "pour.pvd")).getroot()
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


# The steps are module fixtures, each first asked for by a test after the previous step's: the
# tests run in this file's order, and so do the steps, each in the folder state the one before left.

@pytest.fixture(scope="module")
def recipe():
    os.makedirs(WORK, exist_ok=True)
    for d in (REF_DIR, CUT_DIR, os.path.join(WORK, "seed6")):
        shutil.rmtree(d, ignore_errors=True)  # a previous run's beds and checkpoints
    return make_recipe("pour.toml", 5)


@pytest.fixture(scope="module")
def reference(recipe):
    """The pack without a stop."""
    return pack(recipe, REF_DIR)


@pytest.fixture(scope="module")
def reference_bed(reference):
    assert reference.returncode == 0 and os.path.exists(os.path.join(REF_DIR, "bed.h5")), \
        f"uninterrupted pack finishes (rc {reference.returncode}) {reference.stderr[-300:]}"
    return bed(REF_DIR)


@pytest.fixture(scope="module")
def killed(recipe):
    """The same pack sent SIGTERM once it has written its second periodic checkpoint (mid-pour: the
    pour fills for about 0.3 s, then settles for 0.3 s)."""
    proc = subprocess.Popen(pack_command(recipe, CUT_DIR), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for_checkpoints(proc, CKPT)
    still_running = proc.poll() is None
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    return {"still_running": still_running, "rc": proc.returncode, "err": err,
            "bed": os.path.exists(os.path.join(CUT_DIR, "bed.h5"))}


@pytest.fixture(scope="module")
def resumed(recipe, killed):
    """--resume of the killed pack: the killed part's wall time, the result and its wall time."""
    with h5py.File(CKPT, "r") as f:
        wall_killed = float(f.attrs.get("wall_time", 0.0))
    t = time.time()
    r = pack(recipe, CUT_DIR, "--resume")
    return {"wall_killed": wall_killed, "r": r, "seconds": time.time() - t}


@pytest.fixture(scope="module")
def resumed_bed(resumed):
    r = resumed["r"]
    assert r.returncode == 0, f"--resume continues from the checkpoint (rc {r.returncode}): {r.stdout[:200]!r}"
    with h5py.File(os.path.join(CUT_DIR, "bed.h5"), "r") as f:
        report = {"wall_time": float(f["report"].attrs["wall_time"]), "settled": int(f["report"].attrs["settled"])}
    return bed(CUT_DIR), report


def test_the_uninterrupted_pack_finishes(reference):
    assert reference.returncode == 0, f"uninterrupted pack finishes (rc {reference.returncode}) {reference.stderr[-300:]}"


def test_the_pack_is_still_running_when_sigterm_is_sent(killed):
    assert killed["still_running"], \
        "the pack is still running when SIGTERM is sent (else the pour is too short for this check)"


def test_sigterm_gives_exit_status_143(killed):
    assert killed["rc"] == 128 + signal.SIGTERM, f"SIGTERM: exit status 143 (got {killed['rc']})"


def test_sigterm_message_names_the_checkpoint_and_how_to_resume(killed):
    err = killed["err"]
    assert "terminated (SIGTERM)" in err and "checkpoint written to" in err and "--resume" in err, \
        f"SIGTERM: the message names the checkpoint and how to resume: {err.strip()[-200:]!r}"


def test_sigterm_leaves_no_bed_file_from_an_unfinished_pour(killed):
    assert not killed["bed"], "SIGTERM: no bed file from an unfinished pour"


def test_the_checkpoint_stores_the_packs_wall_time_so_far(resumed):
    assert resumed["wall_killed"] > 0, f"the checkpoint stores the pack's wall time so far ({resumed['wall_killed']:.2f} s)"


def test_resume_continues_from_the_checkpoint(resumed):
    r = resumed["r"]
    assert r.returncode == 0 and "restarted from" in r.stdout, \
        f"--resume continues from the checkpoint (rc {r.returncode}): {r.stdout[:200]!r}"


def test_the_bed_has_its_beads(reference_bed, resumed_bed):
    assert len(reference_bed["id"]) > 1000, f"the bed has its beads ({len(reference_bed['id'])})"


def test_the_killed_and_resumed_bed_is_bit_identical_to_the_uninterrupted_one(reference_bed, resumed_bed):
    assert same_bed(reference_bed, resumed_bed[0]), "the killed-and-resumed bed is bit-identical to the uninterrupted one"


def test_the_resumed_beds_wall_time_counts_the_killed_part_too(resumed, resumed_bed):
    wall_killed, wall_bed = resumed["wall_killed"], resumed_bed[1]["wall_time"]
    # the whole pack: the killed part plus the resumed part's own time, which the resumed pack prints
    m = re.search(r"wall time +([0-9.]+) s \(1 thread\(s\)\); ([0-9.]+) s with the parts before the restart",
                  resumed["r"].stdout)
    part, total = (float(m.group(1)), float(m.group(2))) if m else (float("nan"), float("nan"))
    assert abs(total - (wall_killed + part)) < 0.011 and abs(wall_bed - total) < 0.006 and part <= resumed["seconds"], \
        (f"the resumed bed's wall time counts the killed part too: bed {wall_bed:.2f} s = killed part "
         f"{wall_killed:.2f} s + resumed part {part:.2f} s (printed total {total:.2f} s, resume took "
         f"{resumed['seconds']:.2f} s)")


def test_bed_h5_says_whether_the_settle_met_its_thresholds_and_an_unsettled_bed_is_warned_of(resumed, resumed_bed):
    settled = resumed_bed[1]["settled"]
    warned = "did not settle within settle.max_time" in resumed["r"].stderr
    assert settled in (0, 1) and warned == (settled == 0), \
        (f"bed.h5 says whether the settle met its thresholds (settled = {settled}), and an unsettled bed is "
         f"warned of (warned: {warned})")


# The pour as a time series: a pack killed and resumed lists the same frames, at the same
# times, as the uninterrupted one (none repeated, none lost), and every frame file exists.
@pytest.fixture(scope="module")
def frames(reference, resumed):
    assert (os.path.exists(os.path.join(REF_DIR, "pour", "pour.pvd"))
            and os.path.exists(os.path.join(CUT_DIR, "bed.h5"))), "both packs wrote a pour series (pour/pour.pvd)"
    return pour_frames(REF_DIR), pour_frames(CUT_DIR)


def test_the_resumed_packs_pour_series_has_the_uninterrupted_ones_frame_times(frames):
    f0, f1 = frames
    assert len(f0) >= 10 and [t for t, _ in f0] == [t for t, _ in f1], \
        f"the resumed pack's pour series has the uninterrupted one's {len(f0)} frame times ({len(f1)} frames)"


def test_every_indexed_frame_file_exists(frames):
    missing = [n for _, n in frames[1] if not os.path.exists(os.path.join(CUT_DIR, "pour", n))]
    assert not missing, f"every indexed frame file exists (missing {missing})"


def test_frames_are_0_05_s_of_simulated_time_apart(frames):
    spacing = np.diff([t for t, _ in frames[0][:-1]])
    assert len(spacing) > 0 and np.allclose(spacing, 0.05, rtol=0.02), \
        f"frames 0.05 s of simulated time apart (spacings {spacing.min():.4f}-{spacing.max():.4f} s)"


# `sinterbed run` killed alone mid-pack: its pack must not run on, and the rerun loses nothing.
RUN_DIR = os.path.join(WORK, "run_killed")


@pytest.fixture(scope="module")
def run_killed(recipe):
    """`sinterbed run` sent SIGTERM to its own pid, not its process group."""
    shutil.rmtree(RUN_DIR, ignore_errors=True)
    proc = subprocess.Popen([BIN, "run", recipe, "-o", RUN_DIR, "--threads", "1"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    run_ckpt = os.path.join(RUN_DIR, "bed", "checkpoint.h5")
    # A killed part long enough that the resumed part alone would not pass for the whole (the
    # check below allows 6 ms), and short enough that the pack is still running: the kill comes
    # once the pack's checkpoint has reached 0.3 s of the pour's 0.93 s of simulated time. A
    # wait in wall time did not do both on every host and load (the pack takes 3 s on a Zen 5
    # core, 10 s on a 2 GHz Zen 1 one, longer beside other tests).
    wait_for_simulated_time(proc, run_ckpt, 0.3)
    still_running = proc.poll() is None
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    time.sleep(0.5)
    left = packs_on(RUN_DIR)
    with h5py.File(run_ckpt, "r") as f:
        wall = float(f.attrs.get("wall_time", 0.0))
    return {"still_running": still_running, "rc": proc.returncode, "err": err, "left": left, "wall": wall}


@pytest.fixture(scope="module")
def run_continued(recipe, run_killed):
    """The same run command again."""
    return subprocess.run([BIN, "run", recipe, "-o", RUN_DIR, "--threads", "1"], capture_output=True, text=True,
                          timeout=600)


def test_sinterbed_run_is_still_packing_when_sigterm_is_sent_to_it_alone(run_killed):
    assert run_killed["still_running"], "sinterbed run is still packing when SIGTERM is sent to it alone"


def test_run_exits_143_and_says_how_to_continue(run_killed):
    rc, err = run_killed["rc"], run_killed["err"]
    assert (rc == 128 + signal.SIGTERM and "stopped by signal 15 during packing" in err
            and "run the same command again" in err), \
        f"run: exit status 143 and how to continue (got {rc}: {err.strip()[-200:]!r})"


def test_no_pack_runs_on_after_run_has_exited(run_killed):
    assert not run_killed["left"], f"no pack runs on after run has exited ({run_killed['left']})"


def test_the_same_run_command_continues(run_continued):
    r = run_continued
    assert r.returncode == 0 and "restarted from" in r.stdout, \
        f"the same run command continues (rc {r.returncode}): {r.stderr[-300:]!r}"


@pytest.fixture(scope="module")
def continued_bed(run_continued):
    assert run_continued.returncode == 0, \
        f"the same run command continues (rc {run_continued.returncode}): {run_continued.stderr[-300:]!r}"
    with h5py.File(os.path.join(RUN_DIR, "bed", "bed.h5"), "r") as f:
        wall = float(f["report"].attrs["wall_time"])
    return bed(os.path.join(RUN_DIR, "bed")), wall


def test_the_killed_and_continued_runs_bed_is_bit_identical_to_the_uninterrupted_pack(reference_bed, continued_bed):
    assert same_bed(reference_bed, continued_bed[0]), \
        "the bed of the killed-and-continued run is bit-identical to the uninterrupted pack"


def test_runs_pack_time_is_the_whole_packs_the_killed_part_included(run_killed, continued_bed):
    pack_seconds = json.load(open(os.path.join(RUN_DIR, "timings.json")))["pack_seconds"]
    wall_bed, killed_wall = continued_bed[1], run_killed["wall"]
    assert abs(pack_seconds - wall_bed) < 0.006 and pack_seconds > killed_wall > 0.05 * wall_bed, \
        (f"run's pack time is the whole pack's, the killed part included: {pack_seconds:.2f} s "
         f"(bed {wall_bed:.2f} s, killed part {killed_wall:.2f} s)")


# `sinterbed run` killed with SIGKILL (nothing it can catch): its pack is sent SIGTERM by the
# kernel, writes its checkpoint and ends, instead of running on beside the next attempt.
@pytest.fixture(scope="module")
def run_kill9(recipe):
    kill9_dir = os.path.join(WORK, "run_kill9")
    shutil.rmtree(kill9_dir, ignore_errors=True)
    proc = subprocess.Popen([BIN, "run", recipe, "-o", kill9_dir, "--threads", "1"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kill9_ckpt = os.path.join(kill9_dir, "bed", "checkpoint.h5")
    wait_for_simulated_time(proc, kill9_ckpt, 0.1)
    still_running = proc.poll() is None
    proc.kill()
    proc.wait(timeout=60)
    t_kill = time.time()
    while packs_on(kill9_dir) and time.time() - t_kill < 60:
        time.sleep(0.2)
    left = packs_on(kill9_dir)
    try:
        with h5py.File(kill9_ckpt, "r") as f:
            t_saved = float(f.attrs["time"])
    except (OSError, KeyError):
        t_saved = -1.0
    return {"still_running": still_running, "left": left, "t_saved": t_saved}


def test_sinterbed_run_is_still_packing_when_sigkill_is_sent_to_it(run_kill9):
    assert run_kill9["still_running"], "sinterbed run is still packing when SIGKILL is sent to it"


def test_no_pack_runs_on_after_run_was_killed_with_sigkill(run_kill9):
    assert not run_kill9["left"], f"no pack runs on after run was killed with SIGKILL ({run_kill9['left']})"


def test_the_orphaned_pack_wrote_its_checkpoint_on_the_way_out(run_kill9):
    assert run_kill9["t_saved"] >= 0.1, f"the orphaned pack wrote its checkpoint on the way out (t = {run_kill9['t_saved']:.3f} s)"


# The bed as VTK PolyData (binary, appended raw): one vertex per bead, with the radii and
# positions of bed.h5, decoded here from the bytes as VTK's file format defines them.
VTK_TYPES = {"Float64": "<f8", "Float32": "<f4", "Int64": "<i8", "UInt64": "<u8", "Int32": "<i4",
             "UInt32": "<u4", "UInt16": "<u2", "UInt8": "<u1"}


def read_vtp(path):
    """{array name (points: "Points"): array of shape (n, components)} and NumberOfPoints."""
    raw = open(path, "rb").read()
    at = raw.index(b'<AppendedData encoding="raw">')
    data_start = raw.index(b"_", at) + 1
    head = raw[:at].decode() + "</VTKFile>"
    root = ET.fromstring(head)
    assert root.get("header_type") == "UInt64" and root.get("byte_order") == "LittleEndian"
    piece = root.find("PolyData/Piece")
    out = {}
    for parent in ("PointData", "Points", "Verts"):
        for da in piece.find(parent).iter("DataArray"):
            off = data_start + int(da.get("offset"))
            nbytes = int(np.frombuffer(raw[off:off + 8], "<u8")[0])
            values = np.frombuffer(raw[off + 8:off + 8 + nbytes], VTK_TYPES[da.get("type")])
            out[da.get("Name") or parent] = values.reshape(-1, int(da.get("NumberOfComponents", "1")))
    return out, int(piece.get("NumberOfPoints"))


def test_bed_vtp_is_binary_vtk_polydata_with_one_vertex_per_bead_at_its_position_and_radius(reference_bed):
    try:
        arrays, n_points = read_vtp(os.path.join(REF_DIR, "bed.vtp"))
    except (ValueError, KeyError, AttributeError, OSError, AssertionError) as e:
        pytest.fail(f"bed.vtp reads as binary VTK XML PolyData: {e!r}")
    b0 = reference_bed
    try:
        ok = (n_points == len(b0["id"]) == len(arrays["Points"])
              and np.array_equal(arrays["Points"], b0["position"])
              and np.array_equal(arrays["radius"][:, 0], b0["radius"])
              and np.array_equal(arrays["diameter"][:, 0], 2 * b0["radius"])
              and np.array_equal(arrays["connectivity"][:, 0], np.arange(n_points)))
    except KeyError as e:
        pytest.fail(f"bed.vtp reads as binary VTK XML PolyData: {e!r}")
    assert ok, (f"bed.vtp is binary VTK XML PolyData with one vertex per bead, at its position with its radius and "
                f"diameter, bit for bit ({n_points} points, arrays {sorted(arrays)})")


# Ctrl-C (SIGINT) as SIGTERM: a checkpoint, exit status 130, the message saying how to resume.
def test_ctrl_c_checkpoints_exits_130_and_says_how_to_resume(recipe):
    int_dir = os.path.join(WORK, "ctrl_c")
    shutil.rmtree(int_dir, ignore_errors=True)
    proc = subprocess.Popen(pack_command(recipe, int_dir), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while proc.poll() is None and not os.path.exists(os.path.join(int_dir, "checkpoint.h5")) and time.time() - t0 < 300:
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGINT and "interrupted at t =" in err and "--resume" in err, \
        f"Ctrl-C: checkpoint, exit status 130 and how to resume (got {proc.returncode}: {err.strip()[-160:]!r})"


# A checkpoint from another recipe (another seed) is refused for resuming, and the pack stops
# without touching it: hours of packing are never replaced on a guess. --fresh then packs that
# recipe afresh (its bed equal to an uninterrupted pack of it) and keeps the old checkpoint aside.
@pytest.fixture(scope="module")
def other(resumed):
    """The seed-6 recipe, and --resume with it over the killed pack's checkpoint: the result and
    whether the checkpoint is left as it was."""
    path = make_recipe("pour_seed6.toml", 6)
    with open(CKPT, "rb") as f:
        ckpt_bytes = f.read()
    r = pack(path, CUT_DIR, "--resume")
    with open(CKPT, "rb") as f:
        kept = f.read() == ckpt_bytes
    return {"recipe": path, "r": r, "kept": kept, "size": len(ckpt_bytes)}


@pytest.fixture(scope="module")
def other_unflagged(other):
    return pack(other["recipe"], CUT_DIR)


@pytest.fixture(scope="module")
def other_fresh(other_unflagged, other):
    return pack(other["recipe"], CUT_DIR, "--fresh")


@pytest.fixture(scope="module")
def seed6(other, other_fresh):
    """An uninterrupted pack of seed 6, and whether the fresh pack's bed equals it."""
    assert other_fresh.returncode == 0, f"--fresh packs afresh (rc {other_fresh.returncode}): {other_fresh.stderr[-300:]!r}"
    r2 = pack(other["recipe"], os.path.join(WORK, "seed6"))
    assert r2.returncode == 0, f"an uninterrupted pack of seed 6 (rc {r2.returncode}): {r2.stderr[-300:]!r}"
    return same_bed(bed(os.path.join(WORK, "seed6")), bed(CUT_DIR))


def test_resume_with_another_recipes_checkpoint_stops_and_names_fresh(other):
    r = other["r"]
    assert (r.returncode != 0 and "different recipe" in r.stderr and "--fresh" in r.stderr
            and "restarted from" not in r.stdout), \
        f"--resume with another recipe's checkpoint stops and names --fresh (rc {r.returncode}): {r.stderr[-300:]!r}"


def test_the_refused_checkpoint_is_left_as_it_was(other):
    assert other["kept"], "the refused checkpoint is left as it was"


def test_a_pack_without_resume_or_fresh_over_a_checkpoint_stops_and_names_both(other_unflagged):
    r = other_unflagged
    assert r.returncode != 0 and "--resume" in r.stderr and "--fresh" in r.stderr, \
        (f"a pack without --resume or --fresh over a checkpoint stops and names both (rc {r.returncode}): "
         f"{r.stderr[-300:]!r}")


def test_fresh_packs_afresh_and_keeps_the_old_checkpoint_aside(other_fresh):
    r = other_fresh
    assert r.returncode == 0 and os.path.exists(CKPT + ".discarded"), \
        (f"--fresh packs afresh and keeps the old checkpoint as checkpoint.h5.discarded (rc {r.returncode}): "
         f"{r.stderr[-300:]!r}")


def test_that_fresh_pack_equals_an_uninterrupted_pack_of_seed_6(seed6):
    assert seed6, "that fresh pack equals an uninterrupted pack of seed 6"


# A damaged checkpoint (one flipped byte in its data) is refused for resuming, naming the
# damage and --fresh; before, --resume quietly restarted the pack from zero.
def test_resume_over_a_damaged_checkpoint_stops_before_any_packing(other, other_fresh):
    with open(CKPT, "r+b") as f:
        f.seek(other["size"] // 2)
        b = f.read(1)
        f.seek(-1, os.SEEK_CUR)
        f.write(bytes([b[0] ^ 0xFF]))
    r = pack(other["recipe"], CUT_DIR, "--resume")
    assert (r.returncode != 0 and "cannot resume" in r.stderr and "--fresh" in r.stderr
            and "restarted from" not in r.stdout and "particles" not in r.stdout), \
        f"--resume over a damaged checkpoint stops before any packing (rc {r.returncode}): {r.stderr[-300:]!r}"


# Two packs into one folder: the second is refused at once, naming the first's pid.
def test_a_second_pack_into_a_busy_folder_is_refused_at_once_naming_the_firsts_pid(recipe):
    lock_dir = os.path.join(WORK, "locked")
    shutil.rmtree(lock_dir, ignore_errors=True)
    first = subprocess.Popen(pack_command(recipe, lock_dir), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(1.0)
        t_second = time.time()
        r = pack(recipe, lock_dir, "--resume")
        t_second = time.time() - t_second
    finally:
        first.send_signal(signal.SIGTERM)
        first.wait(timeout=120)
    assert (r.returncode != 0 and "in use by another sinterbed process" in r.stderr and str(first.pid) in r.stderr
            and t_second < 30), \
        (f"a second pack into a busy folder is refused at once, naming pid {first.pid} (rc {r.returncode}, "
         f"{t_second:.1f} s): {r.stderr[-200:]!r}")
