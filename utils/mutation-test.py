#!/usr/bin/env python3
"""Mutation testing for brdfc: does the test suite notice a plausible bug?

usage: utils/mutation-test.py [--build DIR] [--list FILE] [--only ID,...]
                              [--report FILE.md] [--jobs N]

Reads a list of mutants (default test/mutation/mutants.json): each names a
source file, a snippet of it (`find`, which must occur exactly once) and its
replacement. For each mutant the file is changed, the build directory is
rebuilt (`cmake --build DIR`), the mutant's own tests run
(`ctest -R <tests> --stop-on-failure`) and, if they all pass, the whole
suite (`ctest -E 'asan|tsan|release-suite|fuzz'`). The mutant is

  killed      some test failed or timed out,
  survived    every test passed (a hole in the tests, or an equivalent mutant),
  stillborn   it did not build (excluded from the score),
  stale       its `find` text is not in the file exactly once (an error of
              the list, excluded from the score).

The file is always restored (also on Ctrl-C or SIGTERM), and the original
is rebuilt at the end. A copy of the original is kept under
DIR/mutation-backup while a mutant is applied, so a run killed with
SIGKILL is repaired by the next one. The score is killed / (killed +
survived). Exit status: 0 if every mutant was killed or stillborn, 1 if
any survived or the list is stale, 2 on a usage or setup error.

Standard library only. Run it niced on a shared machine:
  nice -n 5 utils/mutation-test.py --report /tmp/mutation/report.md
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

EXCLUDE = "asan|tsan|release-suite|fuzz"
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default="build", help="the CMake build directory (default: build)")
    p.add_argument("--list", default="test/mutation/mutants.json", help="the mutant list (JSON)")
    p.add_argument("--only", default="", help="comma-separated mutant ids to run (default: all)")
    p.add_argument("--report", default="", help="write a Markdown table of the results here")
    p.add_argument("--jobs", type=int, default=2, help="parallel build and ctest jobs (default: 2)")
    p.add_argument("--test-timeout", type=int, default=600,
                   help="ctest --timeout for each test, in seconds (default: 600)")
    p.add_argument("--skip-baseline", action="store_true",
                   help="do not run the whole suite on the unmutated code first")
    return p.parse_args()


def rel(path):
    return os.path.relpath(path, ROOT)


def run(cmd, cwd=ROOT):
    """Runs cmd, returns (exit status, combined output)."""
    proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, errors="replace")
    return proc.returncode, proc.stdout


def build(build_dir, jobs):
    return run(["cmake", "--build", build_dir, "--parallel", str(jobs)])


def ctest(build_dir, jobs, timeout, regex=None):
    cmd = ["ctest", "--test-dir", build_dir, "-j", str(jobs), "-E", EXCLUDE, "--timeout", str(timeout),
           "--stop-on-failure", "--output-on-failure"]
    if regex:
        cmd += ["-R", regex]
    return run(cmd)


FAILED_TEST = re.compile(r"^\s*\d+\s+-\s+(.+?)\s+\(([A-Za-z ]+)\)\s*$", re.M)
LIT_FAIL = re.compile(r"^(?:FAIL|XPASS|UNRESOLVED|TIMEOUT): brdf :: (\S+)", re.M)
CATCH_FAIL = re.compile(r"^.*:\d+: FAILED:", re.M)


def failed_tests(output):
    """The ctest names that failed, and the lit tests inside them."""
    summary = output.split("The following tests FAILED:", 1)
    names = [m.group(1) for m in FAILED_TEST.finditer(summary[1])] if len(summary) == 2 else []
    if not names:  # ctest names a failure as it happens too: "  3/40 Test  #7: name ....***Failed"
        names = re.findall(r"Test\s+#\d+:\s+(.+?)\s+\.+\s*\*+(?:Failed|Timeout|Exception)", output)
    lit = LIT_FAIL.findall(output)
    return names, lit


def describe_killer(names, lit):
    if lit:
        return lit[0] + (f" (+{len(lit) - 1})" if len(lit) > 1 else "")
    if names:
        return names[0] + (f" (+{len(names) - 1})" if len(names) > 1 else "")
    return "ctest (failure not named)"


class Backup:
    """Keeps the original of the file under mutation in the build directory,
    so that a run that dies without its finally (SIGKILL) is undone next time."""

    def __init__(self, build_dir):
        self.dir = os.path.join(build_dir, "mutation-backup")

    def save(self, path, text):
        os.makedirs(self.dir, exist_ok=True)
        with open(os.path.join(self.dir, "journal.json"), "w") as f:
            json.dump({"file": path, "text": text}, f)

    def clear(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def recover(self):
        journal = os.path.join(self.dir, "journal.json")
        if not os.path.exists(journal):
            return None
        with open(journal) as f:
            j = json.load(f)
        write(j["file"], j["text"])
        self.clear()
        return j["file"]


def log_output(build_dir, mutant_id, output):
    """Keeps the last command's output of each mutant under DIR/mutation-logs."""
    folder = os.path.join(build_dir, "mutation-logs")
    os.makedirs(folder, exist_ok=True)
    write(os.path.join(folder, re.sub(r"[^A-Za-z0-9_.-]", "_", mutant_id) + ".log"), output)


def read(path):
    with open(path, encoding="utf-8", newline="") as f:
        return f.read()


def write(path, text):
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write(text)


def load_list(path):
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    mutants = data["mutants"] if isinstance(data, dict) else data
    problems = []
    seen = set()
    for i, m in enumerate(mutants):
        for field in ("id", "file", "find", "replace", "why", "tests"):
            if not isinstance(m.get(field), str):
                problems.append(f"mutant {i} ({m.get('id', '?')}): field '{field}' missing or not a string")
        if m.get("id") in seen:
            problems.append(f"mutant id '{m.get('id')}' appears twice")
        seen.add(m.get("id"))
        if m.get("find") == m.get("replace"):
            problems.append(f"mutant '{m.get('id')}': replace equals find")
    return mutants, problems


def fmt_seconds(s):
    s = int(round(s))
    return f"{s} s" if s < 120 else f"{s // 60} min {s % 60:02d} s"


def md_escape(text):
    return text.replace("|", "\\|").replace("\n", " ")


def write_report(path, results, meta):
    killed = sum(r["status"] == "killed" for r in results)
    survived = sum(r["status"] == "survived" for r in results)
    stillborn = sum(r["status"] == "stillborn" for r in results)
    stale = sum(r["status"] == "stale" for r in results)
    scored = killed + survived
    score = f"{100.0 * killed / scored:.1f}%" if scored else "n/a"
    lines = ["# Mutation testing report", "",
             f"- list: `{meta['list']}`, build: `{meta['build']}`, commit: `{meta['commit']}`",
             f"- started {meta['started']}, {fmt_seconds(meta['elapsed'])} in all"
             + (" (interrupted)" if meta.get("interrupted") else ""),
             f"- **score {score}** = killed / (killed + survived) = {killed} / {scored}",
             f"- killed {killed}, survived {survived}, stillborn {stillborn}, stale {stale}"
             f" (of {meta['total']} selected)", "",
             "| # | id | file | result | killed by | time | what the mutant models |",
             "|---|----|------|--------|-----------|------|------------------------|"]
    for r in results:
        lines.append(f"| {r['index']} | `{md_escape(r['id'])}` | `{md_escape(r['file'])}` | {r['status']} | "
                     f"{md_escape(r.get('by', ''))} | {fmt_seconds(r['seconds'])} | {md_escape(r['why'])} |")
    survivors = [r for r in results if r["status"] == "survived"]
    if survivors:
        lines += ["", "## Survivors", ""]
        for r in survivors:
            lines.append(f"- `{r['id']}` ({r['file']}): {md_escape(r['why'])}")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    write(path, "\n".join(lines) + "\n")


def main():
    args = parse_args()
    build_dir = os.path.abspath(os.path.join(ROOT, args.build) if not os.path.isabs(args.build) else args.build)
    list_path = args.list if os.path.isabs(args.list) else os.path.join(ROOT, args.list)
    if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
        print(f"mutation-test: {build_dir} is not a configured CMake build directory", file=sys.stderr)
        return 2
    try:
        mutants, problems = load_list(list_path)
    except (OSError, ValueError, KeyError) as e:
        print(f"mutation-test: cannot read the mutant list {list_path}: {e}", file=sys.stderr)
        return 2
    if problems:
        for p in problems:
            print(f"mutation-test: {p}", file=sys.stderr)
        return 2
    if args.only:
        wanted = [x.strip() for x in args.only.split(",") if x.strip()]
        known = {m["id"] for m in mutants}
        unknown = [w for w in wanted if w not in known]
        if unknown:
            print(f"mutation-test: unknown mutant id(s): {', '.join(unknown)}", file=sys.stderr)
            return 2
        mutants = [m for m in mutants if m["id"] in wanted]

    # SIGTERM behaves as Ctrl-C: the finally blocks restore the file.
    def on_term(signum, frame):
        raise KeyboardInterrupt
    signal.signal(signal.SIGTERM, on_term)

    backup = Backup(build_dir)
    recovered = backup.recover()
    if recovered:
        print(f"mutation-test: restored {rel(recovered)} from an interrupted run")

    started = time.time()
    _, commit = run(["git", "rev-parse", "--short", "HEAD"])
    meta = {"list": rel(list_path), "build": rel(build_dir), "commit": commit.strip() or "?",
            "started": time.strftime("%Y-%m-%d %H:%M:%S"), "total": len(mutants), "elapsed": 0}
    results = []
    interrupted = False
    status_code = 0
    try:
        print(f"mutation-test: building the original in {rel(build_dir)} ...", flush=True)
        rc, out = build(build_dir, args.jobs)
        if rc != 0:
            print(out[-4000:])
            print("mutation-test: the unmutated code does not build; nothing to test", file=sys.stderr)
            return 2
        if not args.skip_baseline:
            print("mutation-test: the whole suite on the unmutated code ...", flush=True)
            t0 = time.time()
            rc, out = ctest(build_dir, args.jobs, args.test_timeout)
            if rc != 0:
                names, lit = failed_tests(out)
                print(out[-4000:])
                print(f"mutation-test: the unmutated code fails {describe_killer(names, lit)}: every mutant "
                      "would look killed; fix the suite first (or --skip-baseline)", file=sys.stderr)
                return 2
            print(f"mutation-test: baseline passes in {fmt_seconds(time.time() - t0)}", flush=True)

        width = len(str(len(mutants)))
        id_width = max([len(m["id"]) for m in mutants] + [4])
        file_width = max([len(m["file"]) for m in mutants] + [4])
        for n, m in enumerate(mutants, 1):
            path = os.path.join(ROOT, m["file"])
            r = {"index": n, "id": m["id"], "file": m["file"], "why": m["why"], "seconds": 0.0}
            t0 = time.time()
            original = read(path) if os.path.exists(path) else None
            count = original.count(m["find"]) if original is not None else 0
            if count != 1:
                r["status"] = "stale"
                r["by"] = ("file missing" if original is None else
                           f"find text occurs {count} times (must be exactly once)")
            else:
                try:
                    backup.save(path, original)
                    write(path, original.replace(m["find"], m["replace"], 1))
                    rc, out = build(build_dir, args.jobs)
                    if rc != 0:
                        log_output(build_dir, m["id"], out)
                        r["status"] = "stillborn"
                        err = re.search(r"error: (.*)", out)
                        r["by"] = "build fails" + (f": {err.group(1)[:120]}" if err else "")
                    else:
                        rc, out = ctest(build_dir, args.jobs, args.test_timeout, m["tests"])
                        if "No tests were found" in out:
                            print(f"mutation-test: warning: mutant {m['id']}'s tests '{m['tests']}' "
                                  "match no test", flush=True)
                        phase = "targeted"
                        if rc == 0:
                            rc, out = ctest(build_dir, args.jobs, args.test_timeout)
                            phase = "whole suite"
                        log_output(build_dir, m["id"], out)
                        if rc != 0:
                            names, lit = failed_tests(out)
                            r["status"] = "killed"
                            r["by"] = describe_killer(names, lit) + ("" if phase == "targeted" else " (whole suite)")
                        else:
                            r["status"] = "survived"
                            ran = re.search(r"tests passed, 0 tests failed out of (\d+)", out)
                            r["by"] = f"{ran.group(1) if ran else '?'} tests passed"
                finally:
                    write(path, original)
                    backup.clear()
            r["seconds"] = time.time() - t0
            results.append(r)
            by = f" by '{r['by']}'" if r["status"] == "killed" else (f" ({r['by']})" if r.get("by") else "")
            print(f"[{n:>{width}}/{len(mutants)}] {r['status']:<9} {m['file']:<{file_width}} "
                  f"{m['id']:<{id_width}}{by} in {fmt_seconds(r['seconds'])}", flush=True)
            if args.report:
                meta["elapsed"] = time.time() - started
                write_report(args.report, results, meta)
    except KeyboardInterrupt:
        interrupted = True
        print("\nmutation-test: interrupted; the file under mutation was restored", file=sys.stderr)
        status_code = 130
    finally:
        try:
            print("mutation-test: rebuilding the original ...", flush=True)
            rc, out = build(build_dir, args.jobs)
            if rc != 0:
                print(out[-4000:])
                print("mutation-test: warning: the original does not rebuild", file=sys.stderr)
        except KeyboardInterrupt:
            print("mutation-test: the rebuild of the original was interrupted: run cmake --build "
                  f"{rel(build_dir)}", file=sys.stderr)

    killed = sum(r["status"] == "killed" for r in results)
    survived = [r for r in results if r["status"] == "survived"]
    stillborn = [r for r in results if r["status"] == "stillborn"]
    stale = [r for r in results if r["status"] == "stale"]
    scored = killed + len(survived)
    elapsed = time.time() - started
    meta["elapsed"] = elapsed
    meta["interrupted"] = interrupted
    print()
    score = f"{100.0 * killed / scored:.1f}%" if scored else "n/a"
    print(f"score: {score} ({killed} killed / {scored} scored); survived {len(survived)}, "
          f"stillborn {len(stillborn)}, stale {len(stale)}; {fmt_seconds(elapsed)}")
    for r in survived:
        print(f"  survived: {r['id']} ({r['file']}): {r['why']}")
    for r in stillborn:
        print(f"  stillborn: {r['id']} ({r['file']}): {r['by']}")
    for r in stale:
        print(f"  stale mutant: {r['id']} ({r['file']}): {r['by']}")
    if args.report:
        write_report(args.report, results, meta)
        print(f"report: {args.report}")
    if status_code:
        return status_code
    return 1 if survived or stale else 0


if __name__ == "__main__":
    sys.exit(main())
