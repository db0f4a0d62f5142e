"""The three-engine sinter pour's report (sinter_peer_decks.py report): the engines' logs
and porosity files read, the figures and ratios printed, figures.json and the side views."""
import argparse
import json
import os
import re

def cpu_seconds(path):
    try:
        return sum(float(v) for v in open(path).read().split()[-2:])
    except (OSError, ValueError):
        return float("nan")


def peer_figures(folder, engine, total_steps_expected):
    log = open(os.path.join(folder, "log.lammps")).read()
    loop = sum(float(x) for x in re.findall(r"Loop time of ([0-9.eE+-]+) on", log))
    m = re.search(r"RESULT N_inserted=(\d+) total_steps=(\d+)", log)
    N, steps = int(m.group(1)), int(m.group(2))
    events = []  # (step of insertion, particles inserted)
    if engine == "lammps":
        prev = 0
        for s, n in re.findall(r"^BATCH step (\d+) atoms (\d+)", log, re.M):
            events.append((int(s) + 1, int(n) - prev))  # read in before the run from step s + 1
            prev = int(n)
    else:
        for n, s in re.findall(r"inserted (\d+) particle templates \(mass [^)]*\) at step (\d+)", log):
            events.append((int(s), int(n)))
    # each particle counts from the step it is inserted in to the last step
    psteps = sum(n * (steps - s + 1) for s, n in events)
    inserted = sum(n for _, n in events)
    return dict(particles=N, inserted_by_log=inserted, batches=len(events), steps=steps,
                wall_s=loop, particle_steps=psteps, rate=psteps / loop if loop > 0 else float("nan"),
                cpu_s=cpu_seconds(os.path.join(folder, "cpu.txt")),
                steps_expected=total_steps_expected)


def ours_figures(txt_path, cpu_path):
    txt = open(txt_path).read()
    rate = float(re.search(r"particle-steps/s\s+([0-9.eE+-]+)", txt).group(1))
    wall = float(re.search(r"wall time\s+([0-9.]+) s", txt).group(1))
    steps = int(re.search(r"in (\d+) steps", txt).group(1))
    N = int(re.search(r"^particles\s+(\d+)", txt, re.M).group(1))
    return dict(particles=N, steps=steps, wall_s=wall, particle_steps=rate * wall, rate=rate,
                cpu_s=cpu_seconds(cpu_path))


def side_views(out, beds, D, png):
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    fig, axes = plt.subplots(1, len(beds), figsize=(3.2 * len(beds), 6.5), sharey=True)
    zmax = 0
    for ax, (name, path) in zip(np.atleast_1d(axes), beds):
        lines = open(path).read().splitlines()
        if lines and lines[0].startswith("ITEM:"):  # dump: last snapshot, columns id x y z radius
            k = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
            x = np.array([[float(v) for v in l.split()[1:5]] for l in lines[k + 1:] if l.strip()])
        else:
            x = np.loadtxt(path, ndmin=2)
        # a slab 5 mm either side of the y = 0 plane; the cut circle at y = 0 is drawn
        sel = np.abs(x[:, 1]) < x[:, 3]
        xs, ys, zs, rs = x[sel].T
        rc = np.sqrt(np.maximum(rs ** 2 - ys ** 2, 0))
        pc = PatchCollection([Circle((a * 1e3, b * 1e3), c * 1e3) for a, b, c in zip(xs, zs, rc)],
                             array=2e3 * rs, cmap="viridis", linewidths=0)
        ax.add_collection(pc)
        ax.axvline(-D / 2 * 1e3, color="k", lw=1)
        ax.axvline(D / 2 * 1e3, color="k", lw=1)
        ax.set_xlim(-D / 2 * 1e3 - 2, D / 2 * 1e3 + 2)
        zmax = max(zmax, (x[:, 2] + x[:, 3]).max())
        ax.set_aspect("equal")
        ax.set_title(f"{name}\nN = {len(x)}", fontsize=9)
        ax.set_xlabel("x [mm] (section y = 0)")
    np.atleast_1d(axes)[0].set_ylabel("z [mm]")
    for ax in np.atleast_1d(axes):
        ax.set_ylim(-2, zmax * 1e3 + 5)
    fig.colorbar(pc, ax=axes, label="diameter [mm]", shrink=0.6)
    fig.savefig(png, dpi=110)


def cmd_report(argv):
    ap = argparse.ArgumentParser(prog="sinter_peer_decks.py report")
    ap.add_argument("out")
    ap.add_argument("--threads", nargs="+", default=["1", "2"])
    a = ap.parse_args(argv)
    out = a.out
    p = json.load(open(os.path.join(out, "protocol.json")))
    rows = {}
    for t in a.threads:
        rows[f"sinterbed_t{t}"] = ours_figures(os.path.join(out, f"sinterbed_t{t}.txt"),
                                               os.path.join(out, f"sinterbed_t{t}.cpu"))
        rows[f"sinterbed_t{t}"]["porosity"] = json.load(open(os.path.join(out, f"sinterbed_t{t}", "porosity.json")))
    for eng in ("lammps", "liggghts"):
        if os.path.exists(os.path.join(out, eng, "log.lammps")):
            rows[eng] = peer_figures(os.path.join(out, eng), eng, p["steps_total"])
            rows[eng]["porosity"] = json.load(open(os.path.join(out, eng, "porosity.json")))
    print(f"\n## sinter pour: D = {p['D'] * 1e3:g} mm, bed target {p['H_bed'] * 1e3:g} mm, N = {p['N']}, "
          f"{len(p['sizes'])} sizes {p['d_min'] * 1e3:.3f}-{p['d_max'] * 1e3:.2f} mm, dt = {p['dt']:.5g} s, "
          f"{p['steps_total']} steps planned ({p['batches']} batches of {p['per_batch']} every {p['steps_per_batch']} steps, "
          f"then {p['steps_settle']})")
    hdr = (f"{'engine':<16}{'N':>7}{'steps':>8}{'wall s':>9}{'p-steps':>11}{'p-steps/s':>11}{'CPU s':>8}"
           f"{'p-st/CPUs':>11}{'eps all':>9}{'eps core':>9}{'top mm':>8}{'coord':>7}{'ov max/d':>9}")
    print(hdr)
    for name, r in rows.items():
        po = r["porosity"]
        r["rate_per_cpu_s"] = r["particle_steps"] / r["cpu_s"] if r["cpu_s"] > 0 else float("nan")
        print(f"{name:<16}{r['particles']:>7}{r['steps']:>8}{r['wall_s']:>9.1f}{r['particle_steps']:>11.4g}"
              f"{r['rate']:>11.4g}{r['cpu_s']:>8.1f}{r['rate_per_cpu_s']:>11.4g}{po['porosity_overall']:>9.4f}"
              f"{po['porosity_core']:>9.4f}{po['z_bed_top'] * 1e3:>8.1f}{po['pair_contacts']['mean_coordination']:>7.2f}"
              f"{po['pair_contacts']['max_overlap_over_d']:>9.4f}")
    ratios = speed_ratios(rows, a.threads)
    peers = [e for e in ("lammps", "liggghts") if e in rows]
    checks = bed_checks(rows, p)
    beds = [(n, os.path.join(out, n, "xyzr.txt")) for n in rows if n.startswith("sinterbed")][:1]
    beds += [(e, os.path.join(out, e, "final.dump")) for e in peers]
    try:
        side_views(out, beds, p["D"], os.path.join(out, "side_views.png"))
        print(f"side views: {os.path.join(out, 'side_views.png')}")
    except Exception as exc:  # the figures stand without the picture
        print(f"side views not drawn: {exc}")
    fig = {"protocol": p, "machine": open("/proc/cpuinfo").read().count("processor"),
           "engines": {n: {k: v for k, v in r.items() if k != "porosity"} |
                       {"porosity_overall": r["porosity"]["porosity_overall"],
                        "porosity_core": r["porosity"]["porosity_core"],
                        "z_bed_top": r["porosity"]["z_bed_top"],
                        "mean_coordination": r["porosity"]["pair_contacts"]["mean_coordination"],
                        "mean_overlap_over_d": r["porosity"]["pair_contacts"]["mean_overlap_over_d"],
                        "max_overlap_over_d": r["porosity"]["pair_contacts"]["max_overlap_over_d"]}
                       for n, r in rows.items()},
           "ratios": ratios,
           "checks": {n: {"count": a_, "porosity": b_, "bed_top": c_, "steps": d_} for n, a_, b_, c_, d_ in checks}}
    with open(os.path.join(out, "figures.json"), "w") as f:
        json.dump(fig, f, indent=1)
    print(f"figures: {os.path.join(out, 'figures.json')}")


def speed_ratios(rows, threads):
    """Our speed against the faster peer on one core, and our threads against our one thread (printed)."""
    ratios = {}
    t1 = f"sinterbed_t{threads[0]}"
    peers = [e for e in ("lammps", "liggghts") if e in rows]
    if peers:
        fast = max(peers, key=lambda e: rows[e]["rate"])
        ratios["faster_peer"] = fast
        ratios["ours_1thread_over_faster_peer"] = rows[t1]["rate"] / rows[fast]["rate"]
        fastc = max(peers, key=lambda e: rows[e]["rate_per_cpu_s"])
        ratios["ours_1thread_over_faster_peer_per_cpu_s"] = rows[t1]["rate_per_cpu_s"] / rows[fastc]["rate_per_cpu_s"]
        for e in peers:
            ratios[f"ours_1thread_over_{e}"] = rows[t1]["rate"] / rows[e]["rate"]
        print(f"ratio sinterbed(1 thread) / {fast} (faster peer, 1 core) = {ratios['ours_1thread_over_faster_peer']:.2f}"
              f"   (per CPU second, against {fastc}: {ratios['ours_1thread_over_faster_peer_per_cpu_s']:.2f})")
        for e in peers:
            print(f"ratio sinterbed(1 thread) / {e} = {ratios[f'ours_1thread_over_{e}']:.2f}")
    if len(threads) > 1:
        tn = f"sinterbed_t{threads[-1]}"
        ratios[f"ours_{threads[-1]}threads_over_ours_1thread"] = rows[tn]["rate"] / rows[t1]["rate"]
        print(f"ratio sinterbed({threads[-1]} threads) / sinterbed(1 thread) = "
              f"{ratios[f'ours_{threads[-1]}threads_over_ours_1thread']:.2f}")
    return ratios


def bed_checks(rows, p):
    """Each engine's bed against the protocol: particle count, porosity band, bed top, steps (printed)."""
    checks = []
    for name, r in rows.items():
        po = r["porosity"]
        ok_n = r["particles"] == p["N"]
        ok_eps = 0.3 <= po["porosity_overall"] <= 0.5 and 0.3 <= po["porosity_core"] <= 0.5
        ok_top = 0.7 * p["H_bed"] <= po["z_bed_top"] <= 1.3 * p["H_bed"]
        ok_steps = abs(r["steps"] - p["steps_total"]) <= p["steps_per_batch"]
        checks.append((name, ok_n, ok_eps, ok_top, ok_steps))
        print(f"check {name:<14} N {'ok' if ok_n else 'MISMATCH %d' % r['particles']}, porosity in [0.3, 0.5] "
              f"{'ok' if ok_eps else 'NO'}, bed top {po['z_bed_top'] * 1e3:.1f} mm {'ok' if ok_top else 'NO'} "
              f"(target {p['H_bed'] * 1e3:g}), steps {r['steps']} {'ok' if ok_steps else 'NO'} (planned {p['steps_total']})")
    return checks


