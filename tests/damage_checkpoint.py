#!/usr/bin/python3
"""Copy checkpoint SRC to DST and zero 2 KB in the middle of its `position` data: a block lost
after the checkpoint was written, which the file's structure does not show (it still opens)."""
import shutil
import sys

import h5py

src, dst = sys.argv[1:3]
shutil.copyfile(src, dst)
with h5py.File(dst, "r") as f:
    d = f["position"].id
    middle = d.get_offset() + d.get_storage_size() // 2
with open(dst, "r+b") as f:
    f.seek(middle)
    f.write(b"\0" * 2048)
print(f"{dst}: 2048 bytes zeroed at offset {middle}")
