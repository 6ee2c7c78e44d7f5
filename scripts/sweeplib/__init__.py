"""The sweep and report tools (scripts/sweep, scripts/report; docs/sweeps.md).

spec      the sweep file: parsing, checks, errors naming file and line, the grid, shards
tasks     the binary's task list (skillbridge tasks --json), primitives and their skills
cells     one cell on disk: its directory, state, progress, atomic writes
runner    running cells in parallel, resuming, evaluating
skills    which skills a cell ran on (recorded, checked on resume, reported)
status    `scripts/sweep --status`
paper     the paper's Tables 1 and 2
tables    the report's Markdown tables
curves    Figures 4 and 5 (progress.csv)
pca       Figure 6 (initiation sets and transition trajectories)
machine   the CPU and memory a result came from (also for scripts/skill_reached.py)
compare   scripts/compare: cells of several sources pooled, bootstrap intervals, the ordering
"""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def binary():
    """The skillbridge binary: $SB, or build/skillbridge under the repository root."""
    return os.environ.get("SB") or os.path.join(ROOT, "build", "skillbridge")


def shown_path(path):
    """A path as written in reports and messages: relative to the repository when inside it,
    otherwise as given (never made absolute)."""
    full = os.path.abspath(path)
    if full == ROOT or full.startswith(ROOT + os.sep):
        return os.path.relpath(full, ROOT)
    return path


class SweepError(Exception):
    """Bad input; the message names the file, line and field."""


def run_command(main, prog):
    """Runs a command's main() and exits with its status: bad input (SweepError) is one line on
    stderr and status 2; a reader that closed the pipe (`| head`) ends it quietly, as cat does."""
    import sys
    try:
        status = main()
        sys.stdout.flush()
    except SweepError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        status = 2
    except BrokenPipeError:
        # Python would report the flush of the closed stdout at exit: point it at nothing
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        status = 141  # as a shell reports SIGPIPE
    sys.exit(status)
