"""A write that fails (a full disk, a file-size limit) ends `sinterbed` with a clear error and
loses nothing that was already on the disk:
* a pack whose checkpoint cannot be written (RLIMIT_FSIZE below its size, SIGXFSZ ignored, so
  write(2) fails with EFBIG) exits 1, not by a signal, with a message naming the file and the
  system's reason; the bed.h5 and checkpoint.h5 of an earlier pack in the same folder stay
  byte for byte, and no .tmp file is left;
* `sinterbed analyse --update` under the same limit leaves the bed as it was;
* on a tmpfs with room for the final checkpoint but not for the bed (when this machine lets
  the test mount one), the pack exits 1 naming bed.h5 and "No space left on device", leaves
  the checkpoint and no partial bed, and once there is room `--resume` writes the bed, equal
  to that of a pack that never failed; a bed.h5 already in the folder stays byte for byte.

Environment: SINTERBED (the program), WORKDIR (a scratch folder), SINTERBED_SOURCE (the tree)."""
import glob
import hashlib
import os
import resource
import shutil
import signal
import subprocess
import sys

import h5py
import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tiny_pack import pack_command, tiny_recipe_text  # noqa: E402

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]
SRC = os.environ["SINTERBED_SOURCE"]
RECIPE = os.path.join(WORK, "tiny.toml")
FIRST = os.path.join(WORK, "first")
PAGE = 4096


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run(cmd, fsize=None):
    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300, preexec_fn=limit if fsize else None)
    return p.returncode, p.stdout + p.stderr


def described(rc, out):
    return f"rc {rc}: {out.strip()[-300:]}"


def pages(n):
    return (n + PAGE - 1) // PAGE


def positions(out_dir):
    with h5py.File(os.path.join(out_dir, "bed.h5"), "r") as f:
        return f["particles/position"][()]


@pytest.fixture(scope="module")
def first():
    """The tiny pack in FIRST: exit status, output, and the sizes of its bed.h5 and checkpoint.h5."""
    os.makedirs(WORK, exist_ok=True)
    with open(RECIPE, "w") as f:
        f.write(tiny_recipe_text(os.path.join(SRC, "benchmarks", "dem", "make_pour_recipe.py")))
    shutil.rmtree(FIRST, ignore_errors=True)
    rc, out = run(pack_command(BIN, RECIPE, FIRST))
    sizes = {n: os.path.getsize(os.path.join(FIRST, n)) if rc == 0 else 0 for n in ("bed.h5", "checkpoint.h5")}
    print(f"bed.h5 {sizes['bed.h5']} B, checkpoint.h5 {sizes['checkpoint.h5']} B")
    return {"rc": rc, "out": out, "bed": sizes["bed.h5"], "ckpt": sizes["checkpoint.h5"]}


@pytest.fixture(scope="module")
def packed(first):
    assert first["rc"] == 0, f"the tiny pack runs ({described(first['rc'], first['out'])})"
    return first


@pytest.fixture(scope="module")
def limited(packed):
    """--resume of a copy of the first pack under a file-size limit below every output: the final
    checkpoint, written again, is the first to fail."""
    folder = os.path.join(WORK, "limited")
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(FIRST, folder)
    before = {n: digest(os.path.join(folder, n)) for n in ("bed.h5", "checkpoint.h5")}
    lim = min(packed["bed"], packed["ckpt"]) // 2
    rc, out = run(pack_command(BIN, RECIPE, folder, "--resume"), fsize=lim)
    return {"dir": folder, "before": before, "limit": lim, "rc": rc, "out": out}


@pytest.fixture(scope="module")
def update_limited(packed):
    """analyse --update of a copy of the first bed under a limit of half its size."""
    upd = os.path.join(WORK, "update.h5")
    shutil.copyfile(os.path.join(FIRST, "bed.h5"), upd)
    d0 = digest(upd)
    rc, out = run([BIN, "analyse", upd, "--update"], fsize=packed["bed"] // 2)
    return {"path": upd, "before": d0, "limit": packed["bed"] // 2, "rc": rc, "out": out}


@pytest.fixture(scope="module")
def full_disk(packed):
    """Packs on a tmpfs with room for the final checkpoint, not for the bed after it: (a) into an
    empty folder, then --resume once there is room; (b) over an earlier bed.h5."""
    mnt = os.path.join(WORK, "tmpfs")
    os.makedirs(mnt, exist_ok=True)
    ckpt_size, bed_size = packed["ckpt"], packed["bed"]

    def fill_leaving(room):
        """Fill the tmpfs with a file until `room` bytes are free."""
        st = os.statvfs(mnt)
        with open(os.path.join(mnt, "filler"), "wb") as f:
            f.write(b"\0" * (st.f_bavail * st.f_frsize - room))
        st = os.statvfs(mnt)
        print(f"tmpfs free: {st.f_bavail * st.f_frsize} B for a {ckpt_size} B checkpoint and a {bed_size} B bed")

    size_kib = 4 * (pages(ckpt_size) + 4 * pages(bed_size) + 16)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size_kib}k", "tmpfs", mnt],
                      capture_output=True).returncode != 0:
        pytest.skip("the full-disk case: this machine does not let the test mount a tmpfs "
                    "(the file-size limit fails the same writes)")
    try:
        room = pages(ckpt_size) * PAGE + PAGE  # the checkpoint and one page more
        res = {}
        out_dir = os.path.join(mnt, "fresh")
        os.makedirs(out_dir)
        fill_leaving(room)
        rc, out = run(pack_command(BIN, RECIPE, out_dir))
        res["fresh"] = {"dir": out_dir, "rc": rc, "out": out, "files": os.listdir(out_dir),
                        "ckpt": os.path.exists(os.path.join(out_dir, "checkpoint.h5")),
                        "bed": os.path.exists(os.path.join(out_dir, "bed.h5")),
                        "tmp": glob.glob(os.path.join(out_dir, "*.tmp"))}
        os.remove(os.path.join(mnt, "filler"))
        rc, out = run(pack_command(BIN, RECIPE, out_dir, "--resume"))
        res["resumed"] = {"rc": rc, "out": out,
                          "same": rc == 0 and "restarted from" in out and np.array_equal(positions(out_dir),
                                                                                        positions(FIRST))}
        out_dir = os.path.join(mnt, "again")
        os.makedirs(out_dir)
        shutil.copyfile(os.path.join(FIRST, "bed.h5"), os.path.join(out_dir, "bed.h5"))
        d_bed = digest(os.path.join(out_dir, "bed.h5"))
        fill_leaving(room)
        rc, out = run(pack_command(BIN, RECIPE, out_dir))
        res["again"] = {"rc": rc, "out": out, "files": os.listdir(out_dir),
                        "kept": digest(os.path.join(out_dir, "bed.h5")) == d_bed,
                        "tmp": glob.glob(os.path.join(out_dir, "*.tmp"))}
        return res
    finally:
        subprocess.run(["umount", mnt])


def test_the_tiny_pack_runs(first):
    assert first["rc"] == 0, f"the tiny pack runs ({described(first['rc'], first['out'])})"


def test_a_pack_under_a_file_size_limit_exits_1_not_by_a_signal(limited):
    assert limited["rc"] == 1, \
        f"a pack under a {limited['limit']} B file-size limit exits 1, not by a signal ({described(limited['rc'], limited['out'])})"


def test_its_message_names_the_checkpoint_and_the_reason_efbig(limited):
    out = limited["out"]
    assert os.path.join(limited["dir"], "checkpoint.h5") in out and "File too large" in out and "errno 27" in out, \
        f"its message names checkpoint.h5 and the reason, EFBIG ({out.strip()[-300:]})"


def test_the_earlier_packs_files_are_unchanged_byte_for_byte(limited):
    assert all(digest(os.path.join(limited["dir"], n)) == d for n, d in limited["before"].items()), \
        "the earlier pack's bed.h5 and checkpoint.h5 are unchanged, byte for byte"


def test_no_tmp_file_is_left_by_the_limited_pack(limited):
    assert not glob.glob(os.path.join(limited["dir"], "*.tmp")), f"no .tmp file is left: {os.listdir(limited['dir'])}"


def test_analyse_update_under_the_limit_fails_naming_the_bed_and_the_reason(update_limited):
    u = update_limited
    assert u["rc"] == 1 and u["path"] in u["out"] and "File too large" in u["out"], \
        (f"analyse --update under a {u['limit']} B limit fails naming the bed and the reason "
         f"({described(u['rc'], u['out'])})")


def test_analyse_update_under_the_limit_leaves_the_bed_and_no_tmp(update_limited):
    u = update_limited
    assert digest(u["path"]) == u["before"] and not os.path.exists(u["path"] + ".tmp"), \
        "the bed is unchanged and no .tmp is left"


def test_a_pack_on_a_full_disk_exits_1_not_by_a_signal(full_disk):
    r = full_disk["fresh"]
    assert r["rc"] == 1, f"a pack on a full disk exits 1, not by a signal ({described(r['rc'], r['out'])})"


def test_its_message_names_the_bed_and_no_space_left_on_device(full_disk):
    r = full_disk["fresh"]
    assert os.path.join(r["dir"], "bed.h5") in r["out"] and "No space left on device" in r["out"], \
        f"its message names bed.h5 and 'No space left on device' ({r['out'].strip()[-300:]})"


def test_the_final_checkpoint_is_kept_without_a_partial_bed_or_tmp(full_disk):
    r = full_disk["fresh"]
    assert r["ckpt"] and not r["bed"] and not r["tmp"], \
        f"the final checkpoint is there, no partial bed.h5 and no .tmp file: {r['files']}"


def test_with_room_again_resume_writes_the_bed_equal_to_the_first_packs(full_disk):
    r = full_disk["resumed"]
    assert r["same"], \
        (f"with room again, --resume writes the bed from that checkpoint, equal to the first pack's "
         f"({described(r['rc'], r['out'])})")


def test_a_pack_on_a_full_disk_over_an_earlier_bed_exits_1(full_disk):
    r = full_disk["again"]
    assert r["rc"] == 1 and "No space left on device" in r["out"], \
        f"a pack on a full disk over an earlier bed exits 1 ({described(r['rc'], r['out'])})"


def test_the_earlier_bed_is_unchanged_and_no_tmp_is_left(full_disk):
    r = full_disk["again"]
    assert r["kept"] and not r["tmp"], f"the earlier bed.h5 is unchanged and no .tmp file is left: {r['files']}"
