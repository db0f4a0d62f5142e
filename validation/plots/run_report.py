#!/usr/bin/python3
"""The report of a `sinterbed run` output folder (what `sinterbed report OUTDIR` runs):
  summary.json      every headline number of the run in one file (inputs, bed, material, flow,
                    the pot's set point, the published numbers beside ours, times)
  report.md         the same for a person: first the JPU at the 1000 mm H2O set point over the
                    pot's 535 mm, with the published pot's beside it for the study's base blend
  pressure.png, porosity.png, sizes.png, published.png   (run_figures.py)
OUTDIR is one run, or the folder of `sinterbed run --seeds N` (OUTDIR/seed-1 ... seed-N, each a
complete run; OUTDIR/seeds.json {"folders": [...]}, when present, lists them): then each seed's
folder gets its own report, and OUTDIR's gives the mean, sample standard deviation, min and max
over the seeds beside each seed's numbers.
A missing or damaged file is one line naming it, exit code 2 (validation/cli_errors.py).
    python3 -m validation.plots.run_report OUTDIR
"""
import json
import os
import re
import sys

from ..cli_errors import run_main
from ..json_files import read_json
from ..run_folder import FolderError, read_run
from ..run_results import POT_HEIGHT, SEED_QUANTITIES, granule_inputs, single_results
from ..seed_stats import spread

FIGURES = ("pressure.png", "porosity.png", "sizes.png")


def seed_folders(out):
    """The seed folders of a `run --seeds N` output ([] for a single run): those OUT/seeds.json lists
    ({"folders": ["seed-1", ...]}, written by the run, so that a seed-K left by an earlier call with
    more seeds is not counted), else every seed-K folder, in K order."""
    listed = os.path.join(out, "seeds.json")
    if os.path.exists(listed):
        names = read_json(listed, required=("folders",))["folders"]
        if not isinstance(names, list) or not names or not all(isinstance(n, str) and n for n in names):
            raise FolderError(listed, "folders must be a non-empty list of folder names")
        missing = [n for n in names if not os.path.isdir(os.path.join(out, n))]
        if missing:
            raise FolderError(listed, f"lists {', '.join(missing)}, not a folder in {out}")
        return [os.path.join(out, n) for n in names]
    found = [(int(m.group(1)), n) for n in os.listdir(out)
             if (m := re.fullmatch(r"seed-(\d+)", n)) and os.path.isdir(os.path.join(out, n))]
    return [os.path.join(out, n) for _, n in sorted(found)]


def set_point_rows(s):
    """The headline table: the set point over 535 mm, ours beside the measured pot's where published."""
    sp, pub = s["set_point"], s["published"]
    meas = pub["measured_pot"] if pub else None
    rows = [("JPU = (F/A) (h/dP)^0.6 [m/min, mm, mm H2O]", f"{sp['jpu']:.2f}",
             f"{meas['jpu']:.2f}" if meas else None, pub and f"{pub['ours_vs_measured_jpu_percent']:+.1f} %"),
            ("superficial velocity", f"{sp['velocity_m_s']:.4f} m/s",
             f"{meas['velocity_m_s']:g} m/s" if meas else None, pub and f"{pub['ours_vs_measured_velocity_percent']:+.1f} %"),
            ("air flow per pot area, F/A", f"{sp['flow_per_area_m_per_min']:.2f} m/min",
             f"{60 * meas['velocity_m_s']:.2f} m/min" if meas else None, None)]
    if meas:
        lines = ["| at 1000 mm H2O over 535 mm | sinterbed | measured pot (pot-grate study) | ours vs measured |",
                 "|---|---|---|---|"]
        lines += [f"| {a} | {b} | {c} | {d or ''} |" for a, b, c, d in rows]
    else:
        lines = ["| at 1000 mm H2O over 535 mm | sinterbed |", "|---|---|"]
        lines += [f"| {a} | {b} |" for a, b, _, _ in rows]
    return lines


def method_line(s):
    sp = s["set_point"]
    return (sp["method"] + f" At the set point the viscous term carries {100 * sp['law']['viscous_share_at_set_point']:.0f} % "
            "of the drop.")


def fmt_param(v):
    if v is None:
        return "-"
    if isinstance(v, dict):
        return ", ".join(f"{k} {fmt_param(x)}" for k, x in v.items()) or "-"
    return f"{v:g}" if isinstance(v, (int, float)) and not isinstance(v, bool) else str(v)


def material_lines(m):
    pp, pw = m["particle_particle"] or {}, m["particle_wall"] or {}
    lines = ["| parameter | granule-granule | granule-wall |", "|---|---|---|",
             f"| material | {m['material']} | {m['material']} on {m['wall_material']} |",
             f"| density | {fmt_param(m['density_kg_m3'])} kg/m3 | |",
             f"| Young's modulus | {fmt_param(m['young_modulus_pa'])} Pa | |",
             f"| Poisson ratio | {fmt_param(m['poisson_ratio'])} | |"]
    for key, label in (("normal_law", "normal contact law"), ("tangential_law", "tangential law"),
                       ("friction", "friction coefficient"), ("restitution", "restitution coefficient"),
                       ("rolling_law", "rolling resistance"), ("rolling_friction", "rolling friction coefficient"),
                       ("adhesion_law", "adhesion law"), ("adhesion_params", "adhesion parameters")):
        lines.append(f"| {label} | {fmt_param(pp.get(key))} | {fmt_param(pw.get(key))} |")
    return lines


def run_lines(s):
    b, f = s["bed"], s["flow"]
    lines = ["| quantity | value |", "|---|---|",
             f"| particles | {b['particles']:,} |",
             f"| fines embedded in larger granules | {b['embedded_fines']:,} ({1e3 * b['embedded_fines_mass_kg']:.3g} g) |",
             f"| bed height | {b['bed_height_m'] * 1e3:.1f} mm |",
             f"| bed mass | {b['mass_kg']:.4g} kg |",
             f"| bulk density (bed mass over the pot's volume to the bed top) | {b['bulk_density_kg_m3']:,.0f} kg/m3 |",
             f"| porosity (whole bed / core) | {b['porosity_overall']:.4f} / {b['porosity_core']:.4f} |",
             f"| Sauter mean (sampled) | {1e3 * b['sauter_mean_sampled_m']:.3f} mm |"]
    if b["settled"] is False:
        lines.append("| bed settled on the pack's criteria | no (the pack stopped at its maximum time) |")
    lines += [f"| bed pressure drop | {f['dp_bed_Pa']:.0f} Pa ({f['dp_bed_mmH2O']:.1f} mm H2O) |"]
    if "dp_at_fill_height_Pa" in f:
        lines.append(f"| bed pressure drop scaled to the fill height ({s['inputs']['fill_height_m'] * 1e3:g} mm) "
                     f"| {f['dp_at_fill_height_Pa']:.0f} Pa |")
    lines += [f"| bed pressure drop per metre | {f['dp_bed_per_metre_Pa_per_m']:,.0f} Pa/m |",
              f"| superficial velocity | {f['superficial_velocity_m_per_s']:.4f} m/s |",
              f"| air flow | {f['flow_m3_per_min']:.5f} m3/min |",
              f"| JPU formula at the run's own flow and bed height (not the pot's index: that is the set point's, above) "
              f"| {f['jpu']:.2f} |"]
    c = s.get("compaction")
    if c:
        rest = ("at rest" if c["at_rest"] else
                f"**not at rest** after {c['exchanges']} exchanges (the maximum): the bed was left as it was")
        lines += [f"| compaction under drag and gravity (two-way) | {1e3 * c['shrinkage_m']:.2f} mm shrinkage "
                  f"({1e3 * c['bed_height_before_m']:.1f} -> {1e3 * c['bed_height_after_m']:.1f} mm), {rest} |",
                  f"| porosity before / after (DEM) | {c['porosity_before']:.4f} / {c['porosity_after']:.4f} |",
                  f"| bed pressure drop before / after | {c['dp_bed_before_Pa']:.0f} / {c['dp_bed_after_Pa']:.0f} Pa |",
                  f"| superficial velocity before / after | {c['velocity_before_m_s']:.4f} / "
                  f"{c['velocity_after_m_s']:.4f} m/s |"]
    for k, v in s["seconds"].items():
        lines.append(f"| time: {k.replace('_seconds', '')} | {v:.1f} s |")
    return lines


def published_lines(s):
    pub = s["published"]
    if not pub or not pub["at_base_velocity"]:
        return []
    m, meas = pub["model"], pub["measured_pot"]
    E, ff, law = granule_inputs(s["material"])
    D, h = s["bed"]["pot_diameter_m"], s["inputs"].get("fill_height_m") or s["bed"]["bed_height_m"]
    dp = s["flow"].get("dp_at_fill_height_Pa", s["flow"]["dp_bed_Pa"])
    lines = ["", f"## Against the pot-grate study (base blend at {m['velocity_m_s']:g} m/s)", "",
             "| | bed | dP (Pa) | dP per metre of bed (Pa/m) | ours vs it |", "|---|---|---|---|---|",
             f"| measured set point | {1e3 * meas['bed_height_m']:.0f} mm pot | {meas['set_point_Pa']:,} "
             f"| {meas['gradient_Pa_per_m']:,.0f} | {pub['ours_vs_measured_gradient_percent']:+.1f} % per metre |"]
    if pub["same_inputs_as_model"]:
        lines.append(f"| published DEM-CFD model ({m['note']}) | {1e3 * m['column_diameter_m']:g} x "
                     f"{1e3 * m['column_height_m']:g} mm column | {m['dp_Pa']:,} | {m['gradient_Pa_per_m']:,.0f} | "
                     f"{pub['ours_vs_model_percent']:+.1f} % |")
    lines.append(f"| sinterbed ({law} contact, E {fmt_param(E)} Pa, force fraction {ff:g}) "
                 f"| {1e3 * D:g} x {1e3 * h:.0f} mm | {dp:.0f} | {pub['ours_gradient_Pa_per_m']:,.0f} | |")
    if not pub["same_inputs_as_model"]:
        lines += ["", f"The published DEM-CFD point ({m['dp_Pa']:,} Pa: {m['note']}, in the "
                  f"{1e3 * m['column_diameter_m']:g} x {1e3 * m['column_height_m']:g} mm column) is for other inputs "
                  "than this run's, so it is not compared (published.png shows it, labelled with its inputs)."]
    return lines


def single_report(out, r, s, has_published_fig):
    title = s["inputs"].get("recipe", out)
    lines = [f"# sinterbed run: {title}", "", s["description"], "",
             f"## The pot at its set point (1000 mm H2O over {1e3 * POT_HEIGHT:.0f} mm)", ""]
    lines += set_point_rows(s) + ["", method_line(s), "", "## The run", ""] + run_lines(s)
    lines += ["", "## The granule material as packed", ""] + material_lines(s["material"])
    lines += published_lines(s)
    lines += [""] + [f"![{n[:-4]}]({n})" for n in (("published.png",) if has_published_fig else ()) + FIGURES] + [""]
    return lines


def one_run(folder):
    """Reads one run folder, writes its summary.json, report.md and figures; returns (run, summary, lines)."""
    from . import run_figures
    r = read_run(folder)
    s = single_results(r)
    for fig in (run_figures.pressure, run_figures.porosity, run_figures.sizes):
        fig(folder, r, s)
    has_pub = run_figures.published(os.path.join(folder, "published.png"), [s])
    lines = single_report(folder, r, s, has_pub)
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(s, f, indent=2)
    with open(os.path.join(folder, "report.md"), "w") as f:
        f.write("\n".join(lines))
    return r, s, lines, has_pub


def seeds_report(out, folders, summaries, has_pub):
    n = len(summaries)
    seeds = [s["inputs"].get("seed", k + 1) for k, s in enumerate(summaries)]
    names = [os.path.basename(f) for f in folders]
    first = summaries[0]
    stats = {label: dict(unit=unit, **spread([get(s) for s in summaries])) for label, unit, get, _ in SEED_QUANTITIES}
    lines = [f"# sinterbed run: {first['inputs'].get('recipe', out)}, {n} seeds", "", first["description"]
             .replace("; pot", f"; seeds {', '.join(str(x) for x in seeds)}; pot"), "",
             f"## Over {n} seeds (independent packings of the same recipe)", "",
             "Sample standard deviation (n - 1)." + (" One seed: no spread." if n == 1 else ""), "",
             "| quantity | mean | sd | min | max |", "|---|---|---|---|---|"]
    for label, unit, _, fmt in SEED_QUANTITIES:
        st = stats[label]
        lines.append(f"| {label}{f' [{unit}]' if unit else ''} | {fmt.format(st['mean'])} | "
                     f"{fmt.format(st['sd']) if st['sd'] is not None else '-'} | {fmt.format(st['min'])} | "
                     f"{fmt.format(st['max'])} |")
    pubs = [s["published"] for s in summaries]
    if all(pubs):
        jm = pubs[0]["measured_pot"]["jpu"]
        lines += ["", f"The measured pot (pot-grate study, base blend): JPU {jm:.2f} at "
                  f"{pubs[0]['measured_pot']['velocity_m_s']:g} m/s; the seeds' mean JPU is "
                  f"{100 * (stats['JPU at the set point over 535 mm']['mean'] / jm - 1):+.1f} % from it."]
    lines += ["", "Each seed:", "",
              "| seed | folder | dP bed (Pa) | dP per metre (Pa/m) | porosity whole / core | set-point U (m/s) | JPU "
              "| bed mass (kg) | bulk density (kg/m3) |", "|---|---|---|---|---|---|---|---|---|"]
    for seed, name, s in zip(seeds, names, summaries):
        lines.append(f"| {seed} | [{name}]({name}/report.md) | {s['flow']['dp_bed_Pa']:,.0f} | "
                     f"{s['flow']['dp_bed_per_metre_Pa_per_m']:,.0f} | {s['bed']['porosity_overall']:.4f} / "
                     f"{s['bed']['porosity_core']:.4f} | {s['set_point']['velocity_m_s']:.4f} | "
                     f"{s['set_point']['jpu']:.2f} | {s['bed']['mass_kg']:.4g} | {s['bed']['bulk_density_kg_m3']:,.0f} |")
    same = all(s["material"] == first["material"] for s in summaries)
    lines += ["", f"Set point, each seed from its own gradient (the numbers in this sentence are seed {seeds[0]}'s). "
              + method_line(first), "",
              "## The granule material as packed " + ("(the same for every seed)" if same else
                                                      f"(seed {seeds[0]}'s: the seeds' recipes differ, see each seed's report)"),
              ""]
    lines += material_lines(first["material"])
    lines += [""] + (["![published](published.png)"] if has_pub else []) + [""]
    lines += [f"Each seed's folder holds its own report and figures ({', '.join(FIGURES)}).", ""]
    summary = {"seeds": seeds, "folders": names, "spread": stats, "inputs": first["inputs"],
               "material": first["material"], "per_seed": summaries}
    return summary, lines


def main():
    if len(sys.argv) != 2:
        print("usage: python3 -m validation.plots.run_report OUTDIR", file=sys.stderr)
        sys.exit(2)
    out = sys.argv[1]
    if not os.path.isdir(out):
        raise FolderError(out, "not a folder")
    folders = seed_folders(out)
    if not folders:
        _, _, lines, has_pub = one_run(out)
        figures = (("published.png",) if has_pub else ()) + FIGURES
    else:
        from . import run_figures
        results = [one_run(f) for f in folders]
        summaries = [s for _, s, _, _ in results]
        has_pub = run_figures.published(os.path.join(out, "published.png"), summaries)
        summary, lines = seeds_report(out, folders, summaries, has_pub)
        with open(os.path.join(out, "summary.json"), "w") as f:
            json.dump(summary, f, indent=2)
        with open(os.path.join(out, "report.md"), "w") as f:
            f.write("\n".join(lines))
        figures = ("published.png",) if has_pub else ()
    print("\n".join(line for line in lines if not line.startswith("![")))
    print("report:", os.path.join(out, "report.md"), "| plots:", ", ".join(os.path.join(out, n) for n in figures))


if __name__ == "__main__":
    run_main(main, "sinterbed report")
