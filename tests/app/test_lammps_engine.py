"""The LAMMPS pack engine. The same bead pour (600 x 3 mm glass beads, Hertz and Mindlin, no
rolling or adhesion: laws both engines have) packed by this engine and by LAMMPS on 1 and 2 MPI
ranks gives the same bed: every bead, and the porosity within 0.015 (a 600-bead pour's seed
scatter is about 0.005). The deck that `pack` writes reruns by hand with `lmp -in in.pack` to the
same bed, bit for bit on one rank; `--resume` reads a finished LAMMPS pack back without rerunning
it, and continues one stopped by SIGTERM from its last checkpoint. A run recipe whose laws LAMMPS
lacks is refused before any packing, naming the law and what the engine allows.

Environment: SINTERBED (the program), WORKDIR (a scratch folder)."""
import filecmp
import os
import re
import shutil
import signal
import subprocess
import time

import h5py
import numpy as np
import pytest

BIN = os.environ["SINTERBED"]
WORK = os.environ["WORKDIR"]

RECIPE = """seed = 3
[[materials]]
name = "glass"
density = 2500.0
youngs_modulus = 5.0e6
poisson_ratio = 0.25
[[materials]]
name = "steel"
density = 7850.0
youngs_modulus = 2.0e11
poisson_ratio = 0.3
[[interactions]]
materials = ["glass", "glass"]
pairs = "particle-particle"
normal = "hertz"
tangential = "history"
restitution = 0.5
friction = 0.4
[[interactions]]
materials = ["glass", "steel"]
pairs = "particle-wall"
normal = "hertz"
tangential = "history"
restitution = 0.5
friction = 0.4
[pot]
diameter = 0.03
height = 0.08
wall_material = "steel"
grid_material = "steel"
[particles]
material = "glass"
diameter = 0.003
[pour]
mass_rate = 0.05
target_count = 600
zone_bottom = 0.05
[settle]
min_time = 0.05
max_time = 1.0
kinetic_energy_per_particle = 1e-9
max_speed = 0.01
[output]
vtp = false
"""
ENGINES = {"lammps1": '[engine]\nkind = "lammps"\n', "lammps2": '[engine]\nkind = "lammps"\nranks = 2\n'}


def pack(name, engine_table, extra=()):
    path = os.path.join(WORK, name + ".toml")
    with open(path, "w") as f:
        f.write(RECIPE + engine_table)
    out = os.path.join(WORK, name)
    res = subprocess.run([BIN, "pack", path, "-o", out, "-q", *extra], capture_output=True, text=True)
    return res, out


def porosity(text):
    m = re.search(r"porosity \(whole bed\)\s+([0-9.]+)", text)
    return float(m.group(1)) if m else float("nan")


@pytest.fixture(scope="module")
def own():
    """This engine's pack of the bead pour."""
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    return pack("own", "")[0]


@pytest.fixture(scope="module")
def lammps_packs(own):
    """{name: (result, folder, porosity, radii, positions)} of the LAMMPS packs on 1 and 2 ranks."""
    packs = {}
    for name, table in ENGINES.items():
        res, out = pack(name, table)
        radius = position = None
        if res.returncode == 0:
            with h5py.File(os.path.join(out, "bed.h5"), "r") as h:
                radius, position = h["particles/radius"][:], h["particles/position"][:]
        packs[name] = (res, out, porosity(res.stdout), radius, position)
    return packs


def packed(packs, name):
    res = packs[name][0]
    assert res.returncode == 0, f"{name}: LAMMPS packs the bead pour ({(res.stdout + res.stderr).strip()[-600:]})"
    return packs[name]


def test_this_engine_packs_the_bead_pour(own):
    assert own.returncode == 0, f"this engine packs the bead pour ({own.stderr.strip()[-300:]})"


@pytest.mark.parametrize("name", list(ENGINES))
def test_lammps_packs_the_bead_pour(lammps_packs, name):
    packed(lammps_packs, name)


@pytest.mark.parametrize("name", list(ENGINES))
def test_the_lammps_porosity_is_this_engines_within_0_015(own, lammps_packs, name):
    p, p_own = packed(lammps_packs, name)[2], porosity(own.stdout)
    assert abs(p - p_own) <= 0.015, f"{name}: porosity {p:.4f} within 0.015 of this engine's {p_own:.4f}"


@pytest.mark.parametrize("name", list(ENGINES))
def test_the_lammps_bed_holds_the_600_beads_of_3_mm(lammps_packs, name):
    r = packed(lammps_packs, name)[3]
    assert len(r) == 600 and np.allclose(r, 0.0015), f"{name}: bed.h5 holds the 600 beads of 3 mm ({len(r)})"


@pytest.mark.parametrize("name", list(ENGINES))
def test_every_lammps_bead_is_inside_the_pot_none_deeper_in_a_wall_than_0_3_radii(lammps_packs, name):
    _, _, _, r, x = packed(lammps_packs, name)
    inside = np.hypot(x[:, 0], x[:, 1]) + r <= 0.015 + 0.3 * 0.0015
    assert bool(inside.all()) and (x[:, 2] - r > -0.3 * 0.0015).all(), \
        (f"{name}: every bead inside the pot, none deeper in a wall than 0.3 radii "
         f"({int((~inside).sum())} outside, lowest bead bottom {1e3 * (x[:, 2] - r).min():.3f} mm)")


@pytest.mark.parametrize("name", list(ENGINES))
def test_the_lammps_deck_is_kept_beside_the_bed(lammps_packs, name):
    out = packed(lammps_packs, name)[1]
    assert os.path.exists(os.path.join(out, "lammps", "in.pack")), f"{name}: the deck is kept beside the bed"


@pytest.fixture(scope="module")
def by_hand(lammps_packs):
    """The one-rank deck rerun by hand, unchanged: its result and whether bed.dump came out the same."""
    src = os.path.join(packed(lammps_packs, "lammps1")[1], "lammps")
    again = os.path.join(WORK, "by_hand")
    shutil.copytree(src, again, ignore=shutil.ignore_patterns("bed.dump", "*.restart", "log.lammps", "lmp.out"))
    res = subprocess.run(["lmp", "-in", "in.pack", "-log", "none", "-screen", "none"], cwd=again)
    return res.returncode, res.returncode == 0 and filecmp.cmp(os.path.join(src, "bed.dump"),
                                                               os.path.join(again, "bed.dump"), shallow=False)


@pytest.fixture(scope="module")
def finished_resumed(by_hand):
    return pack("lammps1", ENGINES["lammps1"], ("--resume",))[0]


@pytest.fixture(scope="module")
def second_pack(finished_resumed):
    return pack("lammps1", ENGINES["lammps1"])[0]


def test_lmp_by_hand_gives_the_same_bed_dump_bit_for_bit(by_hand):
    assert by_hand[1], f"lmp -in in.pack by hand gives the same bed.dump, bit for bit (lmp rc {by_hand[0]})"


def test_resume_reads_a_finished_lammps_pack_back_without_running_it_again(finished_resumed):
    res = finished_resumed
    assert res.returncode == 0 and "reading back the finished LAMMPS pack" in res.stdout, \
        f"--resume reads a finished LAMMPS pack back without running it again (rc {res.returncode}): {res.stdout[-300:]}"


def test_a_second_pack_into_the_same_folder_asks_for_resume_or_fresh(second_pack):
    res = second_pack
    assert res.returncode != 0 and "--resume" in res.stderr and "--fresh" in res.stderr, \
        f"a second pack into the same folder asks for --resume or --fresh ({res.stderr.strip()[-200:]})"


@pytest.fixture(scope="module")
def deck2(lammps_packs):
    """--deck-only on 2 ranks, then the deck run by hand with mpirun: whether its bed.dump is that
    of `pack` on 2 ranks (kept as lammps2_first before the folder is written again)."""
    first = os.path.join(WORK, "lammps2_first")
    shutil.copytree(packed(lammps_packs, "lammps2")[1], first)
    _, out = pack("lammps2", ENGINES["lammps2"], ("--fresh", "--deck-only"))
    shutil.rmtree(os.path.join(WORK, "deck2"), ignore_errors=True)
    shutil.move(out, os.path.join(WORK, "deck2"))
    lam = os.path.join(WORK, "deck2", "lammps")
    mpi = ["mpirun", "-np", "2", "--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    run = subprocess.run(mpi + ["lmp", "-in", "in.pack", "-log", "log.lammps", "-screen", "none"], cwd=lam)
    return run.returncode, run.returncode == 0 and filecmp.cmp(os.path.join(lam, "bed.dump"),
                                                               os.path.join(first, "lammps", "bed.dump"), shallow=False)


def test_deck_only_then_mpirun_by_hand_gives_the_bed_dump_of_pack_on_2_ranks(deck2):
    assert deck2[1], \
        f"--deck-only, then mpirun -np 2 lmp -in in.pack by hand: the same bed.dump as pack on 2 ranks (rc {deck2[0]})"


def test_resume_reads_the_hand_run_deck_back_to_the_same_porosity(lammps_packs, deck2):
    res = subprocess.run([BIN, "pack", os.path.join(WORK, "lammps2.toml"), "-o", os.path.join(WORK, "deck2"),
                          "--resume", "-q"], capture_output=True, text=True)
    p, p_pack = porosity(res.stdout), lammps_packs["lammps2"][2]
    assert res.returncode == 0 and abs(p - p_pack) < 1e-12, \
        (f"--resume reads the hand-run deck back to the same porosity ({p} vs {p_pack}): "
         f"{(res.stdout + res.stderr)[-400:]}")


# A LAMMPS pack stopped by SIGTERM resumes from its last checkpoint (a restart file every
# 0.05 s) and ends with every bead, at the porosity of the pack that was not stopped.
CHECKPOINTED = (RECIPE.replace("target_count = 600", "target_count = 1200").replace("height = 0.08", "height = 0.12")
                .replace("zone_bottom = 0.05", "zone_bottom = 0.09")
                .replace("[output]\n", "[output]\ncheckpoint_interval = 0.05\n") + ENGINES["lammps1"])


@pytest.fixture(scope="module")
def checkpointed(own):
    path = os.path.join(WORK, "checkpointed.toml")
    with open(path, "w") as f:
        f.write(CHECKPOINTED)
    return path


@pytest.fixture(scope="module")
def whole(checkpointed):
    return subprocess.run([BIN, "pack", checkpointed, "-o", os.path.join(WORK, "ck_whole"), "-q"],
                          capture_output=True, text=True)


@pytest.fixture(scope="module")
def stopped(checkpointed, whole):
    """The same pack sent SIGTERM once its first checkpoint is written: its exit status and stderr."""
    stopped_dir = os.path.join(WORK, "ck_stopped")
    proc = subprocess.Popen([BIN, "pack", checkpointed, "-o", stopped_dir, "-q"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    marker = os.path.join(stopped_dir, "lammps", "checkpoint.txt")
    deadline = time.time() + 120
    while time.time() < deadline and not os.path.exists(marker) and proc.poll() is None:
        time.sleep(0.2)
    time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    return proc.returncode, err


@pytest.fixture(scope="module")
def resumed(checkpointed, stopped):
    return subprocess.run([BIN, "pack", checkpointed, "-o", os.path.join(WORK, "ck_stopped"), "--resume", "-q"],
                          capture_output=True, text=True)


def test_the_checkpointed_lammps_pack_runs_whole(whole):
    assert whole.returncode == 0, f"the checkpointed LAMMPS pack runs whole ({(whole.stdout + whole.stderr)[-400:]})"


def test_sigterm_stops_the_lammps_pack_naming_resume(stopped):
    rc, err = stopped
    assert rc != 0 and "--resume continues from it" in err, \
        f"SIGTERM stops the LAMMPS pack, naming --resume (rc {rc}: {err[-300:]})"


def test_resume_continues_from_the_checkpoint_to_all_1200_beads(resumed):
    res = resumed
    m = re.search(r"particles\s+(\d+)", res.stdout)
    assert res.returncode == 0 and "resuming the LAMMPS pack" in res.stdout and m and int(m.group(1)) == 1200, \
        (f"--resume continues from the checkpoint to all 1200 beads ({m.group(1) if m else 'no count'}): "
         f"{(res.stdout + res.stderr)[-600:]}")


def test_the_resumed_beds_porosity_is_the_whole_packs_within_0_015(whole, resumed):
    assert whole.returncode == 0 and resumed.returncode == 0, \
        f"both checkpointed packs finished (whole rc {whole.returncode}, resumed rc {resumed.returncode})"
    p, p_whole = porosity(resumed.stdout), porosity(whole.stdout)
    assert abs(p - p_whole) <= 0.015, f"the resumed bed's porosity {p:.4f} within 0.015 of the whole pack's {p_whole:.4f}"


# A run recipe with laws LAMMPS lacks is refused before any packing.
@pytest.fixture(scope="module")
def refused(own):
    run_recipe = os.path.join(WORK, "run_lammps.toml")
    with open(run_recipe, "w") as f:
        f.write('[granulation]\nblend = "base_case"\nmaterial = "base_case_sinter"\n[pot]\ndiameter_mm = 50.0\n'
                'bed_height_mm = 60.0\n[dem]\nengine = "lammps"\n')
    out = os.path.join(WORK, "run_refused")
    return subprocess.run([BIN, "run", run_recipe, "-o", out], capture_output=True, text=True), out


def test_a_run_recipe_with_this_engines_own_laws_is_refused_naming_each_one(refused):
    res, msg = refused[0], refused[0].stderr
    assert (res.returncode != 0 and 'normal = "linear-size"' in msg and 'dem.normal_law = "hertz"' in msg
            and 'rolling = "constant-torque"' in msg and 'adhesion = "force-fraction"' in msg
            and "embedding.enabled = true" in msg), \
        f"a run recipe with this engine's own laws is refused, naming each one and the run recipe's keys " \
        f"(rc {res.returncode}): {msg.strip()[-800:]}"


def test_and_nothing_is_packed(refused):
    assert not os.path.exists(os.path.join(refused[1], "bed", "lammps")), "and nothing is packed"
