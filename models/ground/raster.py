"""A north-up raster grid in a projected CRS (metres), cell centres and indexing."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Grid:
    x0: float  # west edge, m
    y0: float  # north edge, m
    cell: float  # m
    nrows: int
    ncols: int
    crs: str

    @property
    def shape(self):
        return (self.nrows, self.ncols)

    @property
    def bounds(self):
        """(xmin, ymin, xmax, ymax)"""
        return (self.x0, self.y0 - self.nrows * self.cell, self.x0 + self.ncols * self.cell, self.y0)

    def transform(self):
        from rasterio.transform import (
            from_origin,  # lazy: start-up (rasterio about 0.4 s to import), only this path needs it
        )

        return from_origin(self.x0, self.y0, self.cell, self.cell)

    def index(self, x, y):
        """(row, col) of the cells holding points (x, y); may be outside the grid."""
        col = np.floor((np.asarray(x, float) - self.x0) / self.cell).astype(int)
        row = np.floor((self.y0 - np.asarray(y, float)) / self.cell).astype(int)
        return row, col

    def contains(self, x, y):
        r, c = self.index(x, y)
        return (r >= 0) & (r < self.nrows) & (c >= 0) & (c < self.ncols)

    def centre(self, row, col):
        return self.x0 + (np.asarray(col) + 0.5) * self.cell, self.y0 - (np.asarray(row) + 0.5) * self.cell


def covering(xmin, ymin, xmax, ymax, cell, crs) -> Grid:
    """Smallest grid of the given cell, snapped to multiples of the cell, covering the box.

    Parameters
    ----------
    xmin, ymin, xmax, ymax : float
        The box in the projected CRS (m).
    cell : float
        The cell's side (m).
    crs : str
        The CRS the grid is in.

    Returns
    -------
    Grid
        A north-up grid whose corner lies on multiples of ``cell``.
    """
    x0 = np.floor(xmin / cell) * cell
    y0 = np.ceil(ymax / cell) * cell
    ncols = int(np.ceil((xmax - x0) / cell))
    nrows = int(np.ceil((y0 - ymin) / cell))
    return Grid(float(x0), float(y0), float(cell), nrows, ncols, crs)
