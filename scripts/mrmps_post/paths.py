"""Places of the project: its root (the parent of scripts/)."""
import os

PROJECT_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def relative_to_root(text):
    """`text` with the project root's path and '/' removed (shorter commands in tables)."""
    return text.replace(PROJECT_ROOT + "/", "")
