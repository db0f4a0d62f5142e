#!/usr/bin/python3
"""CTest checks of the dense-bed drag laws selectable in packedBedFoam.

Each check writes a tiny uniform pot case with `sinterbed case`, selects a drag
law in constant/bedProperties (dragModel and its <law>Coeffs sub-dictionary),
runs its Allrun and compares what potGrateReport wrote with the law's pressure
drop, coded here from the papers, independently of the C++ code:
    Ergun (1952) / Macdonald et al. (1979), Beetstra, van der Hoef & Kuipers
    (2007), Eisfeld & Schnitzlein (2001), all with d replaced by phi d.

    drag_closure_checks.py CHECK --sinterbed PATH --workdir DIR
"""
import math
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "openfoam_case"))
from case_runner import CaseRunner, check, main  # noqa: E402

D_PARTICLE = 0.003
POROSITY = 0.40


def ergun_form(A, B, us, eps, d, mu, rho):
    return A * mu * (1 - eps) ** 2 * us / (eps ** 3 * d * d) + B * rho * (1 - eps) * us * us / (eps ** 3 * d)


def bvk(us, eps, d, mu, rho):
    """-dp/dz = 18 mu s F U / (eps d^2), F(eps, Re) of Beetstra et al. (2007), Re = rho U d / mu."""
    s, re = 1 - eps, rho * us * d / mu
    f = (10 * s / eps ** 2 + eps ** 2 * (1 + 1.5 * math.sqrt(s))
         + 0.413 * re / (24 * eps ** 2) * (1 / eps + 3 * eps * s + 8.4 * re ** -0.343)
         / (1 + 10 ** (3 * s) * re ** (-(1 + 4 * s) / 2)))
    return 18 * mu * s * f * us / (eps * d * d)


def eisfeld_schnitzlein(us, eps, d, D, mu, rho):
    """Psi = 154 Aw^2/Re (1-eps)^2/eps^3 + Aw/Bw (1-eps)/eps^3, Psi = (dp/L) d/(rho U^2)."""
    re = rho * us * d / mu
    aw = 1 + 2 / (3 * (D / d) * (1 - eps))
    bw = (1.15 * (d / D) ** 2 + 0.87) ** 2
    psi = 154 * aw ** 2 * (1 - eps) ** 2 / (re * eps ** 3) + aw * (1 - eps) / (bw * eps ** 3)
    return psi * rho * us * us / d


class Runner(CaseRunner):
    def drag_case(self, name, law, coeffs, *args):
        """A tiny uniform pot case with dragModel `law` and <law>Coeffs { coeffs }."""
        common = ["--bed-height-mm", 100, "--freeboard-mm", 20, "--cell-size-mm", 5, "--porosity", POROSITY,
                  "--particle-diameter-mm", D_PARTICLE * 1e3, "--density", "constant"]
        path = self.case(name, *common, *args)
        self.set_entry(path, "constant/bedProperties", "dragModel", law)
        if coeffs is not None:
            self.set_entry(path, "constant/bedProperties", law + "Coeffs", "{ " + coeffs + " }")
        return path


def laws(r):
    """Each law in a uniform bed: the simulated bed drop equals the law at the bed's porosity within 2 %."""
    pot = {"50": 0.050, "30": 0.030}
    configs = [
        # label, dragModel, coeffs, pot (mm), expected -dp/dz(us, eps, d, D, mu, rho)
        ("Ergun default", "Ergun", None, "50", lambda u, e, d, D, m, p: ergun_form(150, 1.75, u, e, d, m, p)),
        ("Ergun macdonaldSmooth", "Ergun", "preset macdonaldSmooth;", "50",
         lambda u, e, d, D, m, p: ergun_form(180, 1.8, u, e, d, m, p)),
        ("Ergun macdonaldRough", "Ergun", "preset macdonaldRough;", "50",
         lambda u, e, d, D, m, p: ergun_form(180, 4.0, u, e, d, m, p)),
        ("Ergun A 200 B 2.5", "Ergun", "A 200; B 2.5;", "50",
         lambda u, e, d, D, m, p: ergun_form(200, 2.5, u, e, d, m, p)),
        ("BeetstraVanDerHoefKuipers", "BeetstraVanDerHoefKuipers", None, "50",
         lambda u, e, d, D, m, p: bvk(u, e, d, m, p)),
        ("EisfeldSchnitzlein D 50 mm", "EisfeldSchnitzlein", "potDiameter 0.05;", "50",
         lambda u, e, d, D, m, p: eisfeld_schnitzlein(u, e, d, D, m, p)),
        ("EisfeldSchnitzlein D 30 mm", "EisfeldSchnitzlein", "potDiameter 0.03;", "30",
         lambda u, e, d, D, m, p: eisfeld_schnitzlein(u, e, d, D, m, p)),
    ]
    for label, law, coeffs, pot_mm, law_gradient in configs:
        for us, phi in ((0.05, 1.0), (1.0, 1.0), (0.5, 0.8)):
            name = f"{label.replace(' ', '_')}_u{us}_phi{phi}"
            path = r.drag_case(name, law, coeffs, "--diameter-mm", pot_mm, "--velocity", us, "--sphericity", phi)
            s = r.run(path)
            eps = s["mean_bed_porosity"]
            exact = law_gradient(s["superficial_velocity_m_per_s"], eps, phi * D_PARTICLE, pot[pot_mm],
                                 s["gas_viscosity_Pa_s"], s["gas_density_kg_per_m3"]) * s["bed_height_m"]
            dev = s["dp_bed_Pa"] / exact - 1
            check(f"{label}, U {us} m/s, phi {phi}", abs(dev) < 0.02,
                  f"dp_bed {s['dp_bed_Pa']:.6g} Pa vs law {exact:.6g} Pa at porosity {eps:.4f} ({100 * dev:+.3f} %)")


def bad_input(r):
    """A bad drag entry stops packedBedFoam with a FatalIOError naming it and what is allowed."""
    cases = [
        ("unknown preset", "Ergun", "preset kozeny;", ["preset kozeny", "ergun, macdonaldSmooth, macdonaldRough"]),
        ("preset and constants", "Ergun", "preset ergun; A 150; B 1.75;", ["preset ergun", "not both"]),
        ("negative A", "Ergun", "A -150; B 1.75;", ["A = -150", "> 0"]),
        ("negative B", "Ergun", "A 150; B -1;", ["B = -1", ">= 0"]),
        ("A alone", "Ergun", "A 180;", ["A given without B"]),
        ("misspelt constant", "Ergun", "a 150; B 1.75;", ["entry a is not one of", "preset A B"]),
        ("entry for a law without constants", "BeetstraVanDerHoefKuipers", "A 150;", ["entry A is not one of", "takes none"]),
        ("missing potDiameter", "EisfeldSchnitzlein", None, ["entry potDiameter", "is missing"]),
        ("negative potDiameter", "EisfeldSchnitzlein", "potDiameter -0.3;", ["potDiameter = -0.3", "> 0"]),
        ("negative K1", "EisfeldSchnitzlein", "potDiameter 0.05; K1 -154;", ["K1 = -154", "> 0"]),
        ("unknown law lists the new ones", "Stokes", None,
         ["dragModel Stokes", "Ergun", "BeetstraVanDerHoefKuipers", "EisfeldSchnitzlein", "Gidaspow"]),
    ]
    for label, law, coeffs, needles in cases:
        path = r.drag_case("bad_" + label.replace(" ", "_"), law, coeffs, "--diameter-mm", 50, "--velocity", 1.0)
        res = r.run(path, expect_fail=True)
        with open(os.path.join(path, "log.packedBedFoam")) as f:
            log = f.read()
        ok = res.returncode != 0 and "FOAM FATAL" in log and all(n in log for n in needles)
        excerpt = log[log.find("FOAM FATAL"):][:300].replace("\n", " ") if "FOAM FATAL" in log else log[-300:]
        check(f"bad input: {label}", ok, excerpt)


def generator(r):
    """The drag law chosen where a user chooses it (`sinterbed case --drag`, a recipe's [flow] drag):
    the case the generator writes runs that law, its bed drop the law's within 1 % (no hand-edited
    dictionary); a bad law or Ergun preset is refused before any case is written, naming the
    allowed values."""
    common = ["--bed-height-mm", 100, "--freeboard-mm", 20, "--cell-size-mm", 5, "--porosity", POROSITY,
              "--particle-diameter-mm", D_PARTICLE * 1e3, "--density", "constant", "--velocity", 1.0]
    configs = [
        # label, options, pot diameter (m), expected -dp/dz(us, eps, d, D, mu, rho)
        ("Gidaspow (default)", [], 0.050, lambda u, e, d, D, m, p: ergun_form(150, 1.75, u, e, d, m, p)),
        ("Ergun", ["--drag", "Ergun"], 0.050, lambda u, e, d, D, m, p: ergun_form(150, 1.75, u, e, d, m, p)),
        ("Ergun macdonaldRough", ["--drag", "Ergun", "--ergun-preset", "macdonaldRough"], 0.050,
         lambda u, e, d, D, m, p: ergun_form(180, 4.0, u, e, d, m, p)),
        ("Ergun A 200 B 2.5", ["--drag", "Ergun", "--ergun-A", 200, "--ergun-B", 2.5], 0.050,
         lambda u, e, d, D, m, p: ergun_form(200, 2.5, u, e, d, m, p)),
        ("BeetstraVanDerHoefKuipers", ["--drag", "BeetstraVanDerHoefKuipers"], 0.050,
         lambda u, e, d, D, m, p: bvk(u, e, d, m, p)),
        ("EisfeldSchnitzlein, 30 mm pot", ["--drag", "EisfeldSchnitzlein"], 0.030,
         lambda u, e, d, D, m, p: eisfeld_schnitzlein(u, e, d, D, m, p)),
    ]
    for label, options, pot, law_gradient in configs:
        path = os.path.join(r.workdir, "generator_" + label.split(",")[0].replace(" ", "_"))
        shutil.rmtree(path, ignore_errors=True)
        res = subprocess.run([r.sinterbed, "case", "-o", path, "--diameter-mm", str(pot * 1e3),
                              *map(str, common + options)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if res.returncode != 0:
            check(f"generator: {label}", False, res.stdout.strip()[-300:])
            continue
        # Gidaspow's dense branch is Ergun's 150/1.75: the law the case names tells those two apart.
        with open(os.path.join(path, "constant/bedProperties")) as f:
            named = re.search(r"^dragModel\s+(\w+);", f.read(), re.M)
        wanted = options[1] if options else "Gidaspow"
        check(f"generator: {label} is the case's dragModel", named is not None and named.group(1) == wanted,
              named.group(0) if named else "no dragModel entry")
        s = r.run(path)
        exact = law_gradient(s["superficial_velocity_m_per_s"], s["mean_bed_porosity"], D_PARTICLE, pot,
                             s["gas_viscosity_Pa_s"], s["gas_density_kg_per_m3"]) * s["bed_height_m"]
        dev = s["dp_bed_Pa"] / exact - 1
        check(f"generator: {label}", abs(dev) < 0.01,
              f"dp_bed {s['dp_bed_Pa']:.6g} Pa vs law {exact:.6g} Pa ({100 * dev:+.3f} %)")
    # The laws differ by more than the tolerance at this point, so the check tells them apart.
    u, eps, mu, rho = 1.0, POROSITY, 1.8e-5, 1.2
    spread = [ergun_form(150, 1.75, u, eps, D_PARTICLE, mu, rho), ergun_form(180, 4.0, u, eps, D_PARTICLE, mu, rho),
              ergun_form(200, 2.5, u, eps, D_PARTICLE, mu, rho), bvk(u, eps, D_PARTICLE, mu, rho),
              eisfeld_schnitzlein(u, eps, D_PARTICLE, 0.030, mu, rho)]
    closest = min(abs(a / b - 1) for i, a in enumerate(spread) for b in spread[i + 1:])
    check("the laws are more than 2 % apart at the test point", closest > 0.02, f"closest pair {100 * closest:.1f} %")

    refused = [
        ("unknown law", ["--drag", "Stokes"],
         ['flow.drag = "Stokes"', '"Gidaspow", "Ergun", "BeetstraVanDerHoefKuipers", "EisfeldSchnitzlein"']),
        ("unknown Ergun preset", ["--drag", "Ergun", "--ergun-preset", "kozeny"],
         ['flow.ergun_preset = "kozeny"', '"ergun", "macdonaldSmooth", "macdonaldRough"']),
        ("Ergun preset with another law", ["--ergun-preset", "macdonaldRough"],
         ['flow.ergun_preset = "macdonaldRough": allowed only with flow.drag = "Ergun"', '"Gidaspow"']),
        ("A without B", ["--drag", "Ergun", "--ergun-A", 180], ["flow.ergun_A = 180: allowed only together with flow.ergun_B"]),
    ]
    for label, options, needles in refused:
        out = os.path.join(r.workdir, "refused_" + label.replace(" ", "_"))
        shutil.rmtree(out, ignore_errors=True)
        res = subprocess.run([r.sinterbed, "case", "-o", out, *map(str, options)], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        ok = res.returncode != 0 and all(n in res.stdout for n in needles) and not os.path.exists(out)
        check(f"generator refuses {label}", ok, res.stdout.strip()[-300:])
    recipe = os.path.join(r.workdir, "bad_drag.toml")
    with open(recipe, "w") as f:
        f.write('[flow]\ndrag = "Ergun"\nergun_preset = "carman"\n')
    out = os.path.join(r.workdir, "refused_recipe")
    shutil.rmtree(out, ignore_errors=True)
    res = subprocess.run([r.sinterbed, "case", recipe, "-o", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True)
    check("a recipe's unknown Ergun preset is refused", res.returncode != 0 and 'flow.ergun_preset = "carman"' in res.stdout
          and "macdonaldRough" in res.stdout and not os.path.exists(out), res.stdout.strip()[-300:])


CHECKS = {f.__name__: f for f in (laws, bad_input, generator)}

if __name__ == "__main__":
    main(__doc__, CHECKS, Runner)
