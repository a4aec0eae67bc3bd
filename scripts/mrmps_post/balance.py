"""OUTDIR/balance.csv: one row per load-balance check (docs/output.md, "balance.csv")."""
import csv
import os


def balance_path(outdir):
    return os.path.join(outdir, "balance.csv")


def read_balance(outdir):
    """The rows of OUTDIR/balance.csv as dicts of strings, in file order."""
    with open(balance_path(outdir)) as f:
        return list(csv.DictReader(f))
