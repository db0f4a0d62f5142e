"""The dense-bed drag laws selectable in packedBedFoam, one CTest test a class (drag.laws,
drag.bad_input, drag.generator).

Each test writes a tiny uniform pot case with `sinterbed case`, selects a drag law in
constant/bedProperties (dragModel and its <law>Coeffs sub-dictionary), runs its Allrun and
compares what potGrateReport wrote with the law's pressure drop, coded here from the papers,
independently of the C++ code:
    Ergun (1952) / Macdonald et al. (1979), Beetstra, van der Hoef & Kuipers
    (2007), Eisfeld & Schnitzlein (2001), all with d replaced by phi d.

Environment: SINTERBED (the program), WORKDIR (a scratch folder)."""
import math
import os
import re
import shutil
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "openfoam_case"))
from case_runner import CaseRunner  # noqa: E402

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


@pytest.fixture(scope="module")
def runner():
    return Runner(os.environ["SINTERBED"], os.environ["WORKDIR"])


LAW_POTS = {"50": 0.050, "30": 0.030}
LAWS = [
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
LAW_POINTS = [(c, us, phi) for c in LAWS for us, phi in ((0.05, 1.0), (1.0, 1.0), (0.5, 0.8))]


class TestLaws:
    """Each law in a uniform bed: the simulated bed drop equals the law at the bed's porosity within 2 %."""

    @pytest.mark.parametrize("config, us, phi", LAW_POINTS,
                             ids=[f"{c[0]}, U {us} m/s, phi {phi}" for c, us, phi in LAW_POINTS])
    def test_the_bed_drop_is_the_laws_at_the_beds_porosity_within_2_percent(self, runner, config, us, phi):
        label, law, coeffs, pot_mm, law_gradient = config
        name = f"{label.replace(' ', '_')}_u{us}_phi{phi}"
        path = runner.drag_case(name, law, coeffs, "--diameter-mm", pot_mm, "--velocity", us, "--sphericity", phi)
        s = runner.run(path)
        eps = s["mean_bed_porosity"]
        exact = law_gradient(s["superficial_velocity_m_per_s"], eps, phi * D_PARTICLE, LAW_POTS[pot_mm],
                             s["gas_viscosity_Pa_s"], s["gas_density_kg_per_m3"]) * s["bed_height_m"]
        dev = s["dp_bed_Pa"] / exact - 1
        assert abs(dev) < 0.02, \
            (f"{label}, U {us} m/s, phi {phi}: dp_bed {s['dp_bed_Pa']:.6g} Pa vs law {exact:.6g} Pa "
             f"at porosity {eps:.4f} ({100 * dev:+.3f} %)")


BAD_ENTRIES = [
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


class TestBadInput:
    """A bad drag entry stops packedBedFoam with a FatalIOError naming it and what is allowed."""

    @pytest.mark.parametrize("label, law, coeffs, needles", BAD_ENTRIES, ids=[c[0] for c in BAD_ENTRIES])
    def test_a_bad_drag_entry_stops_the_solver_naming_it_and_what_is_allowed(self, runner, label, law, coeffs,
                                                                             needles):
        path = runner.drag_case("bad_" + label.replace(" ", "_"), law, coeffs, "--diameter-mm", 50, "--velocity", 1.0)
        res = runner.run(path, expect_fail=True)
        with open(os.path.join(path, "log.packedBedFoam")) as f:
            log = f.read()
        excerpt = log[log.find("FOAM FATAL"):][:300].replace("\n", " ") if "FOAM FATAL" in log else log[-300:]
        assert res.returncode != 0 and "FOAM FATAL" in log and all(n in log for n in needles), \
            f"bad input: {label} (rc {res.returncode}): {excerpt}"


# The drag law chosen where a user chooses it (`sinterbed case --drag`, a recipe's [flow] drag):
# the case the generator writes runs that law, its bed drop the law's within 1 % (no hand-edited
# dictionary); a bad law or Ergun preset is refused before any case is written, naming the
# allowed values.
GENERATOR_COMMON = ["--bed-height-mm", 100, "--freeboard-mm", 20, "--cell-size-mm", 5, "--porosity", POROSITY,
                    "--particle-diameter-mm", D_PARTICLE * 1e3, "--density", "constant", "--velocity", 1.0]
GENERATED = [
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
REFUSED = [
    ("unknown law", ["--drag", "Stokes"],
     ['flow.drag = "Stokes"', '"Gidaspow", "Ergun", "BeetstraVanDerHoefKuipers", "EisfeldSchnitzlein"']),
    ("unknown Ergun preset", ["--drag", "Ergun", "--ergun-preset", "kozeny"],
     ['flow.ergun_preset = "kozeny"', '"ergun", "macdonaldSmooth", "macdonaldRough"']),
    ("Ergun preset with another law", ["--ergun-preset", "macdonaldRough"],
     ['flow.ergun_preset = "macdonaldRough": allowed only with flow.drag = "Ergun"', '"Gidaspow"']),
    ("A without B", ["--drag", "Ergun", "--ergun-A", 180], ["flow.ergun_A = 180: allowed only together with flow.ergun_B"]),
]


@pytest.fixture(scope="class", params=GENERATED, ids=[c[0] for c in GENERATED])
def generated(request, runner):
    """The case the generator writes for a choice of law, the dragModel it names, and its run's summary."""
    label, options, pot, law_gradient = request.param
    path = os.path.join(runner.workdir, "generator_" + label.split(",")[0].replace(" ", "_"))
    shutil.rmtree(path, ignore_errors=True)
    res = subprocess.run([runner.sinterbed, "case", "-o", path, "--diameter-mm", str(pot * 1e3),
                          *map(str, GENERATOR_COMMON + options)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True)
    assert res.returncode == 0, f"generator: {label}: {res.stdout.strip()[-300:]}"
    with open(os.path.join(path, "constant/bedProperties")) as f:
        named = re.search(r"^dragModel\s+(\w+);", f.read(), re.M)
    return {"label": label, "wanted": options[1] if options else "Gidaspow", "named": named, "pot": pot,
            "law": law_gradient, "summary": runner.run(path)}


class TestGenerator:
    # Gidaspow's dense branch is Ergun's 150/1.75: the law the case names tells those two apart.
    def test_the_chosen_law_is_the_cases_drag_model(self, generated):
        named = generated["named"]
        assert named is not None and named.group(1) == generated["wanted"], \
            f"generator: {generated['label']} is the case's dragModel: {named.group(0) if named else 'no dragModel entry'}"

    def test_the_generated_cases_bed_drop_is_the_laws_within_1_percent(self, generated):
        s = generated["summary"]
        exact = generated["law"](s["superficial_velocity_m_per_s"], s["mean_bed_porosity"], D_PARTICLE,
                                 generated["pot"], s["gas_viscosity_Pa_s"], s["gas_density_kg_per_m3"]) * s["bed_height_m"]
        dev = s["dp_bed_Pa"] / exact - 1
        assert abs(dev) < 0.01, \
            f"generator: {generated['label']}: dp_bed {s['dp_bed_Pa']:.6g} Pa vs law {exact:.6g} Pa ({100 * dev:+.3f} %)"

    def test_the_laws_are_more_than_2_percent_apart_at_the_test_point(self):
        # The laws differ by more than the tolerance at this point, so the test tells them apart.
        u, eps, mu, rho = 1.0, POROSITY, 1.8e-5, 1.2
        spread = [ergun_form(150, 1.75, u, eps, D_PARTICLE, mu, rho), ergun_form(180, 4.0, u, eps, D_PARTICLE, mu, rho),
                  ergun_form(200, 2.5, u, eps, D_PARTICLE, mu, rho), bvk(u, eps, D_PARTICLE, mu, rho),
                  eisfeld_schnitzlein(u, eps, D_PARTICLE, 0.030, mu, rho)]
        closest = min(abs(a / b - 1) for i, a in enumerate(spread) for b in spread[i + 1:])
        assert closest > 0.02, f"the laws are more than 2 % apart at the test point: closest pair {100 * closest:.1f} %"

    @pytest.mark.parametrize("label, options, needles", REFUSED, ids=[c[0] for c in REFUSED])
    def test_the_generator_refuses_a_bad_law_before_writing_a_case(self, runner, label, options, needles):
        out = os.path.join(runner.workdir, "refused_" + label.replace(" ", "_"))
        shutil.rmtree(out, ignore_errors=True)
        res = subprocess.run([runner.sinterbed, "case", "-o", out, *map(str, options)], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        assert res.returncode != 0 and all(n in res.stdout for n in needles) and not os.path.exists(out), \
            f"generator refuses {label} (rc {res.returncode}): {res.stdout.strip()[-300:]}"

    def test_a_recipes_unknown_ergun_preset_is_refused(self, runner):
        recipe = os.path.join(runner.workdir, "bad_drag.toml")
        with open(recipe, "w") as f:
            f.write('[flow]\ndrag = "Ergun"\nergun_preset = "carman"\n')
        out = os.path.join(runner.workdir, "refused_recipe")
        shutil.rmtree(out, ignore_errors=True)
        res = subprocess.run([runner.sinterbed, "case", recipe, "-o", out], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        assert (res.returncode != 0 and 'flow.ergun_preset = "carman"' in res.stdout
                and "macdonaldRough" in res.stdout and not os.path.exists(out)), \
            f"a recipe's unknown Ergun preset is refused (rc {res.returncode}): {res.stdout.strip()[-300:]}"
