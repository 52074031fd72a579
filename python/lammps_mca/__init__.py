"""lammps-mca from Python: LAMMPS's own Python module (Debian: python3-lammps) with the
lammps-mca styles registered.

    import lammps_mca
    lmp = lammps_mca.lammps(cmdargs=["-log", "none"])   # a lammps.lammps instance
    lmp.file("in.script")                                # atom_style mca, pair_style mca, ...
    damage = lammps_mca.compute_atom_array(lmp, "dmg")   # numpy view of a compute mca/atom

The styles live in liblammps_mca.so, which links the same liblammps.so as the lammps module;
they are registered through its C entry point lammps_mca_register() when the instance is made
and again after every command(), commands_list(), commands_string() and file() (LAMMPS's
`clear` forgets styles that were added at run time; a `clear` inside a file read by file()
drops them for the rest of that file).
"""

import ctypes
import os

import lammps as _lammps

from ._paths import LIBRARY as _LIBRARY_DEFAULT

__all__ = ["lammps", "register", "compute_atom_array", "library_path"]


def library_path():
    """The liblammps_mca.so used: $LAMMPS_MCA_LIBRARY, else the one of this build or install."""
    return os.environ.get("LAMMPS_MCA_LIBRARY", _LIBRARY_DEFAULT)


_library = None


def _load():
    global _library
    if _library is None:
        _library = ctypes.CDLL(library_path(), mode=ctypes.RTLD_GLOBAL)
        _library.lammps_mca_register.argtypes = [ctypes.c_void_p]
        _library.lammps_mca_register.restype = ctypes.c_int
    return _library


def register(lmp):
    """Register the lammps-mca styles in a lammps.lammps instance (no-op if they are)."""
    return _load().lammps_mca_register(lmp.lmp)


class lammps(_lammps.lammps):
    """lammps.lammps with the lammps-mca styles, kept across `clear`."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        register(self)

    def command(self, cmd):
        result = super().command(cmd)
        register(self)
        return result

    def commands_list(self, cmdlist):
        for cmd in cmdlist:
            self.command(cmd)

    def commands_string(self, multicmd):
        result = super().commands_string(multicmd)
        register(self)
        return result

    def file(self, path):
        # a `clear` inside the file drops the styles for the rest of that file (LAMMPS reads
        # it on its own): run such inputs with lmp_mca, or call command("clear") from Python
        result = super().file(path)
        register(self)
        return result


def compute_atom_array(lmp, compute_id):
    """Per-atom array of a compute (e.g. compute mca/atom) of the owned atoms, as numpy."""
    from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY

    return lmp.numpy.extract_compute(compute_id, LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
