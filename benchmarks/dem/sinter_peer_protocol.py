"""The three-engine sinter pour's protocol (sinter_peer_decks.py): the discrete size set
of the truncated base-case sieve table, every derived number (count, time step, batches)
and the three engines' inputs written from it, with the contact-law mapping of
compare_peers_sinter.sh."""
import math
import os

CLASSES = [(4.75e-3, 10e-3, 0.51143201), (2e-3, 4.75e-3, 0.397513037),
           (1e-3, 2e-3, 0.0787204172), (0.5e-3, 1e-3, 0.0123345367)]
G_ACC = 9.81


def is_prime(n):
    if n < 2:
        return False
    k = 2
    while k * k <= n:
        if n % k == 0:
            return False
        k += 1
    return True


def primes_from(start, count):
    out, n = [], start
    while len(out) < count:
        if is_prime(n):
            out.append(n)
        n += 1
    return out


def e_star(E1, nu1, E2, nu2):
    return 1.0 / ((1 - nu1 ** 2) / E1 + (1 - nu2 ** 2) / E2)


def g_star(E1, nu1, E2, nu2):
    return 1.0 / (2 * (2 - nu1) * (1 + nu1) / E1 + 2 * (2 - nu2) * (1 + nu2) / E2)


def tsuji_alpha(e):
    """LAMMPS' damping tsuji: alpha(e) polynomial applied to the coefficient given."""
    return (1.2728 - 4.2783 * e + 11.087 * e ** 2 - 22.348 * e ** 3 + 27.467 * e ** 4
            - 18.022 * e ** 5 + 4.8218 * e ** 6)


def lammps_tsuji_input(e):
    """The coefficient to give LAMMPS' tsuji damping so that its eta_n = alpha sqrt(m* kn a)
    equals the restitution-derived damping of Hertz-Mindlin (sinterbed, LIGGGHTS):
    gn = 2 sqrt(5/6) |beta| sqrt(Sn m*), Sn = 2 E* a = (3/2) knfac, hence alpha = sqrt(5) |beta|.
    Solved by bisection on the polynomial (for e = 0.1 the root is slightly negative)."""
    l = math.log(e)
    target = math.sqrt(5.0) * abs(l / math.sqrt(l * l + math.pi ** 2))
    lo, hi = -0.5, 1.0  # alpha is decreasing on this interval
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if tsuji_alpha(mid) > target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi), target


def derive(a):
    sizes = []  # (d, number fraction, class index)
    for c, (lo, hi, mf) in enumerate(CLASSES):
        ds = [lo * (hi / lo) ** ((j + 0.5) / a.K) for j in range(a.K)]
        n_class = mf / sum(d ** 3 for d in ds)  # per size, up to a common factor
        sizes += [(d, n_class, c) for d in ds]
    tot = sum(n for _, n, _ in sizes)
    sizes = [(d, n / tot, c) for d, n, c in sizes]
    sizes.sort(key=lambda s: -s[0])
    dmin = min(d for d, _, _ in sizes)
    dmax = max(d for d, _, _ in sizes)
    vmean = sum(f * math.pi / 6 * d ** 3 for d, f, _ in sizes)
    d32 = sum(f * d ** 3 for d, f, _ in sizes) / sum(f * d ** 2 for d, f, _ in sizes)
    R = a.D / 2
    H_pot = a.H + a.freeboard
    G = a.E / (2 * (1 + a.nu))
    t_ray = math.pi * (dmin / 2) * math.sqrt(a.rho / G) / (0.1631 * a.nu + 0.8766)
    dt = a.dtfrac * t_ray
    # insertion slab (as the monodisperse peer deck: inset by 0.6 d_max)
    rins = R - 0.6 * dmax
    zhi = H_pot - 0.6 * dmax
    zlo = H_pot - a.hins
    # LAMMPS fix pour's batch interval: the time a particle released at the top of the
    # slab at vz takes to fall to its bottom, so that a batch has left when the next comes.
    h = zhi - zlo
    t_batch = (math.sqrt(a.vins ** 2 + 2 * G_ACC * h) - a.vins) / G_ACC
    nfreq = int(t_batch / dt + 0.5)
    vslab = math.pi * rins ** 2 * h
    nper = int(a.phiins * vslab / vmean)
    N = a.N or int(round(a.phi * math.pi * R * R * a.H / vmean))
    nbatches = -(-N // nper)
    steps_ins = nbatches * nfreq
    steps_set = int(round(a.tsettle / dt))
    mmean = a.rho * vmean
    # contact constants
    Epp, Gpp = e_star(a.E, a.nu, a.E, a.nu), g_star(a.E, a.nu, a.E, a.nu)
    Epw, Gpw = e_star(a.E, a.nu, a.Ewall, a.nuwall), g_star(a.E, a.nu, a.Ewall, a.nuwall)
    e_in, alpha = lammps_tsuji_input(a.e)
    # sinterbed's and LIGGGHTS' rolling spring kr = 2.25 mu_r^2 R*^2 kn(delta); LAMMPS' sds
    # spring is a constant k_R (torque k_R R*^2 theta): take kn at a reference contact,
    # two d32 granules (or one and the wall) at an overlap of ref_overlap d32.
    dref = a.ref_overlap * d32
    kn_pp = 4.0 / 3.0 * Epp * math.sqrt(d32 / 4 * dref)
    kn_pw = 4.0 / 3.0 * Epw * math.sqrt(d32 / 2 * dref)
    return dict(
        D=a.D, H_bed=a.H, H_pot=H_pot, freeboard=a.freeboard, rho=a.rho, E=a.E, nu=a.nu,
        E_wall=a.Ewall, nu_wall=a.nuwall, e=a.e, mu=a.mu, mur=a.mur,
        sizes=[{"d": d, "number_fraction": f, "class": c} for d, f, c in sizes],
        d_min=dmin, d_max=dmax, d32=d32, v_mean=vmean, m_mean=mmean,
        t_rayleigh_min=t_ray, dt=dt, dtfrac=a.dtfrac,
        zone_radius=rins, zone_bottom=zlo, zone_top=zhi, v_insert=a.vins, phi_insert=a.phiins,
        batch_time=t_batch, steps_per_batch=nfreq, per_batch=nper, N=N, phi_for_N=a.phi,
        batches=nbatches, steps_insertion=steps_ins, t_settle=a.tsettle, steps_settle=steps_set,
        steps_total=steps_ins + steps_set, skin=a.skinfac * dmin, skin_smallest_diameters=a.skinfac,
        E_star_pp=Epp, G_star_pp=Gpp, E_star_pw=Epw, G_star_pw=Gpw,
        kn_coeff_pp=4.0 / 3.0 * Epp, kt_coeff_pp=8 * Gpp, kn_coeff_pw=4.0 / 3.0 * Epw, kt_coeff_pw=8 * Gpw,
        shear_damping_ratio_pp=math.sqrt(4 * Gpp / Epp), shear_damping_ratio_pw=math.sqrt(4 * Gpw / Epw),
        lammps_tsuji_coefficient=e_in, tsuji_alpha=alpha,
        rolling_reference_overlap_over_d32=a.ref_overlap,
        lammps_k_roll_pp=2.25 * a.mur ** 2 * kn_pp, lammps_k_roll_pw=2.25 * a.mur ** 2 * kn_pw,
        max_overlap_ratio=a.max_overlap_ratio, seed=a.seed, lammps_neighbor=a.lammps_neighbor,
    )


def recipe_toml(p):
    sieve = []
    for s in p["sizes"]:
        d = s["d"]
        mf = s["number_fraction"] * d ** 3 / sum(t["number_fraction"] * t["d"] ** 3 for t in p["sizes"])
        sieve.append(f"  {{ lower = {d:.12e}, upper = {d * (1 + 1e-7):.12e}, mass_fraction = {mf:.15g} }},")
    sieve[-1] = sieve[-1].rstrip(",")
    mass_rate = p["per_batch"] * p["m_mean"] * (1 + 1e-9) / (p["steps_per_batch"] * p["dt"])
    inter = ""
    for other, pairs in (("granule", "particle-particle"), ("steel", "particle-wall")):
        inter += f"""[[interactions]]
materials = ["granule", "{other}"]
pairs = "{pairs}"
normal = "hertz"
tangential = "history"
rolling = "elastic-plastic"
restitution = {p['e']}
friction = {p['mu']}
rolling_friction = {p['mur']}

"""
    return f"""# Three-engine sinter pour (benchmarks/dem/compare_peers_sinter.sh): {len(p['sizes'])} discrete sizes,
# N = {p['N']}, {p['per_batch']} particles ({p['per_batch'] * p['m_mean']:.6g} kg) per batch every {p['steps_per_batch']} steps,
# dt = {p['dtfrac']} t_Rayleigh(d = {p['d_min'] * 1e3:.4f} mm) = {p['dt']:.6g} s, settle {p['t_settle']} s.
seed = {p['seed']}

[[materials]]
name = "granule"
density = {p['rho']}
youngs_modulus = {p['E']}
poisson_ratio = {p['nu']}

[[materials]]
name = "steel"
density = 7850.0
youngs_modulus = {p['E_wall']}
poisson_ratio = {p['nu_wall']}

{inter}[pot]
diameter = {p['D']}
height = {p['H_pot']:.12g}
wall_material = "steel"
grid_material = "steel"

[particles]
material = "granule"
within_class = "number-log-uniform"
sieve = [
{chr(10).join(sieve)}
]

[pour]
zone_radius = {p['zone_radius']:.12g}
zone_bottom = {p['zone_bottom']:.12g}
zone_top = {p['zone_top']:.12g}
mass_rate = {mass_rate:.15g}
batch_interval = {p['steps_per_batch'] * p['dt']:.15g}
initial_velocity = {-p['v_insert']}
max_attempts = 200
target_count = {p['N']}

[settle]
min_time = {p['t_settle']}
max_time = {p['t_settle']}

[time_step]
fixed = {p['dt']:.15g}

[neighbor]
skin = {p['skin_smallest_diameters']}

[checks]
max_overlap_ratio = {p['max_overlap_ratio']}

[output]
vtp = false
"""


def lammps_batches(p, out):
    """The LAMMPS pour as data files, one per batch: sizes drawn by number fraction,
    placed coarsest first (as LIGGGHTS does), centres uniform in the slab (whole spheres
    inside), up to 200 tries against the particles already placed in the batch; the
    particles that do not fit wait for the next batch. The batch before has fallen out of the slab
    (a batch interval is the fall time of its height), so the slab is empty each time."""
    import numpy as np
    rng = np.random.default_rng(p["seed"])
    d = np.array([s["d"] for s in p["sizes"]])
    f = np.array([s["number_fraction"] for s in p["sizes"]])
    rz, zlo, zhi = p["zone_radius"], p["zone_bottom"], p["zone_top"]
    left, k, pending, counts = p["N"], 0, [], []
    while left > 0:
        k += 1
        want = min(p["per_batch"], left)
        draws = pending + list(rng.choice(len(d), size=want - len(pending), p=f / f.sum()))
        draws.sort()  # largest first (sizes are sorted coarsest first), as LIGGGHTS places a batch
        pending = []
        X = np.zeros((0, 3))
        Rr = np.zeros(0)
        for j, idx in enumerate(draws):
            r = 0.5 * d[idx]
            placed = False
            for _ in range(200):
                rho = (rz - r) * math.sqrt(rng.random())
                th = 2 * math.pi * rng.random()
                x = np.array([rho * math.cos(th), rho * math.sin(th), zlo + r + (zhi - zlo - 2 * r) * rng.random()])
                if not len(Rr) or (((X - x) ** 2).sum(axis=1) >= (Rr + r) ** 2).all():
                    placed = True
                    break
            if not placed:
                pending = list(draws[j:])
                break
            X = np.vstack([X, x])
            Rr = np.append(Rr, r)
        n = len(Rr)
        left -= n
        counts.append(n)
        bx, bz = p["D"] / 2 + p["d_max"], p["H_pot"] + p["d_max"]
        with open(os.path.join(out, f"lammps_batch_{k}.data"), "w") as fh:
            fh.write(f"batch {k} of the sinter pour\n\n{n} atoms\n1 atom types\n"
                     f"{-bx:.9g} {bx:.9g} xlo xhi\n{-bx:.9g} {bx:.9g} ylo yhi\n{-p['d_max']:.9g} {bz:.9g} zlo zhi\n\n"
                     "Atoms # sphere\n\n")
            for i in range(n):
                fh.write(f"{i + 1} 1 {2 * Rr[i]:.12e} {p['rho']} {X[i, 0]:.12e} {X[i, 1]:.12e} {X[i, 2]:.12e}\n")
            fh.write("\nVelocities\n\n")
            for i in range(n):
                fh.write(f"{i + 1} 0 0 {-p['v_insert']} 0 0 0\n")
    return counts


def lammps_in(p, nbatches):
    R, dmax = p["D"] / 2, p["d_max"]
    bx, bz = R + dmax, p["H_pot"] + dmax
    # one neighbour collection per sieve class (upper diameters, largest last)
    cuts = sorted({CLASSES[c][1] for c in range(len(CLASSES))})
    cuts[-1] = max(cuts[-1], dmax) * 1.000001
    damp_roll = 0.0
    common = (f"tangential mindlin {{kt}} {{xgt}} {p['mu']} damping tsuji "
              f"rolling sds {{kr}} {damp_roll} {p['mur']}")
    pp = common.format(kt=f"{p['kt_coeff_pp']:.12g}", xgt=f"{p['shear_damping_ratio_pp']:.12g}",
                       kr=f"{p['lammps_k_roll_pp']:.12g}")
    pw = common.format(kt=f"{p['kt_coeff_pw']:.12g}", xgt=f"{p['shear_damping_ratio_pw']:.12g}",
                       kr=f"{p['lammps_k_roll_pw']:.12g}")
    ein = f"{p['lammps_tsuji_coefficient']:.12g}"
    if p["lammps_neighbor"] == "multi":
        neigh = (f"neighbor        {p['skin']:.9g} multi\n"
                 f"neigh_modify    delay 0 every 1 check yes collection/interval {len(cuts)} "
                 f"{' '.join(f'{c:.9g}' for c in cuts)}\ncomm_modify     mode multi vel yes")
    else:
        neigh = f"neighbor        {p['skin']:.9g} bin\nneigh_modify    delay 0 every 1 check yes"
    return f"""# Three-engine sinter pour, LAMMPS side (written by sinter_peer_decks.py; see compare_peers_sinter.sh).
# Explicit contact coefficients (hertz k_n = 4/3 E*, mindlin k_t = 8 G*) rather than
# hertz/material, so that no mixing rule of the wall fix enters. The batches are data
# files placed by the generator (fix pour crowds its particles at the top of the slab).
units           si
atom_style      sphere
boundary        f f f
newton          off
comm_modify     vel yes
region          box block -{bx:.9g} {bx:.9g} -{bx:.9g} {bx:.9g} -{dmax:.9g} {bz:.9g} units box
create_box      1 box
{neigh}
pair_style      granular
pair_coeff      * * hertz {p['kn_coeff_pp']:.12g} {ein} {pp}
timestep        {p['dt']:.15g}
fix gravi all gravity {G_ACC} vector 0.0 0.0 -1.0
fix wbot all wall/gran granular hertz {p['kn_coeff_pw']:.12g} {ein} {pw} zplane 0.0 NULL
fix wcyl all wall/gran granular hertz {p['kn_coeff_pw']:.12g} {ein} {pw} zcylinder {R:.12g}
fix integr all nve/sphere
compute rke all erotate/sphere
thermo_style    custom step atoms ke c_rke cpu
thermo          {p['steps_per_batch']}
thermo_modify   lost warn norm no
variable b loop {nbatches}
label batch
read_data ${{dir}}/lammps_batch_${{b}}.data add append
print "BATCH step $(step) atoms $(count(all))"
run {p['steps_per_batch']} post no
next b
jump SELF batch
print "PHASE settling start"
run {p['steps_settle']}
print "RESULT N_inserted=$(count(all)) total_steps=$(step) dt={p['dt']:.9g}"
write_dump all custom final.dump id x y z radius modify sort id
"""


def liggghts_in(p):
    R, dmax = p["D"] / 2, p["d_max"]
    bx, bz = R + dmax, p["H_pot"] + dmax
    n = len(p["sizes"])
    seeds = primes_from(15485863, n + 2)
    tmpl = "\n".join(
        f"fix pts{k + 1} all particletemplate/sphere {seeds[k]} atom_type 1 density constant {p['rho']} "
        f"radius constant {0.5 * s['d']:.12e}" for k, s in enumerate(p["sizes"]))
    weights = " ".join(f"pts{k + 1} {s['number_fraction']:.15f}" for k, s in enumerate(p["sizes"]))
    prate = (p["per_batch"] + 1e-6) / (p["steps_per_batch"] * p["dt"])
    e, mu, mur = p["e"], p["mu"], p["mur"]
    model = "model hertz tangential history rolling_friction epsd2"
    return f"""# Three-engine sinter pour, LIGGGHTS side (written by sinter_peer_decks.py; see compare_peers_sinter.sh).
# Type 1: granules, type 2: steel walls and bottom.
atom_style      granular
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si
region          box block -{bx:.9g} {bx:.9g} -{bx:.9g} {bx:.9g} -{dmax:.9g} {bz:.9g} units box
create_box      2 box
neighbor        {p['skin']:.9g} bin
neigh_modify    delay 0
# the granules' E (1.05e5 Pa) is below LIGGGHTS' default floor of 5e6 Pa for SI units
soft_particles  yes
# and the steel walls' (2e11 Pa) above its ceiling of 1e9 Pa
hard_particles  yes
fix m1 all property/global youngsModulus peratomtype {p['E']} {p['E_wall']}
fix m2 all property/global poissonsRatio peratomtype {p['nu']} {p['nu_wall']}
fix m3 all property/global coefficientRestitution peratomtypepair 2 {e} {e} {e} {e}
fix m4 all property/global coefficientFriction peratomtypepair 2 {mu} {mu} {mu} {mu}
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 {mur} {mur} {mur} {mur}
pair_style      gran {model}
pair_coeff      * *
timestep        {p['dt']:.15g}
fix gravi all gravity {G_ACC} vector 0.0 0.0 -1.0
fix wbot all wall/gran {model} primitive type 2 zplane 0.0
fix wcyl all wall/gran {model} primitive type 2 zcylinder {R:.12g} 0.0 0.0
{tmpl}
fix pdd all particledistribution/discrete/numberbased {seeds[n]} {n} {weights}
region ins cylinder z 0.0 0.0 {p['zone_radius']:.12g} {p['zone_bottom']:.12g} {p['zone_top']:.12g} units box
fix ins all insert/rate/region seed {seeds[n + 1]} distributiontemplate pdd &
    nparticles {p['N']} particlerate {prate:.12g} insert_every {p['steps_per_batch']} &
    overlapcheck yes all_in yes maxattempt 200 vel constant 0.0 0.0 -{p['v_insert']} &
    region ins ntry_mc 100000
fix integr all nve/sphere
compute rke all erotate/sphere
thermo_style    custom step atoms ke c_rke cpu
thermo          {p['steps_per_batch']}
thermo_modify   lost warn norm no
run             {p['steps_insertion']}
unfix           ins
print "PHASE settling start"
run             {p['steps_settle']}
variable Nfinal equal atoms
variable stepsfinal equal step
print "RESULT N_inserted=${{Nfinal}} total_steps=${{stepsfinal}} dt={p['dt']:.9g}"
write_dump all custom final.dump id x y z radius modify sort id
"""
