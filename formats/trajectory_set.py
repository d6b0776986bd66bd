"""Reader of an ownship trajectory set in the format of MIT LL's em-pairing-uncor-importancesampling
(``Example_Trajectory_Encounters/``; ``Example_Inputs/README.md``, "Trajectory Files").

A folder holds ``metadata.csv`` (one row per trajectory: ``filename, Track_length, Min_Alt_msl,
Max_Alt_msl, Min_Speed, Max_Speed, Min_Alt_agl, Max_Alt_agl, trackId``) and one CSV per trajectory
(columns ``ID, Time, lat, lon, alt_AGL_ft, speed_kts, heading_deg, dh_fpm, alt_MSL_ft``) sampled at
1 Hz (the tool's ``upsampleTrajectory`` assumes it).  A file named in the metadata may also be
stored gzip-compressed (``1.csv.gz`` for ``1.csv``).

Each trajectory's positions are turned into east / north metres about its first point (WGS-84
geodetic -> a topocentric frame, pyproj); the pairing tool takes the frame at the first point of the
segment it samples, which differs from this one by the tilt of the local vertical over the track
(under 0.1 deg over 10 km) and is rotated away by the pairing's placement anyway.
"""

from __future__ import annotations

import gzip
import io as _io
from pathlib import Path

import numpy as np
import pandas as pd

from config.errors import InputError
from models import units as u
from models.air.flight.pointmass import State

METADATA_COLUMNS = (
    "filename",
    "Track_length",
    "Min_Alt_msl",
    "Max_Alt_msl",
    "Min_Speed",
    "Max_Speed",
    "Min_Alt_agl",
    "Max_Alt_agl",
    "trackId",
)
TRAJECTORY_COLUMNS = ("ID", "Time", "lat", "lon", "alt_AGL_ft", "speed_kts", "heading_deg", "dh_fpm", "alt_MSL_ft")


def _csv(path: Path, what: str) -> pd.DataFrame:
    try:
        raw = path.read_bytes()
        if path.name.endswith(".gz"):
            raw = gzip.decompress(raw)
        return pd.read_csv(_io.BytesIO(raw))
    except (
        OSError,
        EOFError,
        gzip.BadGzipFile,
        UnicodeDecodeError,
        pd.errors.ParserError,
        pd.errors.EmptyDataError,
    ) as exc:
        raise InputError(f"{path}: cannot read the {what} ({type(exc).__name__}: {exc})") from None


def _numeric(frame: pd.DataFrame, path: Path, columns) -> None:
    for c in columns:
        v = pd.to_numeric(frame[c], errors="coerce").to_numpy(float)
        if not np.isfinite(v).all():
            raise InputError(
                f"{path}: column {c} holds NaN, an infinite value or a non-number; expected finite numbers"
            )
        frame[c] = v


def trajectory_file(folder: Path, name: str) -> Path:
    """The file of a trajectory the metadata names: ``name`` or ``name.gz`` in ``folder``."""
    for cand in (folder / name, folder / f"{name}.gz"):
        if cand.is_file():
            return cand
    raise InputError(f"{folder / name}: no such trajectory file (named by metadata.csv); expected it or {name}.gz")


def read_metadata(folder) -> pd.DataFrame:
    """The metadata table of a trajectory set, its columns checked."""
    folder = Path(folder)
    path = folder / "metadata.csv"
    if not path.is_file():
        raise InputError(f"{path}: no such file; expected a trajectory set's metadata (em-pairing format)")
    meta = _csv(path, "trajectory metadata")
    missing = [c for c in METADATA_COLUMNS if c not in meta.columns]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)}; expected {', '.join(METADATA_COLUMNS)}")
    if meta.empty:
        raise InputError(f"{path}: no trajectory; expected one row per trajectory")
    _numeric(meta, path, METADATA_COLUMNS[1:])
    if meta.filename.duplicated().any():
        raise InputError(f"{path}: filename {meta.filename[meta.filename.duplicated()].iloc[0]!r} appears twice")
    return meta


def files_of(folder) -> tuple[Path, ...]:
    """Every file of a trajectory set (the metadata first), for cache keys and checks."""
    folder = Path(folder)
    meta = read_metadata(folder)
    return (folder / "metadata.csv", *(trajectory_file(folder, str(n)) for n in meta.filename))


def read_trajectory(path: Path, speed_range_kt: tuple | None = None) -> State:
    """One trajectory file, checked: its columns, finite numbers, time increasing by 1 s, a positive
    airspeed (inside ``speed_range_kt`` when given) and a vertical speed below the airspeed.  Its
    states (SI, 1 s apart): east / north (m) about its first point, altitude AGL (m), true heading
    (rad), airspeed and vertical speed (m/s)."""
    from pyproj import Transformer  # lazy: start-up (pyproj about 0.2 s to import), only this path needs it

    frame = _csv(path, "trajectory")
    missing = [c for c in TRAJECTORY_COLUMNS if c not in frame.columns]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)}; expected {', '.join(TRAJECTORY_COLUMNS)}")
    if len(frame) < 2:
        raise InputError(f"{path}: {len(frame)} row(s); expected a trajectory of at least 2 samples")
    _numeric(frame, path, TRAJECTORY_COLUMNS[1:])
    t = frame.Time.to_numpy()
    if not np.allclose(np.diff(t), 1.0):
        raise InputError(f"{path}: column Time does not increase by 1 s at every row; expected 1 Hz samples")
    speed = frame.speed_kts.to_numpy()
    lo, hi = speed_range_kt if speed_range_kt is not None else (0.0, np.inf)
    if not ((speed > max(lo, 0.0) - 1e-9) & (speed <= hi + 1e-9)).all():
        bad = speed[~((speed > max(lo, 0.0) - 1e-9) & (speed <= hi + 1e-9))][0]
        raise InputError(
            f"{path}: column speed_kts has {bad:g} kt; expected airspeeds inside the ownship's limits [{lo:g}, {hi:g}] kt"
        )
    if (np.abs(frame.dh_fpm.to_numpy()) * u.FPM >= speed * u.KT).any():
        raise InputError(f"{path}: column dh_fpm has a vertical speed at or above the airspeed; expected a flyable one")
    lat, lon = frame.lat.to_numpy(), frame.lon.to_numpy()
    if (np.abs(lat) > 90).any() or (np.abs(lon) > 360).any():
        raise InputError(f"{path}: column lat or lon out of range; expected degrees")
    enu = Transformer.from_pipeline(
        "+proj=pipeline +step +proj=cart +ellps=WGS84 "
        f"+step +proj=topocentric +ellps=WGS84 +lat_0={lat[0]!r} +lon_0={lon[0]!r} +h_0=0"
    )
    x, y, _ = enu.transform(lon, lat, np.zeros_like(lat))
    return State(
        x=np.asarray(x, float),
        y=np.asarray(y, float),
        h=frame.alt_AGL_ft.to_numpy() * u.FT,
        trk=np.radians(frame.heading_deg.to_numpy()) % (2 * np.pi),
        tas=speed * u.KT,
        vs=frame.dh_fpm.to_numpy() * u.FPM,
    )


def read_set(folder, speed_range_kt: tuple | None = None) -> tuple[pd.DataFrame, list[State]]:
    """The metadata and every trajectory of a set (each checked by :func:`read_trajectory`)."""
    folder = Path(folder)
    meta = read_metadata(folder)
    return meta, [read_trajectory(trajectory_file(folder, str(n)), speed_range_kt) for n in meta.filename]
