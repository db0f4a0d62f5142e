#!/usr/bin/python3
"""What the published glass-bead table asks of a bed's porosity: Ergun at the porosities the measured
flask densities imply (both readings of the published velocities), the porosity Ergun needs for a
measured pressure drop, the flask porosity carried to the pot, and the report's sentences on them."""
from .bead_recipe import RHO as GLASS_RHO
from .correlations import ergun, zou_yu_loose
from .published import BEADS, FLASK_D, PUB, flask_porosity
from .set_point import set_point_air


def velocity_readings():
    """Ergun at the porosities implied by the measured flask densities, for the 3/6 mm beds at
    both readings of the published velocities: as printed (3 mm 2.01, 6 mm 1.41 m/s) and swapped."""
    mu, rho = set_point_air()
    out = {}
    for bed in ("3mm", "6mm"):
        d, eps = BEADS[bed]["diameter_m"], flask_porosity(bed, GLASS_RHO)
        for reading, v in (("as printed", {"3mm": 2.01, "6mm": 1.41}[bed]), ("swapped", {"3mm": 1.41, "6mm": 2.01}[bed])):
            out[(bed, reading)] = (v, eps, ergun(v, eps, d, mu, rho) * PUB["bed_height_m"])
    return out


def needed_porosity(v, d, mu, rho, dp, height):
    """The porosity at which Ergun makes `dp` over `height` at superficial velocity `v` (bisection:
    Ergun's resistance falls monotonically with porosity on (0, 1))."""
    lo, hi = 0.05, 0.95
    if not ergun(v, hi, d, mu, rho) * height < dp < ergun(v, lo, d, mu, rho) * height:
        raise ValueError(f"needed_porosity: dp {dp:g} Pa at {v:g} m/s over {height:g} m lies outside Ergun's range "
                         f"for porosities {lo}-{hi}")
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ergun(v, mid, d, mu, rho) * height > dp else (lo, mid)
    return 0.5 * (lo + hi)


def flask_porosity_in_pot(bed, D):
    """The measured flask porosity carried to a container of diameter D by the wall term of Zou & Yu's
    loose-packing fit (same filling, less wall): the flask's 60 mm holds 10 to 20 bead diameters, the pot
    23 to 47, so the flask's wall loosens its bed more."""
    d = BEADS[bed]["diameter_m"]
    return flask_porosity(bed, GLASS_RHO) - (zou_yu_loose(d / FLASK_D) - zou_yu_loose(d / D))


def common_shift_window(rows, mu, rho, height, tolerance=0.10):
    """The changes of porosity, one alike for every bed, that would bring each bed's Ergun pressure drop
    (at its simulated porosity plus the change) within `tolerance` of its measured value: the intersection
    over the beds of [eps((1 + tol) measured) - eps, eps((1 - tol) measured) - eps]. sinterbed follows Ergun
    within a few per cent, so this says whether any filling that moved every bed's porosity alike could
    pass them all. Returns (low, high, per-bed windows); low > high means no such change exists."""
    windows = {}
    for r in rows:
        denser = needed_porosity(r["velocity"], r["d32"], mu, rho, (1 + tolerance) * r["measured"], height)
        looser = needed_porosity(r["velocity"], r["d32"], mu, rho, (1 - tolerance) * r["measured"], height)
        windows[r["bed"]] = (denser - r["eps"], looser - r["eps"])
    return max(w[0] for w in windows.values()), min(w[1] for w in windows.values()), windows


def window_sentence(low, high, windows, off_ergun):
    """The report's reading of common_shift_window: the band of one porosity change that passes every bed,
    or the two beds whose windows leave none."""
    every = {1: "the one bed", 2: "both beds"}.get(len(windows), f"all {len(windows)} beds")
    if low <= high:
        return (f"One change of every bed's porosity alike, from {low:+.4f} to {high:+.4f} (a band {high - low:.4f} "
                f"wide), would bring {every} within 10 % of the measured values as Ergun reckons it "
                f"(sinterbed's pressure drops here are within {off_ergun:.1f} % of Ergun's).")
    lo_bed = max(windows, key=lambda k: windows[k][0])
    hi_bed = min(windows, key=lambda k: windows[k][1])
    return (f"No one change of every bed's porosity alike brings {every} within 10 % of the measured values: "
            f"the {lo_bed} bed needs at least {low:+.4f}, the {hi_bed} bed at most {high:+.4f}. Any filling that "
            "moves every bed alike leaves one of them outside 10 %.")


def flask_gap_sentence(simulated, carried, need):
    """The report's test of whether the disagreement between the 3 mm and 6 mm rows is the beds' or the
    table's: the simulated 6 mm bed's porosity minus the 3 mm bed's, against the same difference of the
    measured flask porosities carried to the pot. Where the two agree, the beds fill one bead relative to the
    other as the measured flasks do, so the rows' needed changes stay as far apart as the flasks alone put
    them, whatever the pour. The limit is half the flasks' gap between the rows' needs: a bed-to-bed
    difference off by more than that would account for most of the gap itself."""
    sim_gap = simulated["6mm"] - simulated["3mm"]
    flask_gap = carried["6mm"] - carried["3mm"]
    rows_gap = abs((need["6mm"] - carried["6mm"]) - (need["3mm"] - carried["3mm"]))
    change = {b: need[b] - simulated[b] for b in ("3mm", "6mm")}
    def looser(gap):
        return f"{abs(gap):.4f} {'looser' if gap >= 0 else 'denser'}"
    head = (f"The simulated 6 mm bed is {looser(sim_gap)} than the simulated 3 mm bed; the measured flask densities, "
            f"carried to the pot, make the 6 mm bed {looser(flask_gap)} than the 3 mm one. ")
    if abs(sim_gap - flask_gap) <= 0.5 * rows_gap:
        return head + (f"The beds fill the two beads relative to each other as the measured flasks do (within "
                       f"{abs(sim_gap - flask_gap):.4f}), so the two rows' changes, {change['3mm']:+.4f} and "
                       f"{change['6mm']:+.4f} here, stay {abs(change['3mm'] - change['6mm']):.4f} apart, as the "
                       f"flasks alone put them ({rows_gap:.4f}): that gap is the table's, not the pour's, and no "
                       "filling alike for both beads meets both rows within a few per cent.")
    return head + (f"The two differ by {abs(sim_gap - flask_gap):.4f}, more than half the {rows_gap:.4f} the flasks "
                   "put between the rows' needs: the beds do not fill one bead relative to the other as the measured "
                   "flasks do, and that, not only the table, sets the rows' changes apart.")


def judging_porosity(x3, simulated):
    """The porosity at which a bed's published velocity is judged against the set point: the one the
    measured flask density implies for the one-size beds, the simulated one for the mixtures (binary
    mixtures pack denser than either bead alone, and no density was measured for them)."""
    if x3 in (0, 1):
        return flask_porosity("3mm" if x3 == 1 else "6mm", GLASS_RHO)
    return simulated
