"""simulate: the traffic run (models.air.traffic.sim) with its alerted pairs streamed to Parquet.

The pairs go through a ``pyarrow.parquet.ParquetWriter`` in row groups of
``CHUNK_ROWS`` into an in-memory, compressed buffer; the stage returns that
buffer with the metrics, so the cache holds both and memory holds the
compressed output, never the N x T states.  A progress bar over simulated
time (tqdm, on stderr, silent when stderr is not a terminal) shows the ETA.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models import units as u
from models.air.traffic import sim as traffic_sim
from models.air.wellclear import dwc as wellclear

CHUNK_ROWS = 200_000


@dataclass(frozen=True)
class TrafficRun:
    result: traffic_sim.TrafficResult
    pairs_parquet: bytes  # alerted pairs of every detection step (empty when not recorded)
    pair_rows: int


class _PairSink:
    def __init__(self):
        import pyarrow as pa  # lazy: start-up (pyarrow about 0.3 s to import), only this path needs it
        import pyarrow.parquet as pq  # lazy: start-up (pyarrow about 0.3 s to import), only this path needs it

        self.pa, self.pq = pa, pq
        self.schema = pa.schema(
            [
                ("time_s", pa.float64()),
                ("aircraft_i", pa.int64()),
                ("aircraft_j", pa.int64()),
                ("alert_level", pa.int8()),
                ("lowc", pa.bool_()),
                ("hsep_nmi", pa.float64()),
                ("vsep_ft", pa.float64()),
            ]
        )
        self.buf = pa.BufferOutputStream()
        self.writer = pq.ParquetWriter(self.buf, self.schema, compression="zstd")
        self.parts, self.pending, self.rows = [], 0, 0

    def __call__(self, t, i, j, level, lowc, hsep, vsep):
        self.parts.append((np.full(len(i), t), i, j, level.astype(np.int8), lowc, hsep / u.NMI, vsep / u.FT))
        self.pending += len(i)
        if self.pending >= CHUNK_ROWS:
            self.flush()

    def flush(self):
        if not self.parts:
            return
        cols = [np.concatenate([p[k] for p in self.parts]) for k in range(7)]
        self.writer.write_table(self.pa.Table.from_arrays([self.pa.array(c) for c in cols], schema=self.schema))
        self.rows += self.pending
        self.parts, self.pending = [], 0

    def close(self) -> bytes:
        self.flush()
        self.writer.close()
        return self.buf.getvalue().to_pybytes()


def run(prm: traffic_sim.TrafficParams, alerter: wellclear.Alerter, record_pairs: bool, resolver=None) -> TrafficRun:
    """The traffic run; ``resolver`` (models.air.traffic.resolution.TrafficResolver) or None: detection only."""
    from tqdm import tqdm  # lazy: start-up (tqdm about 0.1 s to import), only this path needs it

    sink = _PairSink() if record_pairs else None
    what = "resolution" if resolver is not None else "detection"
    with tqdm(
        total=prm.duration,
        unit="sim s",
        desc=f"traffic N={prm.n_aircraft} ({what})",
        disable=None,
        mininterval=1.0,
        leave=False,
    ) as bar:
        res = traffic_sim.run(prm, alerter, sink=sink, progress=bar.update, resolver=resolver)
    data = sink.close() if sink is not None else b""
    return TrafficRun(result=res, pairs_parquet=data, pair_rows=sink.rows if sink is not None else 0)
