"""The experimental data: CSV files with a one-line header in a validation directory.

The directory is not part of the project (../shared/validation beside the project root by
default, SOURCES.md there says where every file comes from); scripts take it as
--validation DIR (`add_option`).
"""
import os
from dataclasses import dataclass

import numpy as np

from .paths import PROJECT_ROOT


def default_dir():
    """../shared/validation beside the project root."""
    return os.path.normpath(os.path.join(PROJECT_ROOT, "..", "shared", "validation"))


def add_option(parser):
    """--validation DIR on an argparse parser, default default_dir()."""
    parser.add_argument("--validation", default=default_dir(),
                        help=f"directory of the experimental CSV files (default {default_dir()})")


@dataclass
class Table:
    path: str
    names: list       # column names of the header
    rows: np.ndarray  # rows x columns, float

    def column(self, name):
        """The column `name`; KeyError naming the columns when there is none."""
        if name not in self.names:
            raise KeyError(f"{self.path}: no column '{name}' (has: {', '.join(self.names)})")
        return self.rows[:, self.names.index(name)]


def path(directory, filename):
    return os.path.join(directory, filename)


def read_table(directory, filename):
    """Table of DIRECTORY/FILENAME (FileNotFoundError naming the path when it is missing)."""
    p = path(directory, filename)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"{p} not found (give --validation DIR)")
    with open(p) as f:
        names = f.readline().strip().split(",")
    return Table(p, names, np.loadtxt(p, delimiter=",", skiprows=1, ndmin=2))
