"""Text-level mutations of a TOML input file, and which of them make the input impossible.

The file is scanned for value sites (`key = value`, inline-table entries, the numbers of a
one-line array) without a TOML library, so that comments and layout stay as the example has
them and a mutation can also break the syntax (duplicate keys, truncation, flipped bytes).

Each mutation returns (new bytes, Mutation). Mutation.must_refuse names why no program may
accept the result (a NaN, a negative diameter, 1e300, a key no reader knows, ...);
Mutation.must_accept is set for changes that keep the input valid (CRLF line ends, a comment,
an integral float written as an integer). Everything else only has to be handled cleanly.
"""
import random
import re
import dataclasses
from dataclasses import dataclass

# ---- what the fuzzer knows about the fields of each input kind ------------------------------

# Zero, a negative value and 1e-300 are impossible: sizes, densities, moduli, temperatures,
# rates, counts and step factors that a model divides by or needs strictly positive.
POSITIVE = {
    "run": {"diameter_mm", "bed_height_mm", "freeboard_mm", "coarse_graining", "young_modulus_pa",
            "pour_rate_kg_s", "drop_height_mm", "velocity_m_s", "cell_size_mm"},
    "pack": {"density", "youngs_modulus", "diameter", "height", "lower", "upper", "zone_radius",
             "zone_top", "mass_rate", "batch_interval", "max_attempts", "target_count",
             "target_height", "safety_rayleigh", "safety_contact", "skin", "max_overlap_ratio",
             "min_size_ratio", "overlap_of_radius", "check_interval"},
    "blend": {"top_size_mm", "apertures_mm"},
    "material": {"density_kg_m3", "young_modulus_pa", "range_mm", "pull_off_distance_mm",
                 "bridge_volume_mm3", "surface_tension_n_m"},
    "case": {"diameter_mm", "bed_height_mm", "cell_size_mm", "temperature_k", "particle_diameter_mm",
             "sphericity", "porosity", "suction_mm_h2o", "inner_square", "wall_grading", "ambient_pressure_pa",
             "density_kg_m3", "effective_viscosity_factor", "wall_porosity", "decay_length_mm", "samples_per_particle",
             "coupling_interval", "dem_time_per_exchange_s", "max_exchanges", "max_iterations",
             "pressure_drop_window", "write_interval", "end_time_s", "delta_t_s", "np"},
}
# A value of 1e-300 in these is below any physical scale (a cell or particle far below a
# micrometre, a density or modulus of nothing), so it is impossible though positive.
TINY_IMPOSSIBLE = {
    "run": {"diameter_mm", "bed_height_mm", "freeboard_mm", "young_modulus_pa", "drop_height_mm",
            "cell_size_mm", "pour_rate_kg_s"},
    "pack": {"density", "youngs_modulus", "diameter", "height", "lower", "upper", "zone_radius",
             "zone_top", "mass_rate", "batch_interval", "target_height", "safety_rayleigh",
             "safety_contact", "skin", "fixed", "check_interval"},
    "blend": {"top_size_mm", "apertures_mm"},
    "material": {"density_kg_m3", "young_modulus_pa"},
    # a freeboard or plenum of 0 is none; 1e-300 mm is a layer of cells no mesher can build
    "case": {"diameter_mm", "bed_height_mm", "freeboard_mm", "plenum_mm", "cell_size_mm",
             "axial_cell_size_mm", "temperature_k", "particle_diameter_mm", "ambient_pressure_pa", "density_kg_m3",
             "delta_t_s"},
}
# Fields that may be negative (a downward release speed).
NEGATIVE_OK = {"pack": {"initial_velocity"}}
# Whole numbers: 2.5 is impossible.
INTEGER = {"seed", "max_attempts", "target_count", "np", "max_iterations", "samples_per_particle",
           "coupling_start", "coupling_interval", "max_exchanges", "pressure_drop_window", "write_interval"}
# Free text: any string is allowed, so "bogus" or "" need not be refused.
FREE_TEXT = {
    "run": set(),
    "pack": set(),
    "blend": {"name", "description"},
    "material": {"name", "description"},
    "case": {"bed_file", "checkpoint_file"},
}
# The largest whole number a reader may take (a pack recipe's seed is any 64-bit integer).
HUGE_INT_OK = {"pack": {"seed"}}
# Empty files that are valid: a case recipe's every entry has a default.
EMPTY_OK = {"case"}


# Keys the examples leave out (their defaults apply), with a valid value: added with that
# value or with one of the number or string mutations. {kind: [(table, key, value)]}
OPTIONAL = {
    "run": [("granulation", "coarse_graining", "2.0"), ("granulation", "within_class", '"mass-log-uniform"'),
            ("pot", "freeboard_mm", "100"), ("dem", "young_modulus_pa", "2e5"), ("dem", "force_fraction", "0.2"),
            ("dem", "adhesion_range_mm", "0.1"), ("dem", "wall_friction", "0.5"),
            ("dem", "settle_fast_mass_fraction", "0.001"), ("dem", "normal_law", '"hertz"'),
            ("dem", "embed_fines", "false"), ("dem", "pour_rate_kg_s", "1.0"), ("dem", "drop_height_mm", "60"),
            ("dem", "settle_time_s", "0.2"), ("flow", "cell_size_mm", "5")],
    "pack": [("materials", "liquid_fraction", "0.0"), ("pot", "top_plane", "true"),
             ("pour", "target_mass", "0.01"), ("pour", "follow_gap", "0.005"),
             ("settle", "kinetic_energy_per_particle", "1e-9"), ("settle", "max_speed", "0.01"),
             ("settle", "fast_mass_fraction", "0.001"), ("settle", "check_interval", "0.01"),
             ("time_step", "safety_contact", "0.1"), ("time_step", "fixed", "1e-5"),
             ("time_step", "impact_speed", "2.0"), ("output", "checkpoint_interval", "0.05"),
             ("output", "snapshot_interval", "0.0"), ("checks", "max_overlap_ratio", "0.3"),
             ("checks", "max_speed", "50"), ("embedding", "enabled", "true"),
             ("embedding", "min_size_ratio", "4.0"), ("embedding", "overlap_of_radius", "0.2"),
             ("interactions", "rolling_friction", "0.1")],
    "case": [("mesh", "axial_cell_size_mm", "5"), ("mesh", "inner_square", "0.45"), ("mesh", "wall_grading", "1.5"),
             ("flow", "ambient_pressure_pa", "101325"), ("flow", "density_model", '"constant"'), ("flow", "density_kg_m3", "1.2"),
             ("flow", "effective_viscosity_factor", "1.0"), ("bed", "wall_porosity", "0.6"),
             ("bed", "decay_length_mm", "1.5"), ("bed", "end_cells", '"cellMean"'), ("bed", "switching", '"blended"'),
             ("bed", "smoothing_width", "1.0"), ("bed", "samples_per_particle", "64"),
             ("bed", "coupling", '"one-way"'), ("bed", "coupling_start", "50"),
             ("bed", "coupling_interval", "10"),
             ("bed", "dem_time_per_exchange_s", "0.01"), ("bed", "settled_displacement", "0.001"),
             ("bed", "max_exchanges", "200"), ("solver", "max_iterations", "3000"),
             ("solver", "pressure_drop_tolerance", "1e-4"), ("solver", "pressure_drop_window", "50"),
             ("solver", "residual_tolerance", "1e-5"), ("solver", "write_interval", "500"),
             ("solver", "end_time_s", "0.5"), ("solver", "delta_t_s", "0.001")],
}


@dataclass
class Site:
    start: int  # offset of the value in the text
    end: int
    key: str
    table: str
    vtype: str  # number, string, bool, array, table
    element: int = -1  # index inside a one-line array, or -1 for the whole value
    line_start: int = 0
    line_end: int = 0

    @property
    def name(self):
        where = f"{self.table}." if self.table else ""
        return f"{where}{self.key}" + (f"[{self.element}]" if self.element >= 0 else "")


@dataclass
class Mutation:
    op: str
    field: str = "-"
    detail: str = ""
    must_refuse: str = ""  # why, when the result is impossible
    must_accept: bool = False
    parts: list = dataclasses.field(default_factory=list)

    def describe(self):
        text = f"{self.op} {self.field}"
        if self.detail:
            text += f" -> {self.detail}"
        return text


# ---- scanning ---------------------------------------------------------------------------------

_KEY = re.compile(r"([A-Za-z_][A-Za-z0-9_-]*)\s*=\s*")
_NUMBER = re.compile(r"[-+]?(?:inf|nan|\d[\d_]*(?:\.\d[\d_]*)?(?:[eE][-+]?\d+)?)")
_HEADER = re.compile(r"^\s*\[\[?\s*([A-Za-z0-9_.\-]+)\s*\]\]?\s*(?:#.*)?$")


def _mask_strings(line):
    """The line with string contents and comments blanked out (same length), so that key and
    number patterns only see TOML syntax."""
    out, i, quote = [], 0, None
    while i < len(line):
        c = line[i]
        if quote:
            if c == "\\" and quote == '"' and i + 1 < len(line):
                out.append("xx")
                i += 2
                continue
            out.append(c if c == quote else "x")
            if c == quote:
                quote = None
        elif c in "\"'":
            quote = c
            out.append(c)
        elif c == "#":
            out.append(" " * (len(line) - i))
            break
        else:
            out.append(c)
        i += 1
    return "".join(out)[: len(line)]


def _value_end(masked, i):
    """End offset of the value starting at masked[i], or -1 when it does not end on this line."""
    if i >= len(masked):
        return -1
    c = masked[i]
    if c in "\"'":
        j = masked.find(c, i + 1)
        return j + 1 if j >= 0 else -1
    if c in "[{":
        close = "]" if c == "[" else "}"
        depth = 0
        for j in range(i, len(masked)):
            if masked[j] == c:
                depth += 1
            elif masked[j] == close:
                depth -= 1
                if depth == 0:
                    return j + 1
        return -1
    m = re.compile(r"true|false").match(masked, i) or _NUMBER.match(masked, i)
    return m.end() if m else -1


def scan(text):
    sites, table, offset = [], "", 0
    for line in text.splitlines(keepends=True):
        body = line.rstrip("\r\n")
        header = _HEADER.match(body)
        if header and "=" not in _mask_strings(body):
            table = header.group(1)
            offset += len(line)
            continue
        masked = _mask_strings(body)
        for m in _KEY.finditer(masked):
            i = m.end()
            end = _value_end(masked, i)
            if end < 0:
                continue
            c = masked[i]
            vtype = ("string" if c in "\"'" else "array" if c == "[" else "table" if c == "{" else
                     "bool" if masked.startswith(("true", "false"), i) else "number")
            sites.append(Site(offset + i, offset + end, m.group(1), table, vtype,
                              line_start=offset, line_end=offset + len(body)))
            if vtype == "array" and "{" not in masked[i:end]:
                for k, n in enumerate(_NUMBER.finditer(masked, i + 1, end - 1)):
                    sites.append(Site(offset + n.start(), offset + n.end(), m.group(1), table,
                                      "number", element=k, line_start=offset,
                                      line_end=offset + len(body)))
        offset += len(line)
    return sites


# ---- value mutations ----------------------------------------------------------------------------

def _number_ops(kind, site):
    """(op name, replacement text, why impossible or "") for a number site."""
    key = site.key
    positive = key in POSITIVE.get(kind, set())
    negative_ok = key in NEGATIVE_OK.get(kind, set())
    ops = [
        ("zero", "0", "zero where only a positive value is possible" if positive else ""),
        ("minus_one", "-1", "" if negative_ok else "a negative value of a quantity that cannot be negative"),
        ("huge", "1e300", "1e300 is beyond any physical or countable quantity"),
        ("minus_huge", "-1e300", "-1e300 is beyond any physical quantity"),
        ("nan", "nan", "NaN is not a value"),
        ("inf", "inf", "an infinite value"),
        ("minus_inf", "-inf", "an infinite value"),
        ("tiny", "1e-300", "1e-300 is below any physical scale" if key in TINY_IMPOSSIBLE.get(kind, set()) else ""),
        ("huge_int", "9223372036854775807",
         "" if key in HUGE_INT_OK.get(kind, set()) else "9.2e18 is beyond any physical or countable quantity"),
        ("int_overflow", "99999999999999999999", "an integer TOML cannot hold (a syntax error)"),
        ("half", "2.5", "a fraction where a whole number goes" if key in INTEGER else ""),
        ("string", '"12"', "a string where a number goes"),
        ("bool", "true", "a boolean where a number goes"),
    ]
    if site.element < 0:
        ops += [("array", "[1, 2]", "an array where a number goes"),
                ("table", "{ a = 1 }", "a table where a number goes")]
    return ops


def _scaled(text, rng):
    """The number times a factor (orders of magnitude or a small step): valid or not, no crash."""
    try:
        value = float(text.replace("_", ""))
    except ValueError:
        return None
    factor = rng.choice([1e-6, 1e-3, 0.1, 0.5, 0.99, 1.01, 2.0, 10.0, 1e3, 1e6])
    return repr(value * factor)


def value_ops(kind, text, site):
    """Every fixed mutation of a site: [(op, replacement, why impossible or "")]."""
    old = text[site.start:site.end]
    if site.vtype == "number":
        return _number_ops(kind, site)
    if site.vtype == "string":
        free = site.key in FREE_TEXT.get(kind, set())
        return [
            ("bogus", '"bogus"', "" if free else "a word that names no allowed choice"),
            ("empty", '""', "" if free else "an empty name or choice"),
            ("long", '"' + "x" * 100 * 1024 + '"', "" if free else "a 100 KiB word that names no allowed choice"),
            ("unicode", '"\u00e9t\u00e9 \u2713 \u6f22\u5b57"', "" if free else "a word that names no allowed choice"),
            ("nul", '"a\\u0000b"', "" if free else "a word with a NUL character"),
            ("control", '"a\\u001b[31mred"', "" if free else "a word with a terminal escape"),
            ("path", '"../../../../etc/passwd"', "" if free else "a path that names no allowed choice"),
            ("number", "12", "a number where a string goes"),
            ("array", '["a"]', "an array where a string goes"),
        ]
    if site.vtype == "bool":
        return [("number", "1", "a number where true or false goes"),
                ("string", '"true"', "a string where true or false goes"),
                ("flip", "false" if old == "true" else "true", "")]
    if site.vtype == "array":
        ops = [("scalar", "5", "a number where an array goes"),
               ("string", '"a"', "a string where an array goes"),
               ("empty_array", "[]", ""),
               ("nested", "[[1, 2], [3]]", "an array of arrays where an array of values goes")]
        inner = old[1:-1].rsplit(",", 1)
        if len(inner) == 2:
            ops.append(("drop_last", "[" + inner[0] + "]", ""))
            ops.append(("repeat", "[" + old[1:-1] + ", " + old[1:-1] + "]", ""))
        return ops
    return [("scalar", "5", "a number where a table goes"), ("empty_table", "{}", ""),
            ("string", '"a"', "a string where a table goes")]


def _shown(new):
    return new[:40] + ("..." if len(new) > 40 else "")


def value_mutation(kind, text, site, rng, op=None):
    """A mutation of one site: the fixed one named op, or one drawn by rng."""
    if op is not None:
        for name, new, why in value_ops(kind, text, site):
            if name == op:
                return new, Mutation(name, site.name, _shown(new), must_refuse=why)
        raise KeyError(op)
    old = text[site.start:site.end]
    if site.vtype == "number":
        ops = _number_ops(kind, site)
        pick = rng.random()
        if pick < 0.12:
            new = _scaled(old, rng)
            if new is not None:
                return new, Mutation("scale", site.name, new)
        if pick < 0.2 and re.fullmatch(r"[-+]?\d+", old) and site.key not in INTEGER:
            return old + ".0", Mutation("int_as_float", site.name, old + ".0", must_accept=True)
        if pick < 0.24 and re.fullmatch(r"[-+]?\d+\.0+", old) and site.key not in INTEGER:
            new = old.split(".")[0]
            return new, Mutation("float_as_int", site.name, new, must_accept=True)
        op, new, why = rng.choice(ops)
        return new, Mutation(op, site.name, new, must_refuse=why)
    op, new, why = rng.choice(value_ops(kind, text, site))
    return new, Mutation(op, site.name, _shown(new), must_refuse=why)


def _splice(text, edits):
    for start, end, new in sorted(edits, reverse=True):
        text = text[:start] + new + text[end:]
    return text


# ---- structural mutations ----------------------------------------------------------------------

def _headers(text):
    found, offset = [], 0
    for line in text.splitlines(keepends=True):
        m = _HEADER.match(line.rstrip("\r\n"))
        if m and "=" not in _mask_strings(line):
            found.append((offset, offset + len(line), line.strip().startswith("[["), m.group(1)))
        offset += len(line)
    return found


def _insert_key(text, table, line):
    for start, end, _, name in _headers(text):
        if name == table:
            return text[:end] + line + text[end:]
    return text + ("" if text.endswith("\n") else "\n") + f"[{table}]\n" + line


def add_key(kind, text, rng, choice=None, op=None):
    """One of the keys the example leaves out (choice: (table, key, valid value)), with its valid
    value (op "valid") or a mutation of it (op: a value_ops name; None: drawn)."""
    if choice is None:
        present = {(s.table, s.key) for s in scan(text)}
        choices = [o for o in OPTIONAL.get(kind, []) if (o[0], o[1]) not in present]
        if not choices:
            return None
        choice = rng.choice(choices)
        op = "valid" if rng.random() < 0.3 else None
    table, key, valid = choice
    if op == "valid":
        value, m = valid, Mutation("add_key", f"{table}.{key}", valid)
    else:
        fake = _fake_site(table, key, valid)
        value, m = value_mutation(kind, valid, fake, rng, op)
        m.op, m.field = "add_key_" + m.op, f"{table}.{key}"
    return _insert_key(text, table, f"{key} = {value}\n").encode(), m


def _fake_site(table, key, valid):
    vtype = "string" if valid.startswith('"') else "bool" if valid in ("true", "false") else "number"
    return Site(0, len(valid), key, table, vtype)


def missing_optional(kind, text):
    present = {(s.table, s.key) for s in scan(text)}
    return [o for o in OPTIONAL.get(kind, []) if (o[0], o[1]) not in present]


# Structural mutations; each takes (kind, text, sites, rng, arg) where arg picks the site or
# table (None: drawn), and returns (bytes, Mutation) or None where it does not apply.

def _delete_key(kind, text, sites, rng, s=None):
    whole = [x for x in sites if x.element < 0]
    if not whole:
        return None
    s = s or rng.choice(whole)
    line = text[s.line_start:s.line_end]
    if line.lstrip().startswith(s.key):  # the whole line
        new = text[:s.line_start] + text[s.line_end:].lstrip("\r\n")
    else:  # an entry of an inline table
        key_at = text.rfind(s.key, s.line_start, s.start)
        end = s.end
        rest = text[end:s.line_end]
        end += len(rest) - len(rest.lstrip(" ,"))
        new = text[:key_at] + text[end:]
    return new.encode(), Mutation("delete_key", s.name)


def _key_lines(text, sites):
    return [x for x in sites if x.element < 0 and text[x.line_start:x.line_end].lstrip().startswith(x.key)]


def _duplicate_key(kind, text, sites, rng, s=None):
    lines = _key_lines(text, sites)
    if not lines:
        return None
    s = s or rng.choice(lines)
    new = text[:s.line_end] + "\n" + text[s.line_start:s.line_end] + text[s.line_end:]
    return new.encode(), Mutation("duplicate_key", s.name, must_refuse="a key given twice (not valid TOML)")


def _unknown_key(kind, text, sites, rng, header=None):
    headers = _headers(text)
    if header is None and headers and rng.random() < 0.8:
        header = rng.choice(headers)
    if header:
        new = text[:header[1]] + "bogus_key = 1\n" + text[header[1]:]
        return new.encode(), Mutation("unknown_key", f"{header[3]}.bogus_key", must_refuse="a key no reader knows")
    return ("bogus_key = 1\n" + text).encode(), Mutation("unknown_key", "bogus_key",
                                                         must_refuse="a key no reader knows")


def _unknown_table(kind, text, sites, rng, arg=None):
    return (text + "\n[bogus_table]\nx = 1\n").encode(), Mutation(
        "unknown_table", "bogus_table", must_refuse="a table no reader knows")


def _table_block(text, k):
    headers = _headers(text)
    start = headers[k][0]
    end = headers[k + 1][0] if k + 1 < len(headers) else len(text)
    return headers[k], start, end


def _drop_table(kind, text, sites, rng, k=None):
    headers = _headers(text)
    if not headers:
        return None
    k = rng.randrange(len(headers)) if k is None else k
    header, start, end = _table_block(text, k)
    return (text[:start] + text[end:]).encode(), Mutation("drop_table", header[3])


def _duplicate_table(kind, text, sites, rng, k=None):
    headers = [i for i, h in enumerate(_headers(text)) if not h[2]]  # [[array]] twice is another entry
    if not headers:
        return None
    k = rng.choice(headers) if k is None else k
    header, start, end = _table_block(text, k)
    block = text[start:end]
    new = text[:end] + ("\n" if not block.endswith("\n") else "") + block + text[end:]
    return new.encode(), Mutation("duplicate_table", header[3], must_refuse="a table defined twice (not valid TOML)")


def _truncate(kind, text, sites, rng, arg=None):
    data = text.encode()
    cut = rng.randrange(len(data))
    return data[:cut], Mutation("truncate", "-", f"at byte {cut} of {len(data)}")


def _flip_bytes(kind, text, sites, rng, arg=None):
    b = bytearray(text.encode())
    where = []
    for _ in range(rng.randint(1, 6)):
        i = rng.randrange(len(b))
        b[i] = rng.randrange(256)
        where.append(i)
    return bytes(b), Mutation("flip_bytes", "-", f"bytes {sorted(where)}")


def _empty(kind, text, sites, rng, arg=None):
    return b"", Mutation("empty", "-", must_refuse="" if kind in EMPTY_OK else "an empty file")


def _garbage(kind, text, sites, rng, arg=None):
    junk = bytes(rng.randrange(256) for _ in range(rng.randint(16, 512)))
    return b"\xff\x00" + junk, Mutation("garbage", "-", f"{len(junk) + 2} random bytes",
                                        must_refuse="random bytes (not UTF-8, not TOML)")


def _crlf(kind, text, sites, rng, arg=None):
    return text.replace("\r\n", "\n").replace("\n", "\r\n").encode(), Mutation("crlf", "-", must_accept=True)


def _comment(kind, text, sites, rng, arg=None):
    lines = text.split("\n")
    i = rng.randrange(len(lines) + 1)
    lines.insert(i, "# a comment \u00e9\u2713 = [not a key]")
    return "\n".join(lines).encode(), Mutation("comment", "-", f"before line {i + 1}", must_accept=True)


def _whitespace(kind, text, sites, rng, arg=None):
    new = re.sub(r"(?m)^([A-Za-z_][A-Za-z0-9_]*) = ", r"  \1   =\t ", text)
    return new.encode(), Mutation("whitespace", "-", must_accept=True)


STRUCTURAL = {"delete_key": _delete_key, "duplicate_key": _duplicate_key, "unknown_key": _unknown_key,
              "unknown_table": _unknown_table, "drop_table": _drop_table, "duplicate_table": _duplicate_table,
              "truncate": _truncate, "flip_bytes": _flip_bytes, "empty": _empty, "garbage": _garbage,
              "crlf": _crlf, "comment": _comment, "whitespace": _whitespace}


def structural_mutation(kind, text, sites, rng):
    op = rng.choice(sorted(STRUCTURAL))
    return STRUCTURAL[op](kind, text, sites, rng) or value_mutations(kind, text, sites, rng, 1)


def value_mutations(kind, text, sites, rng, count):
    """count value changes at different sites (one site's element and the whole array excluded)."""
    chosen, used = [], []
    candidates = sites[:]
    rng.shuffle(candidates)
    for s in candidates:
        if len(chosen) == count:
            break
        if any(not (s.end <= u.start or s.start >= u.end) for u in used):
            continue
        chosen.append(s)
        used.append(s)
    edits, parts = [], []
    for s in chosen:
        new, m = value_mutation(kind, text, s, rng)
        edits.append((s.start, s.end, new))
        parts.append(m)
    result = _splice(text, edits).encode()
    if len(parts) == 1:
        return result, parts[0]
    why = "; ".join(f"{p.field}: {p.must_refuse}" for p in parts if p.must_refuse)
    return result, Mutation("multi", ",".join(p.field for p in parts),
                            "; ".join(p.describe() for p in parts), must_refuse=why, parts=parts)


def mutate(kind, text, rng):
    sites = scan(text)
    r = rng.random()
    if r < 0.2 and OPTIONAL.get(kind):
        added = add_key(kind, text, rng)
        if added:
            return added
        r = rng.random()
    if r < 0.55 and sites:
        return value_mutations(kind, text, sites, rng, 1)
    if r < 0.7 and len(sites) > 1:
        return value_mutations(kind, text, sites, rng, rng.randint(2, 3))
    return structural_mutation(kind, text, sites, rng)


def sweep(kind, text):
    """Every fixed mutation of the example, each as a function of a generator (for the parts
    drawn at random: a truncation point, flipped bytes): every value mutation of every site and
    of every key the example leaves out, and the structural ones for every key and table, the
    byte-level ones three times each."""
    sites, plans = scan(text), []
    for s in sites:
        for op, _, _ in value_ops(kind, text, s):
            plans.append(lambda rng, s=s, op=op: _one(kind, text, s, rng, op))
    for choice in missing_optional(kind, text):
        plans.append(lambda rng, c=choice: add_key(kind, text, rng, c, "valid"))
        for op, _, _ in value_ops(kind, choice[2], _fake_site(*choice)):
            plans.append(lambda rng, c=choice, op=op: add_key(kind, text, rng, c, op))
    for s in [x for x in sites if x.element < 0]:
        plans.append(lambda rng, s=s: _delete_key(kind, text, sites, rng, s))
    for s in _key_lines(text, sites):
        plans.append(lambda rng, s=s: _duplicate_key(kind, text, sites, rng, s))
    headers = _headers(text)
    for k, h in enumerate(headers):
        plans.append(lambda rng, h=h: _unknown_key(kind, text, sites, rng, h))
        plans.append(lambda rng, k=k: _drop_table(kind, text, sites, rng, k))
        if not h[2]:
            plans.append(lambda rng, k=k: _duplicate_table(kind, text, sites, rng, k))
    for op in ("unknown_table", "empty", "crlf", "whitespace"):
        plans.append(lambda rng, op=op: STRUCTURAL[op](kind, text, sites, rng))
    for op in ("truncate", "flip_bytes", "garbage", "comment"):
        plans += [lambda rng, op=op: STRUCTURAL[op](kind, text, sites, rng)] * 3
    return plans


def _one(kind, text, site, rng, op):
    new, m = value_mutation(kind, text, site, rng, op)
    return _splice(text, [(site.start, site.end, new)]).encode(), m
