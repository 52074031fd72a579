"""Read the VTK XML image data of fix lbe_d3q19 (PREFIX.STEP.pvti + .vti pieces) with the
standard library and numpy: returns (extent shape, origin, spacing, density, velocity, number of
pieces) with density[ix, iy, iz] and velocity[ix, iy, iz, 3]; raises ValueError if the pieces
overlap or leave cells uncovered."""
import os
import xml.etree.ElementTree as ET

import numpy as np


def read_pvti(pvti):
    image = ET.parse(pvti).getroot().find("PImageData")
    whole = [int(v) for v in image.get("WholeExtent").split()]
    shape = (whole[1] - whole[0], whole[3] - whole[2], whole[5] - whole[4])
    origin = [float(v) for v in image.get("Origin").split()]
    spacing = [float(v) for v in image.get("Spacing").split()]
    density = np.full(shape, np.nan)
    velocity = np.full(shape + (3,), np.nan)
    pieces = image.findall("Piece")
    for piece in pieces:
        ext = [int(v) for v in piece.get("Extent").split()]
        vti = ET.parse(os.path.join(os.path.dirname(pvti), piece.get("Source"))).getroot()
        arrays = {a.get("Name"): np.array(a.text.split(), float) for a in vti.iter("DataArray")}
        n = (ext[1] - ext[0], ext[3] - ext[2], ext[5] - ext[4])
        block = (slice(ext[0], ext[1]), slice(ext[2], ext[3]), slice(ext[4], ext[5]))
        if not np.all(np.isnan(density[block])):
            raise ValueError(f"piece {piece.get('Source')} overlaps another")
        # VTK order: x fastest
        density[block] = arrays["density"].reshape(n[2], n[1], n[0]).transpose(2, 1, 0)
        velocity[block] = arrays["velocity"].reshape(n[2], n[1], n[0], 3).transpose(2, 1, 0, 3)
    if np.isnan(density).any():
        raise ValueError("pieces do not cover the whole extent")
    return shape, origin, spacing, density, velocity, len(pieces)


def read_pvtp(pvtp):
    """Points of the XML poly data of fix lbe_d3q19 (PREFIX.STEP.automata.pvtp + .vtp pieces):
    {"points": (n, 3), name: (n,) or (n, components) for every point-data array}, the pieces
    concatenated in their order; raises ValueError if a piece's vertices are not one per point."""
    pieces = ET.parse(pvtp).getroot().find("PPolyData").findall("Piece")
    parts = []
    for piece in pieces:
        poly = ET.parse(os.path.join(os.path.dirname(pvtp), piece.get("Source"))).getroot()
        block = poly.find("PolyData").find("Piece")
        count = int(block.get("NumberOfPoints"))
        out = {}
        for array in block.find("PointData").findall("DataArray"):
            values = np.array((array.text or "").split(), float)
            comps = int(array.get("NumberOfComponents", "1"))
            out[array.get("Name")] = values.reshape(count, comps) if comps > 1 else values
        out["points"] = np.array((block.find("Points").find("DataArray").text or "").split(),
                                 float).reshape(count, 3)
        verts = {a.get("Name"): np.array((a.text or "").split(), int)
                 for a in block.find("Verts").findall("DataArray")}
        if not (np.array_equal(verts["connectivity"], np.arange(count))
                and np.array_equal(verts["offsets"], np.arange(1, count + 1))):
            raise ValueError(f"piece {piece.get('Source')}: vertices are not one per point")
        parts.append(out)
    return {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}


def read_pvd(pvd):
    """The DataSet entries of a VTK collection file: [(time, part, path)], paths relative to the
    collection's folder made absolute."""
    here = os.path.dirname(os.path.abspath(pvd))
    return [(float(d.get("timestep")), int(d.get("part", "0")), os.path.join(here, d.get("file")))
            for d in ET.parse(pvd).getroot().find("Collection").findall("DataSet")]
