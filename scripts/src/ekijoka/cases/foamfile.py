"""Writing OpenFOAM dictionaries and fields, through foamlib (the one writer of the
package; ekijoka.readers.foam reads them back through foamlib too).

    foam_file(case / "system/controlDict", {"application": "interIbDemFoam", "endTime": 0.1})
    foam_file(case / "system/fvSchemes", "ddtSchemes { default Euler; } ...")   # OpenFOAM text
    write_field(case / "0/T", "volScalarField", [0, 0, 0, 0, 0, 0, 0], values,
                {"walls": {"type": "zeroGradient"}})

foam_file takes the entries as a dict (nested dicts are sub-dictionaries; lists and tuples
are OpenFOAM lists; numpy arrays are written whole) or as the text of a dictionary body,
which foamlib parses and writes back (so a caller may keep the OpenFOAM syntax it was
written in). Either way the file gets its FoamFile header (class, object) from here.
Macro entries (`$p_rgh;` in a sub-dictionary) go through as keys with the value None.
Directives foamlib does not model (#include, #calc, code streams) are not used by the
package; a dictionary needing them would have to be written as plain text.

Two things foamlib does its own way: switches come out as yes/no (on, off, true, false
in; OpenFOAM's Switch reads them all), and `uniform x` stays a field only under the
keywords foamlib knows as fields (value, internalField, inletValue, ...): elsewhere, as
totalPressure's p0, text loses the `uniform`, so give that entry in a dict as
("uniform", x)."""
import warnings
from pathlib import Path

import numpy as np
from foamlib import FoamFieldFile, FoamFile


def _header(path: Path, cls: str) -> dict:
    head = {"version": 2.0, "format": "ascii", "class": cls}
    if path.parent.name not in ("system", "constant"):
        head["location"] = f'"{path.parent.name}"'
    head["object"] = path.name
    return head


def foam_file(path, entries, cls="dictionary"):
    """Write the dictionary `entries` (a dict, or OpenFOAM text) to path, replacing it."""
    path = Path(path)
    if isinstance(entries, str):
        with warnings.catch_warnings():
            # a key given twice (a default, then a caller's extra entries): the last one
            # holds, as in OpenFOAM
            warnings.filterwarnings("ignore", "Duplicate non-directive file entry")
            entries = FoamFile.loads(entries) if entries.strip() else {}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.unlink(missing_ok=True)
    f = FoamFile(path)
    with f:
        f["FoamFile"] = _header(path, cls)
        for key, value in entries.items():
            f[key] = value
    return path


def write_field(path, cls, dimensions, internal, boundary, **extra):
    """A vol field: cls (volScalarField, volVectorField), dimensions (the seven exponents),
    internal (a number or vector: uniform; an array (n,) or (n, 3): one value per cell) and
    boundary ({patch: {entries}}); extra entries go after them (e.g. value)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.unlink(missing_ok=True)
    internal = np.asarray(internal, dtype=float) if np.ndim(internal) else float(internal)
    # foamlib takes an array of 3, 6 or 9 numbers for one vector or tensor (uniform): a
    # scalar field of 3, 6 or 9 cells is written as a placeholder and its list put in by hand
    by_hand = cls == "volScalarField" and np.ndim(internal) == 1 and internal.size in (3, 6, 9)
    f = FoamFieldFile(path)
    with f:
        f["FoamFile"] = _header(path, cls)
        f["dimensions"] = FoamFile.DimensionSet(*dimensions)
        f["internalField"] = 0.0 if by_hand else internal
        f["boundaryField"] = boundary
        for key, value in extra.items():
            f[key] = value
    if by_hand:
        values = " ".join(map(repr, internal.tolist()))
        text = path.read_text().replace("internalField uniform 0.0;",
                                        f"internalField nonuniform List<scalar> {internal.size}({values});", 1)
        path.write_text(text)
    return path
