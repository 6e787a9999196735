"""Folders of the runs a script makes.

  work(keep=None)            a folder for the runs, removed afterwards
  checksums(folder)          what is in a folder, to see that a run changed nothing
  changed(before, after)     the paths whose checksum differs
"""

import contextlib
import hashlib
import os
import shutil
import tempfile


@contextlib.contextmanager
def work(keep=None):
    """A folder for a script's runs: a new temporary one that is removed
    afterwards (also after an error), or @p keep, emptied first and kept."""
    if keep:
        shutil.rmtree(keep, ignore_errors=True)
        os.makedirs(keep)
        yield keep
        return
    folder = tempfile.mkdtemp()
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def checksums(folder):
    """Every file and folder under @p folder (relative path) with the SHA-1
    of its bytes ('folder' for a folder)."""
    result = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            path = os.path.join(root, name)
            if os.path.isfile(path):
                with open(path, "rb") as f:
                    result[os.path.relpath(path, folder)] = hashlib.sha1(f.read()).hexdigest()
            else:
                result[os.path.relpath(path, folder)] = "folder"
    return result


def changed(before, after):
    """The paths of two checksums() that were added, removed or changed."""
    return sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
