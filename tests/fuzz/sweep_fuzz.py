#!/usr/bin/python3
"""A mutation fuzzer for the sweep file parser (scripts/sweeplib/spec.py, docs/sweeps.md).

libFuzzer cannot drive Python, so this is the equivalent in the standard library: seeded
random mutations (bytes, TOML tokens, repeated chunks, lines and splices of two inputs) of a
corpus that starts from scripts/sweeps/*.toml, tests/fuzz/corpus/sweep and the regression
inputs tests/fuzz/regressions/sweep_*, guided by coverage (line-to-line edges of spec.py,
caller-callee pairs of tomllib's functions: an input that reaches a new one joins the corpus). Every input must parse to a consistent grid or raise
SweepError; any other exception is a crash, an input using over --timeout seconds of CPU a hang:
both are saved and fail the run.

    tests/fuzz/sweep_fuzz.py [--runs N] [--seconds S] [--seed K] [--sb BINARY] [--out DIR]

The binary only lists the tasks (`skillbridge tasks --json`, read once). Prints one line:
executions, corpus size, crashes, hangs. Exit 1 on any crash or hang. The same seed and run
count give the same inputs (without --seconds).
"""
import argparse
import glob
import os
import random
import signal
import sys
import tempfile
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from sweeplib import SweepError, binary  # noqa: E402
from sweeplib import spec  # noqa: E402
from sweeplib.tasks import load_tasks  # noqa: E402

# what mutations insert: TOML's syntax, the sweep keys, method and task names, odd values
TOKENS = [b"[", b"]", b"{", b"}", b"[[", b"]]", b"=", b",", b".", b"\"", b"'", b"\"\"\"", b"'''",
          b"\n", b"\r\n", b"#", b" ", b"\t", b"\\", b"\\u00e9", b"\\U0001F600", b"\x00", b"\xff",
          b"true", b"false", b"0", b"-1", b"1_000", b"0x1F", b"0o7", b"0b1", b"1e308", b"1e999",
          b"-0.0", b"inf", b"nan", b"+inf", b"9223372036854775808", b"1979-05-27T07:32:00Z",
          b"07:32:00", b"[steps]", b"[[steps]]", b"walker-patrol", b"walker-forward",
          b"jaco-serve", b"\"walker-patrol\"", b"\"tp-dense\"", b"\"trpo\""]
TOKENS += [k.encode() for k in spec.KEYS] + [m.encode() for m in spec.METHODS]


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang()


class Coverage:
    """What an input reached: line-to-line edges in spec.py, and which tomllib functions ran
    (its lines are not traced: tracing every line of the TOML parser costs 5x the run)."""

    def __init__(self):
        import tomllib._parser as p
        self.spec = os.path.abspath(spec.__file__)
        self.toml = os.path.abspath(p.__file__)
        self.seen = set()
        self.current = set()
        self.prev = {}

    def _local(self, frame, event, arg):
        if event == "line":
            key = id(frame)
            self.current.add((self.prev.get(key), frame.f_lineno))
            self.prev[key] = frame.f_lineno
        return self._local

    def _global(self, frame, event, arg):
        name = frame.f_code.co_filename
        if name == self.toml:
            self.current.add(("toml", frame.f_code.co_name, frame.f_back.f_code.co_name))
        return self._local if name == self.spec else None

    def run(self, fn):
        """Runs fn under tracing; returns how many edges it added to those seen."""
        self.current, self.prev = set(), {}
        sys.settrace(self._global)
        try:
            fn()
        finally:
            sys.settrace(None)
        new = self.current - self.seen
        self.seen |= new
        return len(new)


def mutate(rng, data, corpus):
    data = bytearray(data)
    for _ in range(rng.choice((1, 1, 2, 3, 5))):
        op = rng.randrange(9)
        pos = rng.randrange(len(data) + 1)
        if op == 0 and data:  # flip a bit
            i = rng.randrange(len(data))
            data[i] ^= 1 << rng.randrange(8)
        elif op == 1:  # a random byte
            data[pos:pos] = bytes([rng.randrange(256)])
        elif op == 2 and data:  # delete a chunk
            data[pos:pos + rng.randrange(1, 16)] = b""
        elif op == 3:  # a token
            data[pos:pos] = rng.choice(TOKENS)
        elif op == 4:  # a token or chunk many times over (nesting, long lines)
            chunk = rng.choice(TOKENS) if rng.random() < 0.5 or not data else \
                bytes(data[pos:pos + rng.randrange(1, 8)])
            data[pos:pos] = chunk * rng.choice((2, 10, 100, 1000, 3000))
        elif op == 5 and data:  # duplicate a chunk
            end = min(len(data), pos + rng.randrange(1, 64))
            data[pos:pos] = data[pos:end]
        elif op == 6:  # splice: a piece of another input
            other = rng.choice(corpus)
            if other:
                a = rng.randrange(len(other))
                data[pos:pos] = other[a:a + rng.randrange(1, 200)]
        elif op == 7:  # drop or duplicate a line
            lines = bytes(data).split(b"\n")
            i = rng.randrange(len(lines))
            if rng.random() < 0.5:
                del lines[i]
            else:
                lines.insert(i, lines[i])
            data = bytearray(b"\n".join(lines))
        elif op == 8 and data:  # overwrite a byte with an ASCII digit or a quote
            data[rng.randrange(len(data))] = rng.choice(b"0123456789\"'[]=,-")
    return bytes(data[:16384])


def check(sweep):
    """What any sweep that loads must satisfy."""
    n = len(sweep.tasks) * len(sweep.methods) * len(sweep.seeds)
    assert len(sweep.cells) == n and n > 0, "grid size"
    assert [c.index for c in sweep.cells] == list(range(n)), "cell indices"
    assert set(sweep.steps) == set(sweep.tasks), "a budget per task"
    assert all(isinstance(v, int) and v >= 1 for v in sweep.steps.values()), "budgets"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=0, help="executions (0: until --seconds)")
    ap.add_argument("--seconds", type=float, default=0, help="stop after this long")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sb", default=None, help="skillbridge binary (default: $SB or build/)")
    ap.add_argument("--timeout", type=float, default=10,
                    help="CPU seconds before an input is a hang")
    ap.add_argument("--out", default=None, help="where crash and hang inputs are saved")
    ap.add_argument("--no-coverage", action="store_true", help="no tracing: faster, blind")
    args = ap.parse_args()
    if args.runs <= 0 and args.seconds <= 0:
        ap.error("give --runs or --seconds")
    sb = args.sb or binary()
    rng = random.Random(args.seed)
    seeds = sorted(glob.glob(os.path.join(ROOT, "scripts", "sweeps", "*.toml")) +
                   glob.glob(os.path.join(HERE, "corpus", "sweep", "*")) +
                   glob.glob(os.path.join(HERE, "regressions", "sweep_*")))  # once failed
    corpus = []
    for p in seeds:
        with open(p, "rb") as f:
            corpus.append(f.read())
    cov = None if args.no_coverage else Coverage()
    out = args.out  # made when the first finding is saved
    # in memory where there is a tmpfs: a write per execution to a loaded disk costs milliseconds
    shm = "/dev/shm" if os.path.isdir("/dev/shm") and os.access("/dev/shm", os.W_OK) else None
    work = tempfile.mkdtemp(prefix="sweep_fuzz_in_", dir=shm)
    path = os.path.join(work, "fuzz.toml")
    load_tasks(sb)  # the binary's task list, read once here (sweeplib.tasks caches it)
    # CPU time, not wall time: on a loaded machine a 0.1 s input can take 10 s of wall clock
    signal.signal(signal.SIGVTALRM, _alarm)

    execs = crashes = hangs = refused = 0
    start = time.monotonic()
    queue = list(corpus)  # the seeds first, unmutated
    while True:
        if args.runs and execs >= args.runs:
            break
        if args.seconds and time.monotonic() - start >= args.seconds:
            break
        data = queue.pop(0) if queue else mutate(rng, rng.choice(corpus), corpus)
        with open(path, "wb") as f:
            f.write(data)

        def one():
            try:
                check(spec.load(path, sb))
            except SweepError:
                nonlocal refused
                refused += 1

        execs += 1
        if execs & (execs - 1) == 0 or execs % 100000 == 0:  # libFuzzer's pulse: powers of two, then every 10^5
            print(f"sweep_fuzz: #{execs} {time.monotonic() - start:.0f} s, corpus {len(corpus)}, "
                  f"{crashes} crashes, {hangs} hangs", file=sys.stderr, flush=True)
        signal.setitimer(signal.ITIMER_VIRTUAL, args.timeout)
        try:
            new = cov.run(one) if cov else one()
            if new:
                corpus.append(data)
        except Hang:
            hangs += 1
            saved = f"hang-{execs}.toml"
        except BaseException as e:  # noqa: B902 (anything but SweepError is the finding)
            if isinstance(e, KeyboardInterrupt):
                raise
            crashes += 1
            saved = f"crash-{execs}.toml"
            print(f"sweep_fuzz: crash on input {execs} ({len(data)} bytes), saved as {saved}:",
                  file=sys.stderr)
            traceback.print_exc(limit=-3)
        else:
            saved = None
        finally:
            signal.setitimer(signal.ITIMER_VIRTUAL, 0)
        if saved:
            out = out or tempfile.mkdtemp(prefix="sweep_fuzz_")
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, saved), "wb") as f:
                f.write(data)
    os.remove(path)
    os.rmdir(work)
    took = time.monotonic() - start
    print(f"sweep_fuzz: {execs} executions in {took:.0f} s ({execs / max(took, 1e-9):.0f}/s), "
          f"{refused} refused with SweepError, corpus {len(corpus)} inputs, {crashes} crashes, "
          f"{hangs} hangs{'' if not (crashes or hangs) else ', inputs in ' + out}")
    return 1 if crashes or hangs else 0


if __name__ == "__main__":
    sys.exit(main())
