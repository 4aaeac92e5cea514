#!/usr/bin/env python3
"""Runs the hostile-input corpus (corpus.tsv) against the swarmsense binary.

Usage: run_corpus.py SWARMSENSE_BINARY SOURCE_DIR [CASE_ID_REGEX]

Each row of corpus.tsv is one hostile input: how to make it, the command line, the exit code
and a regular expression the error must match. Every case also checks, whatever its row says:
  - no internal text reaches the user (std:: exception names, yaml-cpp, stod, a traceback);
  - the error is short (at most 3 lines and 600 characters);
  - nothing was written: every file in the case's folder (inputs, copied run and campaign
    folders) is byte-identical afterwards, and the output path {out} does not exist;
  - it ends within the time limit (a FIFO or /dev/zero must not hang or eat memory).
Cases that must succeed (exit 0) skip the "nothing written" check.
"""
import csv
import os
import re
import resource
import shutil
import signal
import stat
import subprocess
import sys
import tempfile

TIMEOUT_S = 15
MEMORY_LIMIT = 3 << 30  # address space per case: a read of /dev/zero must fail, not swap
INTERNAL = re.compile(r"vector::|basic_string|bad_alloc|std::|stod|stoi|stol|yaml-cpp|"
                      r"operator\[\]|Traceback|terminate called|Segmentation|Aborted|"
                      r"_M_|what\(\)|bad file")
SENTINEL = "HOSTILE-SENTINEL"

TINY_OVERRIDES = {  # a valid config that evolves in well under a second
    "threads: 0": "threads: 1",
    "population: 100": "population: 6\n  elites: 1  # the GA's\n  mutation_rate: 0.1\n  mutation_sd: 1.0",
    "generations: 1000": "generations: 2",
    "samples: 10": "samples: 1",
    "steps: 3000": "steps: 20",
}


def fnv1a(text: bytes) -> str:
    """The checkpoint's checksum (src/evolution/checkpoint.cc)."""
    h = 1469598103934665603
    for c in text:
        h = ((h ^ c) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h


def resign(checkpoint: str) -> str:
    """A checkpoint's text with its checksum recomputed (a forgery that passes the check)."""
    body = checkpoint[: checkpoint.rfind("checksum ")]
    return body + "checksum " + fnv1a(body.encode()) + "\n"


def unescape(text: str) -> str:
    return text.replace("\\n", "\n").replace("\\t", "\t").replace("\\\\", "\\")


def limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def run(binary, args, cwd, timeout=TIMEOUT_S):
    proc = subprocess.Popen([binary] + args, cwd=cwd, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            preexec_fn=limit_memory, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return None, "", "timed out"
    return proc.returncode, out.decode(errors="replace"), err.decode(errors="replace")


class Fixtures:
    """The valid things hostile cases start from: a tiny config, a finished run, a campaign."""

    def __init__(self, binary, source, root):
        self.binary, self.source, self.root = binary, source, root
        self.tiny_text = self._tiny_config()
        self.tiny = os.path.join(root, "tiny.yaml")
        with open(self.tiny, "w") as f:
            f.write(self.tiny_text)
        self.run = os.path.join(root, "run")
        self._check(["evolve", self.tiny, "--out", self.run], "the tiny run")
        self._check(["evaluate", self.run, "--samples", "2", "--threads", "1"], "its evaluation")
        self.campaign_text = self._tiny_campaign()
        self.campaign_file = os.path.join(root, "tiny_campaign.yaml")
        with open(self.campaign_file, "w") as f:
            f.write(self.campaign_text)
        self.campaign = os.path.join(root, "campaign")
        self._check(["campaign", self.campaign_file, "--out", self.campaign, "--threads", "1"],
                    "the tiny campaign")

    def _tiny_config(self):
        with open(os.path.join(self.source, "configs/foraging/dynamic.yaml")) as f:
            text = f.read()
        for old, new in TINY_OVERRIDES.items():
            assert old in text, old
            text = text.replace(old, new, 1)
        return text

    def _tiny_campaign(self):
        return ("seed: 1\nruns: 1\nsamples: 2\n"
                "overrides:\n  evolution.population: 6\n  evolution.elites: 1\n"
                "  evolution.generations: 2\n  evolution.samples: 1\n  trial.steps: 20\n"
                "setups:\n  dynamic:\n    config: configs/foraging/dynamic.yaml\n"
                "video: {seconds: 1, speed: 10, size: 64x48, fps: 5}\n")

    def _check(self, args, what):
        code, out, err = run(self.binary, args, self.root, timeout=600)
        if code != 0:
            sys.exit("fixture %s failed (exit %s): %s %s" % (what, code, out, err))


def make_input(spec, case_dir, fx):
    """Creates the case's input {in} (and copies of the run and campaign) from its spec."""
    path = os.path.join(case_dir, "in")
    kind, _, arg = spec.partition(":")
    if kind == "none":
        return None
    if kind == "text":
        write(path + ".yaml", unescape(arg))
        return path + ".yaml"
    if kind == "tiny":  # the tiny config with replacements "a=>b;;c=>d"
        text = fx.tiny_text
        for pair in arg.split(";;"):
            old, new = pair.split("=>")
            old, new = unescape(old), unescape(new)
            if old not in text:
                raise ValueError("'%s' not in the tiny config" % old)
            text = text.replace(old, new, 1)
        write(path + ".yaml", text)
        return path + ".yaml"
    if kind == "append":
        write(path + ".yaml", fx.tiny_text + unescape(arg))
        return path + ".yaml"
    if kind == "campaign":  # the tiny campaign with replacements
        text = fx.campaign_text
        for pair in arg.split(";;"):
            old, new = pair.split("=>")
            text = text.replace(unescape(old), unescape(new), 1) if old else text + unescape(new)
        write(path + ".yaml", text)
        return path + ".yaml"
    if kind == "special":
        return make_special(arg, path)
    if kind == "model":  # the tiny config with its robot model replaced
        model = path + ".xml"
        if arg.startswith("special:"):
            make_special(arg[8:], model)
        else:
            with open(os.path.join(fx.source, "models/foraging_robot_kinematic.xml")) as f:
                text = f.read()
            old, new = arg.split("=>")
            if unescape(old) not in text:
                raise ValueError("'%s' not in the robot model" % old)
            write(model, text.replace(unescape(old), unescape(new), 1))
        write(path + ".yaml", fx.tiny_text.replace("robot:\n", "robot:\n  kinematic_model: %s\n" % model, 1))
        return path + ".yaml"
    if kind == "run":  # a copy of the finished run, damaged
        copy = os.path.join(case_dir, "run")
        shutil.copytree(fx.run, copy, symlinks=True)
        damage(copy, arg)
        return copy
    if kind == "cdir":  # a copy of the finished campaign, damaged
        copy = os.path.join(case_dir, "campaign")
        shutil.copytree(fx.campaign, copy, symlinks=True)
        damage(copy, arg)
        return copy
    raise ValueError("unknown input kind " + kind)


def make_special(what, path):
    if what == "fifo":
        os.mkfifo(path)
    elif what == "dir":
        os.mkdir(path)
    elif what == "devzero":
        os.symlink("/dev/zero", path)
    elif what == "devnull":
        os.symlink("/dev/null", path)
    elif what == "dangling":
        os.symlink(os.path.join(os.path.dirname(path), "nowhere"), path)
    elif what == "file":
        write(path, "not a folder\n")
    elif what == "empty":
        write(path, "")
    elif what == "binary":
        with open(path, "wb") as f:
            f.write(bytes(range(256)) * 64)
    elif what == "bigscalar":  # a 50 MB scalar
        write(path, "scenario: " + "x" * (50 << 20) + "\n")
    elif what == "bigfile":  # a 200 MB config of comments
        with open(path, "w") as f:
            line = "# " + "y" * 1000 + "\n"
            for _ in range(200 << 10):
                f.write(line)
    elif what == "deepnest":
        write(path, "scenario: " + "[" * 100000 + "\n")
    elif what == "deepmap":
        write(path, "".join("  " * i + "k%d:\n" % i for i in range(5000)))
    else:
        raise ValueError("unknown special " + what)
    return path


def damage(folder, spec):
    """Applies "file=action" damages separated by ';;' to a copied run or campaign folder."""
    for item in spec.split(";;"):
        if not item:
            continue
        name, _, action = item.partition("=")
        target = os.path.join(folder, name)
        if action == "rm":
            os.remove(target) if os.path.isfile(target) else shutil.rmtree(target)
        elif action == "empty":
            write(target, "")
        elif action == "flip":  # flip one byte in the middle
            data = bytearray(open(target, "rb").read())
            data[len(data) // 2] ^= 0x20
            open(target, "wb").write(bytes(data))
        elif action == "truncate":
            data = open(target, "rb").read()
            open(target, "wb").write(data[: len(data) // 2])
        elif action.startswith("text:"):
            write(target, unescape(action[5:]))
        elif action.startswith("sub:"):  # sub:old=>new (first occurrence), checksum kept
            old, new = action[4:].split("=>")
            text = open(target).read()
            if unescape(old) not in text:
                raise ValueError("'%s' not in %s" % (old, name))
            write(target, text.replace(unescape(old), unescape(new), 1))
        elif action.startswith("forge:"):  # like sub, then the checksum recomputed
            old, new = action[6:].split("=>")
            text = open(target).read()
            if unescape(old) not in text:
                raise ValueError("'%s' not in %s" % (old, name))
            write(target, resign(text.replace(unescape(old), unescape(new), 1)))
        elif action.startswith("copy:"):  # another file of the same folder
            shutil.copy(os.path.join(folder, action[5:]), target)
        else:
            raise ValueError("unknown damage " + action)


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def snapshot(folder):
    """Every entry below `folder`: its kind and, for regular files, its bytes."""
    entries = {}
    for dirpath, dirnames, filenames in os.walk(folder):
        for name in dirnames + filenames:
            full = os.path.join(dirpath, name)
            mode = os.lstat(full).st_mode
            rel = os.path.relpath(full, folder)
            if stat.S_ISREG(mode) and os.path.getsize(full) < (10 << 20):
                entries[rel] = open(full, "rb").read()
            else:
                entries[rel] = (stat.S_IFMT(mode), os.path.getsize(full) if stat.S_ISREG(mode) else 0)
    return entries


def expand(args, fx, case_dir, input_path):
    values = {"in": input_path or "", "run": os.path.join(case_dir, "run") if os.path.isdir(
        os.path.join(case_dir, "run")) else fx.run, "tiny": fx.tiny, "src": fx.source,
              "campaign_file": fx.campaign_file,
              "out": os.path.join(case_dir, "out"), "dir": case_dir,
              "campaign": os.path.join(case_dir, "campaign") if os.path.isdir(
                  os.path.join(case_dir, "campaign")) else fx.campaign}
    expanded = []
    for word in args.split(" ") if args else []:
        if word == "''":
            expanded.append("")
            continue
        for key, value in values.items():
            word = word.replace("{" + key + "}", value)
        expanded.append(word)
    return expanded


def check_case(row, fx, work):
    """Runs one corpus row; returns a list of failures (empty when it passed)."""
    case_dir = os.path.join(work, row["id"])
    os.makedirs(case_dir)
    input_path = make_input(row["input"], case_dir, fx)
    args = expand(row["args"], fx, case_dir, input_path)
    before = snapshot(case_dir)
    fixture_before = {d: snapshot(d) for d in (fx.run, fx.campaign)}
    code, out, err = run(fx.binary, args, case_dir)
    failures = []
    expected = int(row["exit"])
    if code != expected:
        failures.append("exit %s, expected %d" % (code, expected))
    if not re.search(row["pattern"], err + out, re.S):
        failures.append("message does not match /%s/" % row["pattern"])
    if INTERNAL.search(err):
        failures.append("internal text reaches the user")
    if len(err) > 600 or err.count("\n") > 3:
        failures.append("error is %d characters on %d lines" % (len(err), err.count("\n")))
    if expected != 0:
        if snapshot(case_dir) != before:
            failures.append("something was written or changed in the case folder")
    for d, snap in fixture_before.items():
        if snapshot(d) != snap:
            failures.append("the shared fixture %s was changed" % os.path.basename(d))
    if failures:
        failures.append("command: %s\n      stderr: %s" % (" ".join(args), err.strip()[:400]))
    shutil.rmtree(case_dir, ignore_errors=True)
    return failures


def main():
    binary, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    only = re.compile(sys.argv[3]) if len(sys.argv) > 3 else None
    corpus = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus.tsv")
    with open(corpus) as f:
        rows = [r for r in csv.DictReader((l for l in f if not l.startswith("#")), delimiter="\t",
                                          quoting=csv.QUOTE_NONE)]
    ids = [r["id"] for r in rows]
    assert len(ids) == len(set(ids)), "duplicate case ids"
    if only:
        rows = [r for r in rows if only.search(r["id"])]
    work = tempfile.mkdtemp(prefix="swarmsense_hostile_")
    try:
        fx = Fixtures(binary, source, work)
        failed = 0
        for row in rows:
            failures = check_case(row, fx, work)
            status = "ok  " if not failures else "FAIL"
            print("%s %s" % (status, row["id"]))
            for failure in failures:
                print("      " + failure)
            failed += bool(failures)
        print("%d of %d hostile cases passed" % (len(rows) - failed, len(rows)))
        return 1 if failed else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
