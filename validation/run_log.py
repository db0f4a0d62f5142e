"""The log of one sinterbed call that may be a resumed one."""
import datetime


def open_run_log(path, args, append):
    """Open the log of `sinterbed ARGS`. append: a resumed call (`sinterbed run` and `pack --resume`
    continue from the checkpoint in their folder) adds to the earlier part's lines, under a line
    saying when and how it was resumed, instead of replacing them."""
    f = open(path, "a" if append else "w")
    if append and f.tell() > 0:
        f.write(f"\n=== resumed {datetime.datetime.now().isoformat(timespec='seconds')}: "
                f"sinterbed {' '.join(map(str, args))}\n")
        f.flush()
    return f
