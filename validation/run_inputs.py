#!/usr/bin/python3
"""Whether a `sinterbed run` folder that calibrate or predict left in its output folder may be
reused: only when it was made from the same inputs.

What defines a run is its recipe's text and the arguments beyond the output folder and the thread
count (a bed file, a velocity, a seed count). A file those inputs name (the bed of --bed-file, the
recipe's blend and material files) enters by its content, not its path: a bed packed again from
another recipe lands at the same path. The digest of all that is written beside the run folder
(NAME.inputs.json) before the run starts, so an interrupted run of the same inputs is resumed, and
a folder whose digest differs, or that has none (made before digests were kept), is removed and
run again, saying so: a folder of another recipe's runs must never stand in for this one's."""
import hashlib
import json
import os
import shutil
import tomllib

from .run_log import open_run_log

# The options whose value is a file that decides the result.
FILE_OPTIONS = ("--bed-file",)


def _file_digest(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _named_files(recipe_text):
    """The blend and material files a run recipe names that exist (a name of a built-in blend or
    material is in the text already)."""
    try:
        gran = tomllib.loads(recipe_text).get("granulation", {})
    except tomllib.TOMLDecodeError:
        return []
    return [v for v in (gran.get("blend"), gran.get("material")) if isinstance(v, str) and os.path.isfile(v)]


def run_digest(recipe_text, args=()):
    """Digest of what defines a run: the recipe's text, the arguments (a file option's value by its
    content) and the content of the files the recipe names."""
    h = hashlib.sha256()
    h.update(b"recipe\n" + recipe_text.encode())
    args = [str(x) for x in args]
    for k, x in enumerate(args):
        if k > 0 and args[k - 1] in FILE_OPTIONS and os.path.isfile(x):
            x = "file " + _file_digest(x)
        h.update(b"\narg " + x.encode())
    for path in _named_files(recipe_text):
        h.update(b"\nnamed file " + _file_digest(path).encode())
    return h.hexdigest()


def digest_path(folder):
    return os.path.normpath(folder) + ".inputs.json"


def stored_digest(folder):
    try:
        with open(digest_path(folder)) as f:
            return json.load(f).get("inputs_digest")
    except (OSError, ValueError, AttributeError):
        return None


def prepare_run(folder, digest, done, say=print):
    """What to do with a run folder for a run of inputs `digest`, as (state, note):
    "reuse" (`done` is in it, written from the same inputs), "resume" (the same inputs, unfinished:
    `sinterbed run` continues it), "new" (no folder) or "rerun" (a folder of other inputs, or of
    unknown ones, removed; note says so, and is also passed to `say`). Unless reused, the digest is
    written beside the folder before the run starts."""
    old = stored_digest(folder)
    if old == digest and os.path.exists(os.path.join(folder, done)):
        return "reuse", None
    state, note = ("resume" if old == digest else "new"), None
    if os.path.exists(folder) and old != digest:
        why = "without a record of its inputs" if old is None else "from other inputs"
        note = f"{folder} was made {why} (recipe or arguments differ): removed and run again"
        say(note)
        shutil.rmtree(folder)
        state = "rerun"
    os.makedirs(os.path.dirname(os.path.normpath(folder)) or ".", exist_ok=True)
    with open(digest_path(folder), "w") as f:
        json.dump(dict(inputs_digest=digest), f)
    return state, note


def open_log(path, args, state, note):
    """The log of a run prepared by prepare_run: added to when the run resumes, else begun afresh
    (with the note of why an earlier folder was discarded)."""
    log = open_run_log(path, args, append=(state == "resume"))
    if note:
        log.write(note + "\n")
        log.flush()
    return log
