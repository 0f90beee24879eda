"""Reads PLOT3D files with the reading lines of pyGeo's pyBlock._readPlot3D (FFD=True) and prints the blocks as JSON.

pyGeo (github.com/mdolab/pygeo, pygeo/pyBlock.py and geo_utils/file_io.py readNValues) reads the block count and
3 dimensions per block with numpy.fromfile(sep=" "), then per block and coordinate ni*nj*nk numbers reshaped with
order="f" (i fastest). usage: /usr/bin/python3 read-plot3d-pygeo.py FILE...; prints a list per file of
{"sizes": [ni, nj, nk], "coef": coef[i][j][k] = [x, y, z]}.
"""
import json
import sys

import numpy as np


def readNValues(handle, N, dtype, binary=False, sep=" "):
    if dtype == "int":
        return np.fromfile(handle, dtype="int", count=N, sep=sep)
    return np.fromfile(handle, dtype="float", count=N, sep=sep)


def read(fileName, order="f"):
    f = open(fileName)
    nVol = readNValues(f, 1, "int", False)[0]
    sizes = readNValues(f, nVol * 3, "int", False).reshape((nVol, 3))
    blocks = []
    for i in range(nVol):
        cur_size = sizes[i, 0] * sizes[i, 1] * sizes[i, 2]
        blocks.append(np.zeros([sizes[i, 0], sizes[i, 1], sizes[i, 2], 3]))
        for idim in range(3):
            blocks[-1][:, :, :, idim] = readNValues(f, cur_size, "float", False).reshape(
                (sizes[i, 0], sizes[i, 1], sizes[i, 2]), order=order
            )
    f.close()
    return [{"sizes": sizes[i].tolist(), "coef": blocks[i].tolist()} for i in range(nVol)]


json.dump([read(p) for p in sys.argv[1:]], sys.stdout)
