"""Parameter sweeps (slurm/sweep.sbatch): the combinations of a SWEEP string and the task
directories OUT/task_NNN (inputs sweep.txt, overrides.txt, case.yaml, command.txt; outputs rc,
run.log, out/ the solver's output directory)."""
import glob
import itertools
import os


def combos(sweep):
    """One "k1=a k2=b" string per combination of the cartesian product of "k1=a,b k2=c,d" (the
    first key varies slowest). A value list is split at commas. ValueError on a malformed item."""
    axes = []
    for item in sweep.split():
        key, sep, values = item.partition("=")
        if not sep or not key or not values:
            raise ValueError(f"'{item}' is not key=value[,value...]")
        axes.append([f"{key}={v}" for v in values.split(",")])
    return [" ".join(c) for c in itertools.product(*axes)] if axes else []


def tasks(out):
    """Sorted task directories OUT/task_*."""
    return sorted(glob.glob(os.path.join(out, "task_*")))


def _read(task, name):
    p = os.path.join(task, name)
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return f.read()


def swept(task):
    """{key: value} of the task's combination (sweep.txt; {} when it has none)."""
    text = _read(task, "sweep.txt") or ""
    return dict(s.split("=", 1) for s in text.split())


def exit_code(task):
    """The solver's exit code as written to rc ("" when it has none)."""
    return (_read(task, "rc") or "").strip()


def run_dir(task):
    return os.path.join(task, "out")


def log(task):
    return os.path.join(task, "run.log")
