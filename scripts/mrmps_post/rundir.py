"""The state files of a run directory: OUTDIR/status and OUTDIR/checkpoints/ (docs/output.md)."""
import glob
import os

CHECKPOINT_FORMAT = "mrmps checkpoint"


def status(outdir):
    """The one word of OUTDIR/status (running, finished, interrupted, failed); OSError when absent."""
    with open(os.path.join(outdir, "status")) as f:
        return f.read().strip()


def checkpoints(outdir):
    """Sorted paths of the complete checkpoints OUTDIR/checkpoints/NNNNNN.h5."""
    return sorted(glob.glob(os.path.join(outdir, "checkpoints", "*.h5")))


def latest_checkpoint(outdir):
    """The path named by OUTDIR/checkpoints/latest; OSError when there is none."""
    with open(os.path.join(outdir, "checkpoints", "latest")) as f:
        return f.read().strip()


def unfinished(outdir):
    """The *.tmp files of fields/ and checkpoints/ (writes cut short)."""
    return glob.glob(os.path.join(outdir, "fields", "*.tmp")) + glob.glob(os.path.join(outdir, "checkpoints", "*.tmp"))


def is_checkpoint(attrs):
    """True when root attributes carry the checkpoint format (bytes or str)."""
    value = attrs.get("format", b"")
    return value in (CHECKPOINT_FORMAT.encode(), CHECKPOINT_FORMAT)
