#!/usr/bin/env python3
"""Would a wider portfolio decide what the catalogue's proofs leave undecided?

Issue 40's item 4 asks for a portfolio that is one: several z3 configurations (random
seeds, nlsat options) and QEPCAD B with another variable order. This probe measures
both before anything is built. It reruns committed solver inputs of the proofs report
(reports/generated/proofs/claims) in the plain programs, changed in one respect each,
and says which of them a changed run decides. It only reads the report.

  python3 tools/probe_portfolio.py z3 [FILE.smt2 ...]
      each input (default: every one the store holds undecided) under nlsat with
      shuffled variables, for each seed in SEEDS (default 1,2,3; 0: the file as written);
      bounded by the file's own (set-option :rlimit N), which decides the answer (the
      same on any machine), and by a cap of CAP seconds (z3 -T) where nlsat's algebra is
      not counted against the limit.
  python3 tools/probe_portfolio.py qepcad [FILE.qepcad ...]
      each input (default: every committed one of at most 8 variables, the most that
      QEPCAD B decided in the catalogue's run) as written and with its variables in the
      reverse order within each block of like quantifiers (QEPCAD B projects the last
      variable of its list first); within CAP wall-clock seconds, with +N20000000 cells.

  CAP=10 (what tools/prove_catalogue.sh gives an attempt), JOBS=2 runs side by side.
Prints a Markdown table, then the inputs that some changed run decides.
"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPORT = os.path.join(ROOT, "reports", "generated", "proofs")
DEFAULT = "(check-sat-using qfnra-nlsat)"


class NotAnInput(ValueError):
    pass


def z3_variant(text, seed):
    """The input with nlsat's variables shuffled by `seed` (0: the file as it is)."""
    if DEFAULT not in text:
        raise NotAnInput("not a z3 input that stabgeom prove wrote (no " + DEFAULT + ")")
    check = DEFAULT if seed == 0 else "(check-sat-using (using-params qfnra-nlsat :seed %d :shuffle_vars true))" % seed
    return text.replace(DEFAULT, check + "\n(get-info :rlimit)")


def qepcad_parts(text):
    """QEPCAD B's input as (title, variables, quantifiers, formula, rest)."""
    lines = text.split("\n")
    if len(lines) < 5 or not (lines[1].startswith("(") and lines[1].endswith(")")) or lines[2] != "0":
        raise NotAnInput("not a QEPCAD B input that stabgeom prove wrote")
    names = lines[1][1:-1].split(",")
    quantifiers, at = [], 0
    for v in names:
        m = re.match(r"\(([EA]) %s\)" % re.escape(v), lines[3][at:])
        if not m:
            raise NotAnInput("its quantifiers do not follow its variable list")
        quantifiers.append(m.group(1))
        at += m.end()
    return lines[0], names, quantifiers, lines[3][at:], lines[4:]


def qepcad_variant(text, reverse):
    title, names, quantifiers, formula, rest = qepcad_parts(text)
    order = list(range(len(names)))
    if reverse:  # within each block of like quantifiers, which keeps the formula's meaning
        order, start = [], 0
        for k in range(1, len(names) + 1):
            if k == len(names) or quantifiers[k] != quantifiers[start]:
                order += list(range(k - 1, start - 1, -1))
                start = k
    head = "(" + ",".join(names[i] for i in order) + ")"
    prefix = "".join("(%s %s)" % (quantifiers[i], names[i]) for i in order)
    return "\n".join([title, head, "0", prefix + formula] + rest)


def run_z3(text, cap):
    with tempfile.NamedTemporaryFile("w", suffix=".smt2", delete=False) as f:
        f.write(text)
        path = f.name
    try:  # -T is z3's own cap; the outer timeout only guards against a z3 that ignores it
        out = subprocess.run(["z3", "-T:%d" % cap, path], capture_output=True, text=True, timeout=cap + 30).stdout
    except subprocess.TimeoutExpired:
        out = ""
    finally:
        os.unlink(path)
    said = out.split("\n", 1)[0].strip()
    m = re.search(r"\(:rlimit (\d+)\)", out)
    return ("proof" if said == "unsat" else "counterexample" if said == "sat" else "unknown"), (m.group(1) if m else "cap")


def run_qepcad(text, cap):
    try:
        out = subprocess.run(["qepcad", "+N20000000"], input=text, capture_output=True, text=True, timeout=cap).stdout
    except subprocess.TimeoutExpired:
        return "unknown", "cap"
    said = "proof" if re.search(r"^FALSE$", out, re.M) else "counterexample exists" if re.search(r"^TRUE$", out, re.M) else "unknown"
    return said, ""


def z3_defaults():
    store = json.load(open(os.path.join(REPORT, "store.json")))
    return [os.path.join(REPORT, e["file"]) for e in store["proofs"] if e["answer"] == "unknown"]


def qepcad_defaults():
    claims = os.path.join(REPORT, "claims")
    out = []
    for name in sorted(os.listdir(claims)):
        if name.endswith(".qepcad"):
            path = os.path.join(claims, name)
            if len(qepcad_parts(open(path).read())[1]) <= 8:
                out.append(path)
    return out


def main(argv):
    if len(argv) < 2 or argv[1] not in ("z3", "qepcad"):
        print("usage: probe_portfolio.py z3|qepcad [FILE ...]", file=sys.stderr)
        return 2
    z3 = argv[1] == "z3"
    try:
        seeds = [int(s) for s in os.environ.get("SEEDS", "1,2,3").split(",")]
        cap = int(os.environ.get("CAP", "10"))
        workers = int(os.environ.get("JOBS", "2"))
        if min(seeds) < 0 or not 0 < cap <= 3600 or not 0 < workers <= 64:
            raise ValueError("out of range")
    except ValueError as e:
        print("probe_portfolio: SEEDS (n,n,... >= 0), CAP (1 ... 3600 s) or JOBS (1 ... 64): %s" % e, file=sys.stderr)
        return 2
    files = argv[2:] or (z3_defaults() if z3 else qepcad_defaults())
    variants = [(s, "as written" if s == 0 else "shuffle_vars, seed %d" % s) for s in seeds] if z3 else \
               [(False, "as written"), (True, "reversed order")]
    jobs = []
    for path in files:
        try:
            text = open(path).read()
            for how, name in variants:
                jobs.append((path, name, z3_variant(text, how) if z3 else qepcad_variant(text, how)))
        except (OSError, NotAnInput) as e:
            print("probe_portfolio: %s: %s" % (path, e), file=sys.stderr)
            return 2
    run = run_z3 if z3 else run_qepcad
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        answers = list(pool.map(lambda job: run(job[2], cap), jobs))
    print("| input | run | answer |" + (" rlimit |" if z3 else ""))
    print("|---|---|---|" + ("---|" if z3 else ""))
    decided = {}
    for (path, name, _), (said, effort) in zip(jobs, answers):
        print("| %s | %s | %s |" % (os.path.basename(path), name, said) + (" %s |" % effort if z3 else ""))
        if said != "unknown":
            decided.setdefault(os.path.basename(path), []).append(name + (" (rlimit %s)" % effort if z3 else ""))
    changed = {k: v for k, v in decided.items() if any(not w.startswith("as written") for w in v)}
    print()
    print("decided by a changed run: %d of %d inputs" % (len(changed), len(files)))
    if any(name == "as written" for _, name in variants):
        print("of them, not decided as written: %d" % sum(all(not w.startswith("as written") for w in v) for v in changed.values()))
    for name in sorted(changed):
        print("  %s: %s" % (name, "; ".join(decided[name])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
