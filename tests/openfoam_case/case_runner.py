"""What the case tests share: the tools' environment and a runner that writes a case with
`sinterbed case`, edits its dictionaries and runs its Allrun."""
import json
import os
import shutil
import subprocess


def tool_env(sinterbed):
    """The environment a user sources before running a case by hand: the solver and its
    library of the build that holds `sinterbed` (bin/ and lib/ beside each other)."""
    tools = os.path.dirname(os.path.dirname(os.path.abspath(sinterbed)))
    env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))
    env["PATH"] = os.path.join(tools, "bin") + os.pathsep + env.get("PATH", "")
    env["LD_LIBRARY_PATH"] = os.path.join(tools, "lib") + os.pathsep + env.get("LD_LIBRARY_PATH", "")
    return env


class CaseRunner:
    def __init__(self, sinterbed, workdir):
        self.sinterbed = sinterbed
        self.workdir = workdir
        self.env = tool_env(sinterbed)
        os.makedirs(workdir, exist_ok=True)

    def case(self, name, *args):
        path = os.path.join(self.workdir, name)
        shutil.rmtree(path, ignore_errors=True)
        subprocess.run([self.sinterbed, "case", "-o", path, *map(str, args)], check=True,
                       stdout=subprocess.DEVNULL)
        return path

    def set_entry(self, path, dictionary, entry, value):
        subprocess.run(["foamDictionary", "-entry", entry, "-set", str(value),
                        os.path.join(path, dictionary)], check=True, stdout=subprocess.DEVNULL, env=self.env)

    def run(self, path, np=1, expect_fail=False):
        """Allrun on np ranks: the summary it wrote, or with expect_fail its completed process."""
        res = subprocess.run([os.path.join(path, "Allrun"), str(np)], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, env=self.env)
        if expect_fail:
            return res
        assert res.returncode == 0, f"{path}/Allrun exited {res.returncode}:\n{res.stdout[-3000:]}"
        with open(os.path.join(path, "postProcessing/potGrate/summary.json")) as f:
            return json.load(f)
